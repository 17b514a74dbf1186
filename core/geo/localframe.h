#pragma once

// LocalFrame converts WGS84 lat/lon to a local metric frame (x = east, y = north, metres) and back,
// through GDAL/PROJ. The transformations are created once in create() and reused for every point.
// Kinds (DESIGN §3): "enu" (PROJ topocentric at the origin, ellipsoidal height 0), "utm" (zone from
// the origin or given), "crs" (any EPSG code or PROJ string of a projected CRS in metres; a
// geographic, geocentric, engineering or vertical CRS, or one in feet, is refused: its coordinates
// are no east/north plane in metres, and the errors would be nonsense).
// Every point is converted at ellipsoidal height 0 (the RF estimates have no altitude).
// A LocalFrame is cheap to move, not copyable. Its const members may be called from several threads
// at once (the shared PreparedData's frame is read by the GUI thread, the rerun worker, the basemap
// and export jobs): the PROJ transformations, which are not thread-safe, are serialised by a mutex
// the frame holds (one lock per call; the batch toLocal holds it once for the whole batch).

#include "util/expected.h"

#include <Eigen/Core>
#include <QString>

#include <memory>
#include <span>

namespace skytrace {

struct FrameSpec
{
    enum class Kind
    {
        Enu,
        Utm,
        Crs
    };
    Kind kind = Kind::Enu;
    int utmZone = 0; // 0 = from the origin; for Utm
    bool utmNorth = true; // used when utmZone != 0
    QString crs; // "EPSG:32617" or a PROJ string; for Crs
};

struct GeoPoint
{
    double lat = 0.0;
    double lon = 0.0;
};

// The middle of positions for a frame origin: the arithmetic mean of the latitudes and the circular
// mean of the longitudes (degrees, in [-180, 180]). Longitudes are averaged on the shortest arc that
// holds them all (cut at the widest gap between neighbours on the circle): across the antimeridian
// (179.999 and -179.999) the plain mean, 0, is on the far side of the Earth. When no longitude
// crosses ±180° on that arc the result is exactly the plain mean, to the bit (outputs stay the same).
// NaN for no points.
double meanLongitude(std::span<const double> lonDeg);
GeoPoint meanPosition(std::span<const GeoPoint> points);

class LocalFrame
{
public:
    static Expected<LocalFrame> create(const FrameSpec &spec, double originLat, double originLon);

    LocalFrame(LocalFrame &&) noexcept;
    LocalFrame &operator=(LocalFrame &&) noexcept;
    ~LocalFrame();

    Eigen::Vector2d toLocal(double lat, double lon) const;
    GeoPoint toGeo(double x, double y) const;
    Eigen::Vector2d toLocal(const GeoPoint &p) const { return toLocal(p.lat, p.lon); }

    // In-place batch conversion (faster than point by point). lat/lon in, x/y out.
    void toLocal(double *latX, double *lonY, int count) const;

    const FrameSpec &spec() const noexcept { return m_spec; }
    GeoPoint origin() const noexcept { return m_origin; }
    int utmZone() const noexcept { return m_utmZone; } // resolved zone for Utm, else 0
    bool utmNorth() const noexcept { return m_utmNorth; }
    // Human-readable description for reports: "enu origin 35.77000,-78.65700", "utm 17N", ...
    QString description() const;
    // The PROJ definition used for the forward transformation.
    QString definition() const { return m_definition; }

    static int utmZoneFor(double lat, double lon);

private:
    LocalFrame();
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    FrameSpec m_spec;
    GeoPoint m_origin;
    int m_utmZone = 0;
    bool m_utmNorth = true;
    QString m_definition;
};

} // namespace skytrace
