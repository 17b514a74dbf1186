#include "data/timeparser.h"

#include "util/oneline.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr qint64 kSecondsPerDay = 86400;

std::string_view trimmed(std::string_view s) noexcept
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

inline bool isDigit(char c) noexcept { return c >= '0' && c <= '9'; }

// Reads exactly n digits at p; advances p.
inline bool digits(const char *&p, const char *e, int n, int &out) noexcept
{
    if (e - p < n)
        return false;
    int v = 0;
    for (int i = 0; i < n; ++i) {
        if (!isDigit(p[i]))
            return false;
        v = v * 10 + (p[i] - '0');
    }
    p += n;
    out = v;
    return true;
}

constexpr bool isLeap(int y) noexcept { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

constexpr int daysInMonth(int y, int m) noexcept
{
    constexpr int kDays[12] = { 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31 };
    return m == 2 && isLeap(y) ? 29 : kDays[m - 1];
}

// Fraction digits after the separator → nanoseconds (digits beyond the ninth are truncated).
inline bool fraction(const char *&p, const char *e, qint32 &nanos) noexcept
{
    if (p == e || !isDigit(*p))
        return false;
    qint32 v = 0;
    int n = 0;
    for (; p != e && isDigit(*p); ++p) {
        if (n < 9) {
            v = v * 10 + (*p - '0');
            ++n;
        }
    }
    static constexpr qint32 kScale[10]
        = { 1000000000, 100000000, 10000000, 1000000, 100000, 10000, 1000, 100, 10, 1 };
    nanos = v * kScale[n];
    return true;
}

// "Z", "UTC", "+hh", "+hhmm", "+hh:mm" (and '-'); optional leading space. Empty = no zone.
bool zoneSuffix(const char *&p, const char *e, bool &hasZone, qint32 &offset) noexcept
{
    if (p != e && *p == ' ')
        ++p;
    if (p == e) {
        hasZone = false;
        return true;
    }
    hasZone = true;
    offset = 0;
    if (*p == 'Z' || *p == 'z') {
        ++p;
        return p == e;
    }
    if (e - p >= 3 && (p[0] == 'U' || p[0] == 'G')
        && (std::string_view(p, 3) == "UTC" || std::string_view(p, 3) == "GMT")) {
        p += 3;
        if (p == e)
            return true;
    }
    if (*p != '+' && *p != '-')
        return false;
    const int sign = *p == '-' ? -1 : 1;
    ++p;
    int hh = 0, mm = 0;
    if (!digits(p, e, 2, hh))
        return false;
    if (p != e) {
        if (*p == ':')
            ++p;
        if (!digits(p, e, 2, mm))
            return false;
    }
    if (p != e || hh > 18 || mm > 59)
        return false;
    offset = sign * (hh * 3600 + mm * 60);
    return true;
}

// Fixed offsets written by users: "UTC", "Z", "GMT", "+02:00", "-0500", "UTC+2", "UTC-05:30".
std::optional<qint32> fixedOffsetFromName(const QString &name)
{
    QString s = name.trimmed();
    if (s.isEmpty() || s.compare(QLatin1String("UTC"), Qt::CaseInsensitive) == 0
        || s.compare(QLatin1String("Z"), Qt::CaseInsensitive) == 0
        || s.compare(QLatin1String("GMT"), Qt::CaseInsensitive) == 0)
        return 0;
    if (s.startsWith(QLatin1String("UTC"), Qt::CaseInsensitive)
        || s.startsWith(QLatin1String("GMT"), Qt::CaseInsensitive))
        s = s.mid(3);
    if (s.isEmpty() || (s[0] != QLatin1Char('+') && s[0] != QLatin1Char('-')))
        return std::nullopt;
    const int sign = s[0] == QLatin1Char('-') ? -1 : 1;
    const QStringList parts = s.mid(1).split(QLatin1Char(':'));
    bool okH = false, okM = true;
    int hh = 0, mm = 0;
    if (parts.size() == 1 && parts[0].size() == 4) {
        hh = parts[0].left(2).toInt(&okH);
        mm = parts[0].mid(2).toInt(&okM);
    } else if (parts.size() <= 2) {
        hh = parts[0].toInt(&okH);
        if (parts.size() == 2)
            mm = parts[1].toInt(&okM);
    }
    if (!okH || !okM || hh > 18 || mm > 59)
        return std::nullopt;
    return sign * (hh * 3600 + mm * 60);
}

qint64 floorDiv(qint64 a, qint64 b) noexcept
{
    qint64 q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0)))
        --q;
    return q;
}

} // namespace

