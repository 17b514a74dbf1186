#pragma once

// Clocks across zones (issue #26): two time series of one flight that do not overlap in time but
// would after a whole-hour shift of one of them were almost always read in the wrong zone (the
// AERPAW vehicle log's US Eastern local time read as UTC: 4 h early in October). Pure functions:
// the shift that makes them overlap, and the zone that gives that shift; io/inputquality.h turns
// them into the message of the headless run and the import dialog.

#include "data/timestamp.h"

#include <QString>

#include <optional>

namespace skytrace {

struct TimeSpan
{
    TimeNs first = 0;
    TimeNs last = 0; // ≥ first
};

// No zone is further than 14 h from UTC (Kiribati +14, Baker Island −12).
inline constexpr int kMaxZoneShiftHours = 14;

// When `a` and `b` do not overlap: the whole number of hours h (1 ≤ |h| ≤ kMaxZoneShiftHours) by
// which `a` shifted later (h > 0) or earlier overlaps `b` over at least half of the shorter span (a
// span of one instant: lies within the other); of several, the one with the longest overlap, then
// the smallest |h|. nullopt when they overlap already or no whole-hour shift makes them.
std::optional<int> wholeHourShift(TimeSpan a, TimeSpan b);

// Seconds east of UTC of a zone name (UTC, "+02:00", "UTC-5", an IANA name) at the instant `at`, as
// TimeParser reads local times in it; nullopt for a name it does not know.
std::optional<int> zoneOffsetAt(const QString &zone, TimeNs at);

// The zone in which local times read in `zone` come out `hours` later, at about the instant `at`:
// `preferred` (a format's own zone, America/New_York for the AERPAW vehicle log) when its offset
// there is that one, else the fixed offset ("-04:00", "UTC" for none); empty when `zone` is unknown.
QString zoneForShift(const QString &zone, int hours, TimeNs at, const QString &preferred = {});

} // namespace skytrace
