#pragma once

// TrackAssembler turns the rows a format yields into a Track, with the row policy of DESIGN §2 for
// every reader (CSV, OGR, KML, and any format that only has fixes): a format's adapter reads a row's
// fields (a CSV record, an OGR feature, a KML placemark or track point, a log message) into a
// SourceRow — position, time as text, as a civil time or in UTC, altitude and σ in the source's
// units — and add() does the rest: lat/lon checks, the time (parsed in the configured format and
// zone, local times in a daylight-saving gap refused, times of day put on the next day past
// midnight), the 1900–2099 range, the units (metres, σ from a CEP), the σ check. A bad row is
// skipped with a "file:line: reason: detail" message (rowproblem.h) and counted per reason; at the
// end the file is rejected when no row is usable or more than max_bad_rows of them are invalid, and
// the track is sorted (stable) and freed of duplicate timestamps (the first wins). It also reports
// progress and notices a cancel (continueReading). It owns the fixes until finishTrack() moves
// them out; the ReadReport is the caller's (or its own when none is given).

#include "data/timeparser.h"
#include "data/track.h"
#include "io/readoptions.h"
#include "io/rowproblem.h"
#include "util/expected.h"

#include <QString>

#include <optional>
#include <string_view>
#include <vector>

namespace skytrace {

// σ of a circular Gaussian from its circular error probable: CEP = √(2 ln 2) σ ≈ 1.1774 σ.
inline constexpr double kCepPerSigma = 1.1774100225154747;

// Metres per unit of a length column or field ("ft", "feet", "foot", "km"; anything else 1).
double metresPerUnit(const QString &unit);
// The σ in metres per value of an uncertainty column or field, from its normalised name (a "cep" or
// "cep_m" holds a CEP) and unit.
double sigmaPerValue(const QString &name, const QString &unit);

// The time of a row as its format holds it.
struct RowTime
{
    enum class Kind
    {
        Missing, // no value (an unset field): a bad time
        Text, // parsed by the assembler's TimeParser in file order
        Civil, // a broken-down time (OGR DateTime), converted in the configured zone
        Utc, // already UTC
    };
    Kind kind = Kind::Missing;
    std::string_view text; // the value as written (Civil, Missing: for messages only)
    TimeParser::CivilTime civil;
    TimeNs utc = 0;

    static RowTime fromText(std::string_view text) { return { Kind::Text, text, {}, 0 }; }
    static RowTime fromCivil(const TimeParser::CivilTime &civil, std::string_view text)
    {
        return { Kind::Civil, text, civil, 0 };
    }
    static RowTime fromUtc(TimeNs t) { return { Kind::Utc, {}, {}, t }; }
};

// One row of typed fields.
struct SourceRow
{
    RowPlace place;
    double lat = kNaN; // degrees WGS84
    double lon = kNaN;
    double alt = kNaN; // in the source's unit (setUnits), NaN = none
    double sigma = kNaN; // the same
    RowTime time;
};

class TrackAssembler
{
public:
    TrackAssembler(QString path, const ReadOptions &options, ReadReport *report);
    // Without time settings (sensor lists): options' defaults but for max_bad_rows.
    TrackAssembler(QString path, double maxBadFraction, ReadReport *report);

    // Reserves room for min(n, kMaxReservedFixes) fixes (about 1.6 GB at most) when memory allows.
    static constexpr size_t kMaxReservedFixes = size_t(1) << 25;
    void reserve(size_t n);

    // --- Time, before the first row.
    // The parser from ReadOptions (format, zone — `formatZone` when "auto" —, date, base); `timeField`
    // names the time in messages (a column, a field, "<when>").
    Status setUpTime(const QString &timeField, const QString &formatZone = {});
    // With format auto, detects it from the first values; the Error is "<subject>: why (first value
    // "…")" at `line`. Sets ReadReport::timeFormat.
    Status resolveTimeFormat(
        const std::vector<std::string_view> &samples, const QString &subject, qint64 line = 0);
    // What messages and the report call the format when the parser does not read the values (OGR
    // DateTime fields: "ogr datetime").
    void setTimeFormatName(const QString &name);
    const QString &timeFormatName() const noexcept { return m_timeFormatName; }
    TimeFormat timeFormat() const noexcept;
    const QString &timezone() const noexcept { return m_zone; } // the zone local times are read in