qint64 TimeParser::daysFromCivil(int y, unsigned m, unsigned d) noexcept
{
    // H. Hinnant, "chrono-Compatible Low-Level Date Algorithms".
    y -= m <= 2;
    const qint64 era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = unsigned(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + qint64(doe) - 719468;
}

bool TimeParser::parseIsoLike(std::string_view text, CivilTime &out) noexcept
{
    text = trimmed(text);
    const char *p = text.data();
    const char *e = p + text.size();
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
    if (!digits(p, e, 4, y) || p == e || *p++ != '-' || !digits(p, e, 2, mo) || p == e || *p++ != '-'
        || !digits(p, e, 2, d))
        return false;
    if (mo < 1 || mo > 12 || d < 1 || d > daysInMonth(y, mo))
        return false;
    out = CivilTime {};
    if (p != e) {
        if (*p != 'T' && *p != 't' && *p != ' ')
            return false;
        ++p;
        if (!digits(p, e, 2, h) || p == e || *p++ != ':' || !digits(p, e, 2, mi))
            return false;
        if (p != e && *p == ':') {
            ++p;
            if (!digits(p, e, 2, s))
                return false;
            if (p != e && (*p == '.' || *p == ',')) {
                ++p;
                if (!fraction(p, e, out.nanos))
                    return false;
            }
        }
        if (h > 23 || mi > 59 || s > 60)
            return false;
        if (!zoneSuffix(p, e, out.hasZone, out.zoneOffsetS))
            return false;
    }
    out.localSeconds = daysFromCivil(y, unsigned(mo), unsigned(d)) * kSecondsPerDay + h * 3600 + mi * 60 + s;
    out.hasDate = true;
    return true;
}

bool TimeParser::parseHms(std::string_view text, CivilTime &out) noexcept
{
    text = trimmed(text);
    const char *p = text.data();
    const char *e = p + text.size();
    int h = 0, mi = 0, s = 0;
    if (e - p >= 2 && isDigit(p[0]) && isDigit(p[1])) {
        digits(p, e, 2, h);
    } else if (!digits(p, e, 1, h)) {
        return false;
    }
    if (p == e || *p++ != ':' || !digits(p, e, 2, mi) || p == e || *p++ != ':' || !digits(p, e, 2, s))
        return false;
    out = CivilTime {};
    if (p != e && (*p == '.' || *p == ',')) {
        ++p;
        if (!fraction(p, e, out.nanos))
            return false;
    }
    if (h > 23 || mi > 59 || s > 60)
        return false;
    if (!zoneSuffix(p, e, out.hasZone, out.zoneOffsetS))
        return false;
    out.localSeconds = h * 3600 + mi * 60 + s;
    out.hasDate = false;
    return true;
}

bool TimeParser::parseDecimal(std::string_view text, TimeNs unitNs, TimeNs &out) noexcept
{
    text = trimmed(text);
    const char *p = text.data();
    const char *e = p + text.size();
    bool negative = false;
    if (p != e && (*p == '+' || *p == '-')) {
        negative = *p == '-';
        ++p;
    }
    qint64 whole = 0;
    int intDigits = 0;
    for (; p != e && isDigit(*p); ++p, ++intDigits) {
        if (__builtin_mul_overflow(whole, qint64(10), &whole)
            || __builtin_add_overflow(whole, *p - '0', &whole))
            return false;
    }
    // Fraction: keep as many digits as the unit resolves (unitNs = 10^k ns → 9 - k digits... any).
    qint64 fracNs = 0;
    int fracDigits = 0;
    if (p != e && (*p == '.' || *p == ',')) {
        ++p;
        qint64 scale = unitNs;
        for (; p != e && isDigit(*p); ++p, ++fracDigits) {
            if (scale >= 10) {
                scale /= 10;
                fracNs += (*p - '0') * scale;
            }
        }
    }
    if (intDigits + fracDigits == 0)
        return false;
    if (p != e) {
        if (*p != 'e' && *p != 'E')
            return false;
        // Scientific notation is rare in time columns: accept it through a double.
        double v = 0;
        const auto r = std::from_chars(text.data(), e, v);
        if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
            return false;
        const double ns = v * double(unitNs);
        if (std::fabs(ns) > 9.2e18)
            return false;
        out = TimeNs(std::llround(ns));
        return true;
    }
    qint64 ns = 0;
    if (__builtin_mul_overflow(whole, unitNs, &ns) || __builtin_add_overflow(ns, fracNs, &ns))
        return false;
    out = negative ? -ns : ns;
    return true;
}

std::optional<TimeFormat> TimeParser::formatFromName(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n.isEmpty() || n == QLatin1String("auto"))
        return TimeFormat::Auto;
    if (n == QLatin1String("iso") || n == QLatin1String("iso8601"))
        return TimeFormat::Iso;
    if (n == QLatin1String("datetime"))
        return TimeFormat::DateTime;
    if (n == QLatin1String("epoch_s") || n == QLatin1String("epoch"))
        return TimeFormat::EpochSeconds;
    if (n == QLatin1String("epoch_ms"))
        return TimeFormat::EpochMillis;
    if (n == QLatin1String("hms"))
        return TimeFormat::Hms;
    if (n == QLatin1String("relative"))
        return TimeFormat::Relative;
    return std::nullopt;
}

