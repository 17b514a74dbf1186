#include "geo/localframe.h"

#include <cpl_error.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <vector>

namespace skytrace {

namespace {

struct TransformDeleter
{
    void operator()(OGRCoordinateTransformation *ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

OGRSpatialReference wgs84()
{
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    // lon, lat order in and out (GDAL ≥ 3 would otherwise honour the authority's lat, lon order).
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return srs;
}

// Why a CRS cannot be the frame's plane (x east, y north, metres), or nullopt for a projected CRS in
// metres (a compound CRS counts by its horizontal part, as GDAL's IsProjected() does).
std::optional<QString> notAPlaneInMetres(const OGRSpatialReference &srs)
{
    if (srs.IsGeographic())
        return srs.GetAxesCount() == 3 ? QStringLiteral("geographic 3-D (degrees and height)")
                                       : QStringLiteral("geographic (degrees)");
    if (srs.IsGeocentric())
        return QStringLiteral("geocentric (X, Y, Z from the Earth's centre, not a plane)");
    if (srs.IsProjected()) {
        const char *unit = nullptr;
        const double toMetres = srs.GetLinearUnits(&unit);
        if (std::abs(toMetres - 1.0) > 1e-12)
            return QStringLiteral("in %1, not metres")
                .arg(unit && *unit ? QString::fromUtf8(unit) : QStringLiteral("units of %1 m").arg(toMetres));
        return std::nullopt;
    }
    if (srs.IsLocal())
        return QStringLiteral("an engineering CRS (not tied to the Earth)");
    if (srs.IsVertical())
        return QStringLiteral("vertical (heights only)");
    return QStringLiteral("not a projected CRS");
}

} // namespace

double meanLongitude(std::span<const double> lonDeg)
{
    if (lonDeg.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const auto plainMean = [&] {
        double sum = 0.0; // in the given order: the same bits as the mean before the antimeridian fix
        for (const double lon : lonDeg)
            sum += lon;
        return sum / double(lonDeg.size());
    };
    if (!std::all_of(lonDeg.begin(), lonDeg.end(), [](double lon) { return std::isfinite(lon); }))
        return plainMean();
    std::vector<double> sorted(lonDeg.begin(), lonDeg.end());
    std::sort(sorted.begin(), sorted.end());
    // The widest gap between neighbours on the circle, the one across ±180° first (a tie keeps the
    // plain mean); the points sit on the rest of the circle, the shortest arc holding them all.
    double widest = sorted.front() + 360.0 - sorted.back();
    std::size_t cut = 0;
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (sorted[i] - sorted[i - 1] > widest) {
            widest = sorted[i] - sorted[i - 1];
            cut = i;
        }
    }
    if (cut == 0)
        return plainMean();
    // The arc crosses ±180°: longitudes west of the gap are counted 360° further east.
    const double east = sorted[cut];
    double sum = 0.0;
    for (const double lon : lonDeg)
        sum += lon < east ? lon + 360.0 : lon;
    const double mean = sum / double(lonDeg.size());
    return mean > 180.0 ? mean - 360.0 : mean;
}

GeoPoint meanPosition(std::span<const GeoPoint> points)
{
    if (points.empty())
        return { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN() };
    double sumLat = 0.0;
    std::vector<double> lons;
    lons.reserve(points.size());
    for (const GeoPoint &p : points) {
        sumLat += p.lat;
        lons.push_back(p.lon);
    }
    return { sumLat / double(points.size()), meanLongitude(lons) };
}

struct LocalFrame::Impl
{
    TransformPtr forward; // lon/lat degrees -> x/y metres
    TransformPtr inverse; // x/y metres -> lon/lat degrees
    // PROJ objects are not safe to use from two threads at once: every conversion holds this.
    std::mutex mutex;
};

LocalFrame::LocalFrame()
    : m_impl(std::make_unique<Impl>())
{ }

LocalFrame::LocalFrame(LocalFrame &&) noexcept = default;
LocalFrame &LocalFrame::operator=(LocalFrame &&) noexcept = default;
LocalFrame::~LocalFrame() = default;

int LocalFrame::utmZoneFor(double lat, double lon)
{
    int zone = int(std::floor((lon + 180.0) / 6.0)) + 1;
    zone = std::clamp(zone, 1, 60);
    // Norway and Svalbard exceptions of the UTM grid.
    if (lat >= 56.0 && lat < 64.0 && lon >= 3.0 && lon < 12.0)
        zone = 32;
    if (lat >= 72.0 && lat < 84.0) {
        if (lon >= 0.0 && lon < 9.0)
            zone = 31;
        else if (lon >= 9.0 && lon < 21.0)
            zone = 33;
        else if (lon >= 21.0 && lon < 33.0)
            zone = 35;
        else if (lon >= 33.0 && lon < 42.0)
            zone = 37;
    }
    return zone;
}

Expected<LocalFrame> LocalFrame::create(const FrameSpec &spec, double originLat, double originLon)
{
    if (!std::isfinite(originLat) || !std::isfinite(originLon) || std::abs(originLat) > 90.0
        || std::abs(originLon) > 180.0)
        return makeError(QStringLiteral("frame origin %1, %2 is not a valid latitude/longitude")
                             .arg(originLat, 0, 'f', 6)
                             .arg(originLon, 0, 'f', 6));

    LocalFrame frame;
    frame.m_spec = spec;
    frame.m_origin = { originLat, originLon };
    const OGRSpatialReference source = wgs84();

    if (spec.kind == FrameSpec::Kind::Enu) {
        // A PROJ pipeline, not a CRS: geodetic -> geocentric -> topocentric at the origin, h = 0.
        const QString pipeline
            = QStringLiteral("+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
                             "+step +proj=cart +ellps=WGS84 "
                             "+step +proj=topocentric +ellps=WGS84 +lat_0=%1 +lon_0=%2 +h_0=0")
                  .arg(originLat, 0, 'f', 12)
                  .arg(originLon, 0, 'f', 12);
        const QByteArray pipe = pipeline.toUtf8();
        OGRCoordinateTransformationOptions fwdOptions;
        fwdOptions.SetCoordinateOperation(pipe.constData(), false);
        OGRCoordinateTransformationOptions invOptions;
        invOptions.SetCoordinateOperation(pipe.constData(), true);
        frame.m_impl->forward.reset(OGRCreateCoordinateTransformation(nullptr, nullptr, fwdOptions));
        frame.m_impl->inverse.reset(OGRCreateCoordinateTransformation(nullptr, nullptr, invOptions));
        frame.m_definition = pipeline;
    } else {
        OGRSpatialReference target;
        if (spec.kind == FrameSpec::Kind::Utm) {
            int zone = spec.utmZone;
            bool north = spec.utmNorth;
            if (zone == 0) {
                zone = utmZoneFor(originLat, originLon);
                north = originLat >= 0.0;
            }
            if (zone < 1 || zone > 60)
                return makeError(QStringLiteral("UTM zone %1 is not in 1…60").arg(zone));
            frame.m_utmZone = zone;
            frame.m_utmNorth = north;
            target.importFromEPSG((north ? 32600 : 32700) + zone);
        } else {
            const QByteArray def = spec.crs.trimmed().toUtf8();
            CPLPushErrorHandler(CPLQuietErrorHandler);
            const OGRErr err = def.isEmpty() ? OGRERR_CORRUPT_DATA : target.SetFromUserInput(def.constData());
            const QString detail = QString::fromUtf8(CPLGetLastErrorMsg());
            CPLPopErrorHandler();
            if (err != OGRERR_NONE)
                return makeError(
                    QStringLiteral("unknown coordinate reference system \"%1\"%2")
                        .arg(spec.crs, detail.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(detail)));
            if (const std::optional<QString> problem = notAPlaneInMetres(target))
                return makeError(QStringLiteral("\"frame.crs\" \"%1\" is %2; a projected CRS in metres is "
                                                "needed (e.g. a UTM zone, EPSG:326xx north, 327xx south)")
                                     .arg(oneLine(spec.crs, 80), *problem));
        }
        target.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        frame.m_impl->forward.reset(OGRCreateCoordinateTransformation(&source, &target));
        frame.m_impl->inverse.reset(OGRCreateCoordinateTransformation(&target, &source));
        char *proj4 = nullptr;
        if (target.exportToProj4(&proj4) == OGRERR_NONE && proj4)
            frame.m_definition = QString::fromUtf8(proj4);
        CPLFree(proj4);
    }

    if (!frame.m_impl->forward || !frame.m_impl->inverse)
        return makeError(
            QStringLiteral("PROJ could not create the transformation for frame %1").arg(frame.description()));
    return frame;
}

Eigen::Vector2d LocalFrame::toLocal(double lat, double lon) const
{
    double x = lon;
    double y = lat;
    double z = 0.0;
    const std::lock_guard lock(m_impl->mutex);
    if (!m_impl->forward->Transform(1, &x, &y, &z))
        return { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN() };
    return { x, y };
}

void LocalFrame::toLocal(double *latX, double *lonY, int count) const
{
    // OGR wants x = lon, y = lat: swap in place, transform, results land as x, y.
    for (int i = 0; i < count; ++i)
        std::swap(latX[i], lonY[i]);
    std::vector<double> z(std::size_t(count), 0.0);
    std::vector<int> ok(std::size_t(count), 0);
    {
        const std::lock_guard lock(m_impl->mutex);
        m_impl->forward->Transform(count, latX, lonY, z.data(), nullptr, ok.data());
    }
    for (int i = 0; i < count; ++i) {
        if (!ok[std::size_t(i)]) {
            latX[i] = std::numeric_limits<double>::quiet_NaN();
            lonY[i] = std::numeric_limits<double>::quiet_NaN();
        }
    }
}

GeoPoint LocalFrame::toGeo(double x, double y) const
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::lock_guard lock(m_impl->mutex);
    if (m_spec.kind != FrameSpec::Kind::Enu) {
        double z = 0.0;
        if (!m_impl->inverse->Transform(1, &x, &y, &z))
            return { nan, nan };
        return { y, x };
    }
    // x, y are the horizontal ENU coordinates of a point at ellipsoidal height 0, whose up coordinate
    // is negative away from the origin (earth curvature). Find that up value: dh/dU ≈ 1, so a few
    // fixed-point steps converge to well below a micrometre.
    double up = 0.0;
    double lon = nan;
    double lat = nan;
    for (int iteration = 0; iteration < 4; ++iteration) {
        lon = x;
        lat = y;
        double h = up;
        if (!m_impl->inverse->Transform(1, &lon, &lat, &h))
            return { nan, nan };
        if (std::abs(h) < 1e-7)
            break;
        up -= h;
    }
    return { lat, lon };
}

QString LocalFrame::description() const
{
    switch (m_spec.kind) {
    case FrameSpec::Kind::Enu:
        return QStringLiteral("enu origin %1,%2").arg(m_origin.lat, 0, 'f', 7).arg(m_origin.lon, 0, 'f', 7);
    case FrameSpec::Kind::Utm:
        return QStringLiteral("utm %1%2")
            .arg(m_utmZone)
            .arg(m_utmNorth ? QLatin1Char('N') : QLatin1Char('S'));
    case FrameSpec::Kind::Crs:
        return QStringLiteral("crs %1").arg(m_spec.crs);
    }
    return {};
}

} // namespace skytrace
