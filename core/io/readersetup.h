#pragma once

// What every reader (CSV, GDAL, KML) sets up from ReadOptions before its first row, written once:
// the time parser (format by name, zone, date of hms times, base of relative times) with an Error
// naming the file when the options cannot make one.

#include "data/timeparser.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

namespace skytrace {

Expected<TimeParser> makeTimeParser(const ReadOptions &options, const QString &path);

} // namespace skytrace