QString TimeParser::formatName(TimeFormat format)
{
    switch (format) {
    case TimeFormat::Auto:
        return QStringLiteral("auto");
    case TimeFormat::Iso:
        return QStringLiteral("iso");
    case TimeFormat::DateTime:
        return QStringLiteral("datetime");
    case TimeFormat::EpochSeconds:
        return QStringLiteral("epoch_s");
    case TimeFormat::EpochMillis:
        return QStringLiteral("epoch_ms");
    case TimeFormat::Hms:
        return QStringLiteral("hms");
    case TimeFormat::Relative:
        return QStringLiteral("relative");
    }
    return {};
}

QString TimeParser::formatNames()
{
    return QStringLiteral("auto, iso, datetime, epoch_s, epoch_ms, hms, relative");
}

Expected<TimeParser> TimeParser::create(const Settings &settings)
{
    TimeParser parser;
    parser.m_settings = settings;
    if (const auto fixed = fixedOffsetFromName(settings.timezone)) {
        parser.m_fixedZone = true;
        parser.m_fixedOffsetS = *fixed;
    } else {
        QTimeZone zone(settings.timezone.trimmed().toUtf8());
        if (!zone.isValid())
            return makeError(QStringLiteral("unknown time zone \"%1\" (use UTC, an offset like +02:00 or an "
                                            "IANA name like Europe/Berlin)")
                                 .arg(excerpt(settings.timezone)));
        parser.m_fixedZone = false;
        parser.m_zone = zone;
    }
    if (settings.date.isValid()) {
        parser.m_dateLocalSeconds = daysFromCivil(settings.date.year(), unsigned(settings.date.month()),
                                        unsigned(settings.date.day()))
            * kSecondsPerDay;
    }
    if (settings.relativeBase) {
        parser.m_relativeBase = *settings.relativeBase;
    } else if (settings.date.isValid()) {
        parser.m_relativeBase = saturatingMul(
            parser.m_dateLocalSeconds - parser.zoneOffsetForLocal(parser.m_dateLocalSeconds).offsetS,
            kNsPerSecond);
    }
    if (settings.format == TimeFormat::Hms && !settings.date.isValid())
        return makeError(QStringLiteral("time format hms (time of day) needs a date; set the date option"));
    return parser;
}

std::optional<TimeFormat> TimeParser::detectFormat(const std::vector<std::string_view> &samples)
{
    int iso = 0, isoWithT = 0, hms = 0, numeric = 0;
    double maxMagnitude = 0;
    int considered = 0;
    for (std::string_view raw : samples) {
        const std::string_view s = trimmed(raw);
        if (s.empty())
            continue;
        ++considered;
        CivilTime civil;
        if (parseIsoLike(s, civil)) {
            ++iso;
            if (s.find_first_of("Tt") != std::string_view::npos)
                ++isoWithT;
            continue;
        }
        if (parseHms(s, civil)) {
            ++hms;
            continue;
        }
        TimeNs dummy = 0;
        if (parseDecimal(s, 1, dummy)) {
            double v = 0;
            std::string_view num = s.front() == '+' ? s.substr(1) : s;
            if (std::from_chars(num.data(), num.data() + num.size(), v).ec == std::errc()) {
                ++numeric;
                maxMagnitude = std::max(maxMagnitude, std::fabs(v));
            }
        }
    }
    const int best = std::max({ iso, hms, numeric });
    if (best == 0 || 2 * best < considered)
        return std::nullopt;
    if (best == iso)
        return isoWithT * 2 >= iso ? TimeFormat::Iso : TimeFormat::DateTime;
    if (best == hms)
        return TimeFormat::Hms;
    if (maxMagnitude > 1e11)
        return TimeFormat::EpochMillis;
    if (maxMagnitude >= 1e8)
        return TimeFormat::EpochSeconds;
    return TimeFormat::Relative;
}

Status TimeParser::resolve(const std::vector<std::string_view> &samples)
{
    if (m_settings.format != TimeFormat::Auto)
        return Ok {};
    const auto detected = detectFormat(samples);
    if (!detected)
        return makeError(
            QStringLiteral("time format not recognised; set time_format to one of: %1").arg(formatNames()));
    if (*detected == TimeFormat::Hms && !m_settings.date.isValid())
        return makeError(
            QStringLiteral("times are times of day (hh:mm:ss) without a date; set the date option"));
    m_settings.format = *detected;
    return Ok {};
}