    // Multipliers of SourceRow::alt and ::sigma to metres (1 unless set).
    void setUnits(double altScale, double sigmaScale) noexcept
    {
        m_altScale = altScale;
        m_sigmaScale = sigmaScale;
    }

    // --- Rows.
    void countRow() noexcept { ++m_report->rowsRead; }
    // Every 4096 rows (done = rows started, total = all or ≤ 0 when unknown): reports done / total
    // and false when the read was cancelled (then return cancelledError(path())).
    bool continueReading(qint64 done, qint64 total);
    // position(), time(), fixChecked() and keep(): the whole policy for a row. False = skipped.
    bool add(const SourceRow &row);

    // The steps of add(), for an adapter that reads more fields between them (CSV). Each skips the
    // row itself on a problem. position: finite, lat ∈ [-90, 90], lon ∈ [-180, 180].
    bool position(const RowPlace &place, double lat, double lon)
    {
        return (lat >= -90.0 && lat <= 90.0 && lon >= -180.0 && lon <= 180.0)
            || positionProblem(place, lat, lon);
    }
    // The row's time in UTC, in range.
    bool time(const RowPlace &place, const RowTime &time, TimeNs &out);
    bool timeInRange(const RowPlace &place, TimeNs t)
    {
        return isTimeInRange(t) || (skip(place, RowProblem::TimeOutOfRange), false);
    }
    // The fix's alt and σ to metres; false (skipped) for a σ < 0 or not finite (absent, NaN, is fine).
    bool fixChecked(const RowPlace &place, GeoFix &fix);
    void keep(const GeoFix &fix) { m_fixes.push_back(fix); }

    void skip(const RowPlace &place, RowProblem problem, const RowFacts &facts = {});
    // DJI rows at lat = lon = 0 (no fix yet): dropped and counted, not invalid.
    void dropNoFix(qint64 line);
    void warn(const QString &message) { m_report->warnings << message; }

    // --- The end.
    // "no usable row" / "too many invalid rows" as an Error; kept counts the usable rows.
    Status checkRows(qint64 kept) const;
    // Progress finished, the day-rollover note, checkRows, then stable sort by time and drop
    // duplicate timestamps.
    Expected<Track> finishTrack();

    ReadReport &report() noexcept { return *m_report; }
    const QString &path() const noexcept { return m_path; }

    // The former FixCollector's names, for readers written against it.
    bool checkPosition(const RowPlace &place, double lat, double lon) { return position(place, lat, lon); }
    bool checkTime(const RowPlace &place, TimeNs t) { return timeInRange(place, t); }
    bool checkSigma(const RowPlace &place, double sigma);
    void add(const GeoFix &fix) { keep(fix); }

private:
    bool positionProblem(const RowPlace &place, double lat, double lon);
    bool textTime(const RowPlace &place, std::string_view text, TimeNs &out);
    bool badTime(const RowPlace &place, std::string_view text);

    QString m_path;
    ReadOptions m_options;
    ReadReport m_ownReport;
    ReadReport *m_report;
    std::vector<GeoFix> m_fixes;
    std::optional<TimeParser> m_parser;
    QString m_timeField;
    QString m_timeFormatName;
    QString m_zone;
    double m_altScale = 1.0;
    double m_sigmaScale = 1.0;
    RowPlace m_rollover; // where the times of day first passed midnight; line and feature 0: never
    int m_rolloverDay = 0;
    bool m_sawBadRow = false;
    qint64 m_firstBadLine = 0;
    QString m_firstBadMessage;
    qint64 m_firstNoFixLine = 0;
};

} // namespace skytrace
