#pragma once

// Data-quality checks of one input file before an import (the GUI's import dialog): the whole file is
// read with the normal readers without their bad-row limit, so that the share of invalid rows can be
// shown against the chosen `max_bad_rows` instead of only failing; plus what the reader resolved (start
// time, time format, preset), the rows without GPS fix it dropped, the time span, and whether a track
// looks like a GPS log rather than RF estimates (≥ 5 Hz and sub-metre smooth: the GPX of the flight
// pointed at "estimates" would give a meaningless experiment). Pure functions; errors name the file.

#include "data/clockshift.h"
#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <optional>

namespace skytrace {

struct InputCheck
{
    QString path;
    ReadReport report;
    qint64 fixes = 0; // fixes (or sensors) kept
    qint64 candidates = 0; // rows that could have been fixes (rows read − rows without fix)
    double badShare = 0.0; // invalid rows / candidates
    double maxBadRows = 0.05; // the limit it was checked against
    bool tooManyBad = false;
    TimeNs first = 0; // time span of a track (0, 0 for sensors)
    TimeNs last = 0;
    double medianIntervalS = 0.0;
    bool gpsLike = false; // see looksLikeGpsTrack()

    // "2 of 8 rows invalid (25.0 %, more than the 5 % allowed)", empty when the share is fine.
    QString badRowsProblem() const;
    // One line: rows, invalid share, no-fix rows dropped, start (UTC), span, rate, preset and time format.
    QString summary() const;
};

// Reads the file at `path` as `role` (options.maxBadRowFraction is the limit checked, not applied).
Expected<InputCheck> checkInputFile(const QString &path, InputRole role, const ReadOptions &options);

// A median sample interval ≤ 0.2 s and a median second difference of the positions below 1 m: the
// signature of a GPS log (RF estimates come at ~1 Hz with errors of metres).
bool looksLikeGpsTrack(const Track &track, double *medianIntervalS = nullptr);

// One input's times as the clock check sees them.
struct TimedInput
{
    QString path;
    TimeSpan span; // of its fixes, the estimates' with alignment.offset_s added
    QString zone; // ReadReport::timezone: the zone its local times were read in; empty = absolute times
    QString formatZone; // its format's own zone (ColumnMatcher::presetTimezone), empty = none
};

// Truth and estimates that do not overlap in time but would after a whole-hour shift of one of them
// (wholeHourShift): the clock of the input whose local times were read in a zone is the one off (the
// truth's when both or neither were).
struct ClockMismatch
{
    bool truthShifted = true; // which input to shift
    int hours = 0; // how much later (negative: earlier) its times must be
    QString zone; // its "timezone" that does it; empty when its times are absolute
    double offsetS = 0.0; // the same as "alignment.offset_s" (added to the estimates' times)
};
std::optional<ClockMismatch> clockMismatch(const TimedInput &truth, const TimedInput &estimates);
// The input's times as read, for clockMismatch.
TimedInput timedInput(const QString &path, TimeSpan span, const ReadReport &report);

// One line naming both files, the hours and what to set (English; the headless run's error):
// "gps.txt and AADM1.csv do not overlap in time; they would after shifting the truth by +4 h: its
// times were read in UTC; set its zone ("timezone": "America/New_York")".
QString clockMismatchMessage(
    const ClockMismatch &mismatch, const TimedInput &truth, const TimedInput &estimates);

// Why two inputs cannot be paired by time, or nullopt: the clock mismatch above (translated), else
// "the estimates (… – … UTC) do not overlap the truth (… – … UTC)"; a partial overlap is fine.
std::optional<QString> timeSpanProblem(const InputCheck &truth, const InputCheck &estimates);
// The mismatch behind timeSpanProblem(), when it is one.
std::optional<ClockMismatch> clockMismatch(const InputCheck &truth, const InputCheck &estimates);

} // namespace skytrace
