#pragma once

// Data-quality checks of one input file before an import (the GUI's import dialog): the whole file is
// read with the normal readers without their bad-row limit, so that the share of invalid rows can be
// shown against the chosen `max_bad_rows` instead of only failing; plus what the reader resolved (start
// time, time format, preset), the rows without GPS fix it dropped, the time span, and whether a track
// looks like a GPS log rather than RF estimates (≥ 5 Hz and sub-metre smooth: the GPX of the flight
// pointed at "estimates" would give a meaningless experiment). Pure functions; errors name the file.

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <optional>

namespace skytrace {

struct InputCheck
{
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

// Why two inputs cannot be paired by time, or nullopt: "the estimates (… – … UTC) do not overlap the
// truth (… – … UTC)"; a partial overlap is fine.
std::optional<QString> timeSpanProblem(const InputCheck &truth, const InputCheck &estimates);

} // namespace skytrace
