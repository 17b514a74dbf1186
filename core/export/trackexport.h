#pragma once

// Tracks back in WGS84 (DESIGN §9): the sensors, the RF estimates, the GPS truth and the EKF track
// (clean run) as GPX 1.1 (waypoints + tracks), KML 2.2 (folders of placemarks with shared styles;
// opens in Google Earth) or GeoJSON (RFC 7946: a FeatureCollection of Points and (Multi)LineStrings
// with a "layer" property). Positions that came from the input files (sensors, RF estimates, truth)
// are written with the input's own lat/lon in the shortest form that reads back to the same double;
// computed ones (the EKF track) are converted with LocalFrame::toGeo and written to 1e-9° (≈ 0.1 mm).
// The truth line is thinned by Douglas–Peucker in the local frame (every sample stays within the
// project's "export.track_tolerance_m" of the line written, default 0.1 m; 0 writes every sample)
// and split where the GPS log has a gap over 2 s. Each file is streamed through AtomicFile: a failed
// write leaves no partial file; errors name the file.
//
// Written directly rather than through GDAL's writers: those formatted every number with printf
// (half of the time on a long flight), needed the whole file in /vsimem before the atomic write and
// the KML driver dropped the point styles. GDAL still reads all three formats (tests, inputs).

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

struct TrackExportOptions
{
    double truthToleranceM = kDefaultTrackToleranceM; // Douglas–Peucker tolerance; 0 = lossless
};

// The project's "export" section: {"track_tolerance_m": 0.1} (Project::exportSettings, checked when
// the project is read). Never an Error now; Expected for the callers that still test it.
Expected<TrackExportOptions> trackExportOptions(const Project &project);

// With the project's options.
Status exportTracks(const AnalysisRun &run, const QString &path, TrackFormat format);
Status exportTracks(
    const AnalysisRun &run, const QString &path, TrackFormat format, const TrackExportOptions &options);

// tracks.gpx, tracks.kml and tracks.geojson into dir (the features collected once); appends the
// names written to *written.
Status exportAllTracks(const AnalysisRun &run, const QString &dir, QStringList *written = nullptr);

} // namespace skytrace
