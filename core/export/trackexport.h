#pragma once

// Tracks back in WGS84 through OGR (DESIGN §9): truth, RF estimates and the EKF track (clean run)
// converted from the local frame with LocalFrame::toGeo, written as GPX (tracks + waypoints), KML
// (line strings, estimate points and the sensors as placemarks; opens in Google Earth) or GeoJSON
// (a FeatureCollection of LineStrings/Points with a "layer" property). Written to a temporary file
// and renamed, so a failed write leaves no partial file; errors name the file.

#include "analysis/analysisrun.h"
#include "util/expected.h"

#include <QString>
#include <QStringList>

namespace skytrace {

enum class TrackFormat
{
    Gpx,
    Kml,
    GeoJson
};

QString trackFormatSuffix(TrackFormat format); // "gpx", "kml", "geojson"

Status exportTracks(const AnalysisRun &run, const QString &path, TrackFormat format);

// tracks.gpx, tracks.kml and tracks.geojson into dir; appends the names written to *written.
Status exportAllTracks(const AnalysisRun &run, const QString &dir, QStringList *written = nullptr);

} // namespace skytrace
