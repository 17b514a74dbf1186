#pragma once

// What the readers set up from ReadOptions before their first row, written once (and called by
// TrackAssembler::setUpTime): the time parser (format by name, zone, date of hms times, base of
// relative times) with an Error naming the file when the options cannot make one.

#include "data/timeparser.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

namespace skytrace {

// The zone times without one of their own are read in: options.timezone, or `formatZone` (the
// format's own, e.g. America/New_York for the AERPAW vehicle log; UTC when empty) when that is
// "auto" or empty.
QString effectiveTimezone(const ReadOptions &options, const QString &formatZone = {});

Expected<TimeParser> makeTimeParser(
    const ReadOptions &options, const QString &path, const QString &formatZone = {});

} // namespace skytrace
