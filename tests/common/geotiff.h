#pragma once

// Writes small GeoTIFFs for the basemap tests with GDAL's GTiff driver: a grey raster with one red
// block, in any CRS, with or without georeferencing.

#include <QString>

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <array>
#include <vector>

namespace skytrace::test {

struct TestRaster
{
    int width = 200, height = 100;
    std::array<double, 6> geoTransform {}; // GDAL order: x0, dx, rot, y0, rot, dy
    QString crs; // "EPSG:32617"; empty: no CRS
    bool georeferenced = true;
    int bands = 3;
    bool sixteenBit = false; // UInt16 samples (values × 200), like many orthophotos
    // The red block in pixel coordinates [c0, c1) × [r0, r1).
    int c0 = 120, c1 = 140, r0 = 20, r1 = 40;
};

inline bool writeGeoTiff(const QString &path, const TestRaster &t)
{
    GDALAllRegister();
    GDALDriverH driver = GDALGetDriverByName("GTiff");
    if (!driver)
        return false;
    GDALDatasetH ds = GDALCreate(driver, path.toUtf8().constData(), t.width, t.height, t.bands,
        t.sixteenBit ? GDT_UInt16 : GDT_Byte, nullptr);
    if (!ds)
        return false;
    if (t.georeferenced) {
        std::array<double, 6> gt = t.geoTransform;
        GDALSetGeoTransform(ds, gt.data());
        if (!t.crs.isEmpty()) {
            OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
            OSRSetFromUserInput(srs, t.crs.toUtf8().constData());
            char *wkt = nullptr;
            OSRExportToWkt(srs, &wkt);
            GDALSetProjection(ds, wkt);
            CPLFree(wkt);
            OSRDestroySpatialReference(srs);
        }
    }
    std::vector<unsigned short> band(std::size_t(t.width) * std::size_t(t.height));
    for (int b = 1; b <= t.bands; ++b) {
        for (int r = 0; r < t.height; ++r)
            for (int c = 0; c < t.width; ++c) {
                const bool red = c >= t.c0 && c < t.c1 && r >= t.r0 && r < t.r1;
                band[std::size_t(r) * std::size_t(t.width) + std::size_t(c)]
                    = (unsigned short)((red ? (b == 1 ? 255 : 0) : 100) * (t.sixteenBit ? 200 : 1));
            }
        if (GDALRasterIO(GDALGetRasterBand(ds, b), GF_Write, 0, 0, t.width, t.height, band.data(), t.width,
                t.height, GDT_UInt16, 0, 0)
            != CE_None) {
            GDALClose(ds);
            return false;
        }
    }
    GDALClose(ds);
    return true;
}

} // namespace skytrace::test
