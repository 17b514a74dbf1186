#pragma once

// Geographic input data as read from the user's files, before any frame conversion.

#include "data/timestamp.h"

#include <QString>

#include <algorithm>
#include <limits>
#include <vector>

namespace skytrace {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One timed WGS84 fix (truth GPS sample or RF estimate).
struct GeoFix
{
    TimeNs t = 0; // UTC nanoseconds
    double lat = kNaN; // degrees
    double lon = kNaN; // degrees
    double alt = kNaN; // metres, when the file has it (kept as an attribute, not used in the frame)
    double sigma = kNaN; // metres, per-point uncertainty of an estimate (sigma_m / cep_m), when given
    qint64 sourceLine = 0; // line in the source file, for messages
};

// What an estimate's file says about it beyond position, time and σ, which the pipeline does not
// compute with but shows (the Point inspector, points.csv): the sensors of a Keysight N6854A
// geolocation that took part. Kept beside the fixes, not in them (a truth of millions of fixes has
// none, and a GeoFix stays 48 bytes), one per source line that has any.
struct FixDetail
{
    qint64 sourceLine = 0; // the line of its fix (GeoFix::sourceLine)
    int validSensors = -1; // sensors whose measurements the estimate used; -1 = not given
    QString sensorNames; // as the file writes them; empty = not given
};

// A time-sorted series of fixes from one file.
struct Track
{
    QString sourcePath;
    std::vector<GeoFix> fixes;
    std::vector<FixDetail> details; // sorted by sourceLine; empty for most formats

    // The detail of a fix, nullptr when its line has none.
    const FixDetail *detailFor(const GeoFix &fix) const
    {
        const auto it = std::lower_bound(details.begin(), details.end(), fix.sourceLine,
            [](const FixDetail &d, qint64 line) { return d.sourceLine < line; });
        return it != details.end() && it->sourceLine == fix.sourceLine ? &*it : nullptr;
    }
};

// A fixed RF sensor.
struct Sensor
{
    QString name;
    double lat = kNaN;
    double lon = kNaN;
    double alt = kNaN;
};

} // namespace skytrace
