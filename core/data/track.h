#pragma once

// Geographic input data as read from the user's files, before any frame conversion.

#include "data/timestamp.h"

#include <QString>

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

// A time-sorted series of fixes from one file.
struct Track
{
    QString sourcePath;
    std::vector<GeoFix> fixes;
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
