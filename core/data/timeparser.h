#pragma once

// TimeParser turns the text of one time cell into int64 nanoseconds UTC (DESIGN §2). Formats:
// ISO 8601 ("2021-09-06T02:47:58.123Z", zone Z / ±hh:mm / ±hhmm / ±hh, any number of fraction
// digits, kept to the nanosecond), "YYYY-MM-DD hh:mm:ss[.fff]", epoch seconds or milliseconds,
// "hh:mm:ss[.fff]" on a configured date, and plain relative seconds added to a base.
// Times without a zone are in the configured zone: UTC, a fixed offset ("+02:00", "UTC-5") or an
// IANA name ("Europe/Berlin", through QTimeZone; offsets are cached per quarter hour, so a parser is not
// thread-safe — give each thread its own copy).
// Digits are parsed by hand and days are computed from the civil date: no QDateTime per value, no
// floating point anywhere on the way, so 1e9 s epochs keep every nanosecond.
// parse() never throws and reports a value that does not parse by returning false.

#include "data/timestamp.h"
#include "util/expected.h"

#include <QDate>
#include <QDateTime>
#include <QString>
#include <QTimeZone>

#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace skytrace {

enum class TimeFormat
{
    Auto,
    Iso,
    DateTime,
    EpochSeconds,
    EpochMillis,
    Hms,
    Relative
};

class TimeParser
{
public:
    struct Settings
    {
        TimeFormat format = TimeFormat::Auto;
        QString timezone = QStringLiteral("UTC"); // for values without a zone
        QDate date; // for Hms (and the base of Relative when set)
        std::optional<TimeNs> relativeBase; // base of Relative; else `date` at 00:00, else 0
    };

    // Fails on an unknown time zone, or Hms without a date.
    static Expected<TimeParser> create(const Settings &settings);

    // "auto", "iso", "datetime", "epoch_s", "epoch_ms", "hms", "relative".
    static std::optional<TimeFormat> formatFromName(const QString &name);
    static QString formatName(TimeFormat format);
    static QString formatNames(); // the accepted names, for messages

    // Picks the format that parses most of the sample values (at least half of them); numbers are
    // epoch milliseconds above 1e11, epoch seconds from 1e8, else relative seconds.
    // nullopt when nothing fits.
    static std::optional<TimeFormat> detectFormat(const std::vector<std::string_view> &samples);

    // With format Auto, detects it from the samples (see detectFormat) and fixes it. Fails when
    // nothing fits, or when the values are times of day and no date is configured.
    Status resolve(const std::vector<std::string_view> &samples);

    TimeFormat format() const noexcept { return m_settings.format; }

    // Parses one value (surrounding spaces allowed). False when it does not parse in the format,
    // and for a local time that does not exist in the configured zone: one in the gap of a
    // daylight-saving change (02:30 on the day Europe/Berlin's clocks go from 02:00 to 03:00) is
    // refused, never moved silently by an hour or to UTC.
    bool parse(std::string_view text, TimeNs &out) const noexcept;

    // parse() for the values of one column in file order, which the readers call. Times of day
    // (format hms) are on the configured date until one is more than 12 h before the one before it:
    // midnight has passed, and it and those after it are on the next day (a flight 23:59:30 → 00:00:30
    // lasts a minute, not the day from 00:00:30 to 23:59:30 in the wrong order). One more than 12 h
    // after the one before steps back a day (a row out of order across midnight), never before the
    // configured date. Other formats carry their date: parse() itself.
    bool parseInSequence(std::string_view text, TimeNs &out) noexcept;
    // The day of the last value parseInSequence() read: 0 = the configured date, 1 = the day after…
    int sequenceDay() const noexcept { return m_sequenceDay; }

    // Whether a value parse() (or parseInSequence(), on its day) refused is such a local time in a
    // daylight-saving gap (for the reader's message); false for anything else.
    bool isInDstGap(std::string_view text) const noexcept;

    // Building blocks, exposed for the readers and tests.
    // Exact decimal → integer multiples of unitNs ("1630896478.123" with kNsPerSecond), sign allowed.
    static bool parseDecimal(std::string_view text, TimeNs unitNs, TimeNs &out) noexcept;
    // ISO / "YYYY-MM-DD hh:mm:ss": local seconds-since-epoch as if UTC plus ns fraction; the zone
    // offset (seconds east of UTC) when the text has one.
    struct CivilTime
    {
        qint64 localSeconds = 0;
        qint32 nanos = 0;
        bool hasZone = false;
        qint32 zoneOffsetS = 0;
        bool hasDate = true;
    };
    static bool parseIsoLike(std::string_view text, CivilTime &out) noexcept;
    static bool parseHms(std::string_view text, CivilTime &out) noexcept; // "hh:mm:ss[.f]", no date
    static qint64 daysFromCivil(int y, unsigned m, unsigned d) noexcept;

    // A parsed civil time to UTC: its own zone when it has one, else the configured zone; a time
    // of day (hasDate = false) is placed on the configured date. A local time in a daylight-saving
    // gap gets the offset from before the change (parse() refuses it instead).
    TimeNs toUtc(const CivilTime &civil) const noexcept;
    // The same, false for a local time in a daylight-saving gap of the configured zone (out is set
    // as above): readers skip such a row as parse() would.
    bool toUtc(const CivilTime &civil, TimeNs &out) const noexcept { return localToUtc(civil, out); }

private:
    struct LocalOffset
    {
        qint32 offsetS = 0; // east of UTC
        bool inGap = false; // the local time does not exist (daylight-saving gap)
    };
    TimeParser() = default;
    LocalOffset zoneOffsetForLocal(qint64 localSeconds) const noexcept;
    bool localToUtc(const CivilTime &civil, TimeNs &out) const noexcept; // false in a gap

    Settings m_settings;
    bool m_fixedZone = true;
    qint32 m_fixedOffsetS = 0;
    QTimeZone m_zone;
    TimeNs m_relativeBase = 0;
    qint64 m_dateLocalSeconds = 0; // the configured date at 00:00 as local seconds
    // Local quarter hour → offset: zones change at whole quarter hours (Lord Howe by 30 minutes).
    mutable std::unordered_map<qint64, LocalOffset> m_offsetCache;
    // parseInSequence(): the previous time of day (ns after midnight; -1 before the first) and its day.
    qint64 m_previousTimeOfDayNs = -1;
    int m_sequenceDay = 0;
};

} // namespace skytrace
