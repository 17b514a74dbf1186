#pragma once

// GdalReader reads point features through GDAL/OGR (DESIGN §2): GPX (the track_points layer, its
// `time` field, `ele` as altitude; waypoints for sensors), GeoJSON, GeoPackage and Shapefile.
// Tracks: point features with a time attribute — the field mapped to role "time", else one named
// time/timestamp/datetime, else the first DateTime-typed field; OGR DateTime fields (with
// milliseconds and zone flag) and string fields (through TimeParser) are accepted. Sensors: point
// features with a name field. Non-WGS84 layers are reprojected to EPSG:4326 (lon/lat order).
// GDAL handles live in unique_ptrs with deleters; GDAL's own messages are silenced and the last
// one goes into the Error. Stateless and safe to call from any thread (one dataset per call).
// ReadOptions::progress hears the features read / the layer's count every 4096 features (GDAL's own
// parse at open and the GPX feature count are not reported) and can stop the read there.

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

class GdalReader
{
public:
    // format: gpx | geojson | gpkg | shp, or empty/auto to let GDAL decide.
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);

    // GDALAllRegister(), once per process.
    static void ensureRegistered();
};

} // namespace skytrace