TimeParser::LocalOffset TimeParser::zoneOffsetForLocal(qint64 localSeconds) const noexcept
{
    if (m_fixedZone)
        return { m_fixedOffsetS, false };
    constexpr qint64 kSlot = 900;
    const qint64 slot = floorDiv(localSeconds, kSlot);
    const auto it = m_offsetCache.find(slot);
    if (it != m_offsetCache.end())
        return it->second;
    const qint64 start = slot * kSlot;
    const qint64 day = floorDiv(start, kSecondsPerDay);
    const int secOfDay = int(start - day * kSecondsPerDay);
    const QDateTime local(QDate::fromJulianDay(day + 2440588), QTime(0, 0).addSecs(secOfDay), m_zone);
    // Qt 6.4 makes a local time in a gap invalid; its offset is then the one before the change.
    const LocalOffset offset { qint32(local.offsetFromUtc()), !local.isValid() };
    if (m_offsetCache.size() > 100000)
        m_offsetCache.clear();
    m_offsetCache.emplace(slot, offset);
    return offset;
}

bool TimeParser::localToUtc(const CivilTime &civil, TimeNs &out) const noexcept
{
    const qint64 local = civil.hasDate ? civil.localSeconds : m_dateLocalSeconds + civil.localSeconds;
    LocalOffset offset { civil.zoneOffsetS, false };
    if (!civil.hasZone)
        offset = zoneOffsetForLocal(local);
    // Years beyond 1677–2262 do not fit: saturate, so the reader refuses the row as out of range.
    out = saturatingAdd(saturatingMul(local - offset.offsetS, kNsPerSecond), civil.nanos);
    return !offset.inGap;
}

TimeNs TimeParser::toUtc(const CivilTime &civil) const noexcept
{
    TimeNs out = 0;
    (void)localToUtc(civil, out);
    return out;
}

bool TimeParser::isInDstGap(std::string_view text) const noexcept
{
    if (m_fixedZone)
        return false;
    CivilTime civil;
    const bool parsed = m_settings.format == TimeFormat::Hms ? parseHms(text, civil)
        : m_settings.format == TimeFormat::Iso || m_settings.format == TimeFormat::DateTime
        ? parseIsoLike(text, civil)
        : false;
    if (parsed && !civil.hasDate)
        civil.localSeconds += qint64(m_sequenceDay) * kSecondsPerDay;
    TimeNs ignored = 0;
    return parsed && !civil.hasZone && !localToUtc(civil, ignored);
}

bool TimeParser::parseInSequence(std::string_view text, TimeNs &out) noexcept
{
    constexpr int kMaxSequenceDays = 1'000'000; // 2700 years: far beyond 2099, and no int overflow
    if (m_settings.format != TimeFormat::Hms)
        return parse(text, out);
    CivilTime civil;
    if (!parseHms(text, civil))
        return false;
    constexpr qint64 kHalfDayNs = 12 * 3600 * kNsPerSecond;
    const qint64 timeOfDay = civil.localSeconds * kNsPerSecond + civil.nanos; // < 2 days: no overflow
    if (m_previousTimeOfDayNs >= 0) {
        if (timeOfDay < m_previousTimeOfDayNs - kHalfDayNs)
            m_sequenceDay = std::min(m_sequenceDay + 1, kMaxSequenceDays); // beyond: out of range anyway
        else if (timeOfDay > m_previousTimeOfDayNs + kHalfDayNs && m_sequenceDay > 0)
            --m_sequenceDay;
    }
    m_previousTimeOfDayNs = timeOfDay;
    civil.localSeconds += qint64(m_sequenceDay) * kSecondsPerDay;
    return localToUtc(civil, out);
}

bool TimeParser::parse(std::string_view text, TimeNs &out) const noexcept
{
    CivilTime civil;
    switch (m_settings.format) {
    case TimeFormat::Iso:
    case TimeFormat::DateTime:
        return parseIsoLike(text, civil) && localToUtc(civil, out);
    case TimeFormat::Hms:
        return parseHms(text, civil) && localToUtc(civil, out);
    case TimeFormat::EpochSeconds:
        return parseDecimal(text, kNsPerSecond, out);
    case TimeFormat::EpochMillis:
        return parseDecimal(text, kNsPerMs, out);
    case TimeFormat::Relative: {
        TimeNs rel = 0;
        if (!parseDecimal(text, kNsPerSecond, rel))
            return false;
        out = saturatingAdd(m_relativeBase, rel);
        return true;
    }
    case TimeFormat::Auto:
        break;
    }
    return false;
}

} // namespace skytrace
