#pragma once

// RAII for GDAL/OGR C handles (as QGIS's gdal::dataset_unique_ptr), shared by every piece of core that
// talks to OGR: a handle is released on every path out of a function, also on errors.
// QuietGdalErrors keeps GDAL from printing to stderr for its lifetime; the caller turns
// lastGdalMessage() into an Error instead.

#include <QString>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <memory>
#include <mutex>
#include <type_traits>

namespace skytrace::gdal {

struct DatasetCloser
{
    void operator()(GDALDatasetH h) const { GDALClose(h); }
};
struct FeatureDestroyer
{
    void operator()(OGRFeatureH h) const { OGR_F_Destroy(h); }
};
struct SrsReleaser
{
    void operator()(OGRSpatialReferenceH h) const { OSRRelease(h); }
};
struct GeometryDestroyer
{
    void operator()(OGRGeometryH h) const { OGR_G_DestroyGeometry(h); }
};
struct TransformDestroyer
{
    void operator()(OGRCoordinateTransformationH h) const { OCTDestroyCoordinateTransformation(h); }
};
using DatasetPtr = std::unique_ptr<std::remove_pointer_t<GDALDatasetH>, DatasetCloser>;
using FeaturePtr = std::unique_ptr<std::remove_pointer_t<OGRFeatureH>, FeatureDestroyer>;
using SrsPtr = std::unique_ptr<std::remove_pointer_t<OGRSpatialReferenceH>, SrsReleaser>;
using GeometryPtr = std::unique_ptr<std::remove_pointer_t<OGRGeometryH>, GeometryDestroyer>;
using TransformPtr = std::unique_ptr<std::remove_pointer_t<OGRCoordinateTransformationH>, TransformDestroyer>;

class QuietGdalErrors
{
public:
    QuietGdalErrors()
    {
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
    }
    ~QuietGdalErrors() { CPLPopErrorHandler(); }
    QuietGdalErrors(const QuietGdalErrors &) = delete;
    QuietGdalErrors &operator=(const QuietGdalErrors &) = delete;
};

// The last GDAL error message, or empty.
inline QString lastGdalMessage()
{
    const char *msg = CPLGetLastErrorMsg();
    return msg && *msg ? QString::fromUtf8(msg) : QString();
}

// GDALAllRegister() once per process, thread-safe. Before it, GDAL is told to stay local whatever
// an input names: no directory listing on open (a file in a big folder opened slowly, and siblings
// are still found by name), and no network — /vsicurl/ may open no file extension, and an HTTP
// request that still starts gets no retry and gives up after a second.
inline void ensureGdalRegistered()
{
    static std::once_flag once;
    std::call_once(once, [] {
        CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "TRUE");
        CPLSetConfigOption("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".skytrace-no-network");
        CPLSetConfigOption("GDAL_HTTP_MAX_RETRY", "0");
        CPLSetConfigOption("GDAL_HTTP_TIMEOUT", "1");
        CPLSetConfigOption("GDAL_HTTP_CONNECTTIMEOUT", "1");
        CPLSetConfigOption("CPL_VSIL_CURL_USE_HEAD", "NO");
        CPLSetConfigOption("GDAL_HTTP_PROXY", "127.0.0.1:9"); // discard port on loopback: refused at once
        GDALAllRegister();
    });
}

} // namespace skytrace::gdal
