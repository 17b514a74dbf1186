#pragma once

// FixCollector applies the row policy of DESIGN §2 for every reader (CSV, GDAL, KML): a bad row is
// skipped with a "file:line: problem" message and counted per reason; lat/lon are range-checked;
// at the end the file is rejected when no row is usable or more than maxBadFraction of the rows
// are invalid; times outside 1900–2099 are row problems (int64 ns would overflow beyond them), and a track is
// sorted (stable) and freed of duplicate timestamps (the first wins). It owns the fixes until finishTrack()
// moves them out; the ReadReport is the caller's (or its own when none is given).

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QDate>
#include <QString>

#include <vector>

namespace skytrace {

class FixCollector
{
public:
    FixCollector(QString path, double maxBadFraction, ReadReport *report);

    // Reserves room for min(n, kMaxReservedFixes) fixes (about 1.6 GB at most) when memory allows.
    static constexpr size_t kMaxReservedFixes = size_t(1) << 25;
    void reserve(size_t n);
    void countRow() noexcept { ++m_report->rowsRead; }
    void skipRow(qint64 line, const QString &reason, const QString &detail);
    void dropNoFix(qint64 line);
    // False (and the row skipped) when lat ∉ [-90, 90] or lon ∉ [-180, 180].
    bool checkPosition(qint64 line, double lat, double lon);
    // False (and the row skipped as "time out of range") outside 1900–2099 (see timestamp.h);
    // `where` prefixes the detail when there is no line ("feature 12").
    bool checkTime(qint64 line, TimeNs t, const QString &where = {});
    // False (and the row skipped as "bad uncertainty") when a given per-point uncertainty (m) is
    // negative or not finite; absent (NaN) is fine. `where` as for checkTime.
    bool checkSigma(qint64 line, double sigma, const QString &where = {});
    void add(const GeoFix &fix) { m_fixes.push_back(fix); }
    void warn(const QString &message) { m_report->warnings << message; }

    // "no usable row" / "too many invalid rows" as an Error; kept counts the usable rows.
    Status checkRows(qint64 kept) const;
    // checkRows, then stable sort by time and drop duplicate timestamps.
    Expected<Track> finishTrack();

    ReadReport &report() noexcept { return *m_report; }
    const QString &path() const noexcept { return m_path; }

private:
    QString m_path;
    double m_maxBadFraction;
    ReadReport m_ownReport;
    ReadReport *m_report;
    std::vector<GeoFix> m_fixes;
    qint64 m_firstBadLine = 0;
    QString m_firstBadMessage;
    qint64 m_firstNoFixLine = 0;
};

// Where the times of day of a file first passed midnight (TimeParser::parseInSequence), for the note
// its reader adds to the report: the user sees that the rows from there were put on the next day.
struct DayRollover
{
    qint64 at = 0; // the line (or feature number) of the first value on the next day; 0: none
    int day = 0; // its day after the configured date (1)
    void note(FixCollector &collector, const QDate &date, const QString &where) const;
};

} // namespace skytrace
