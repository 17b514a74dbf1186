#include "io/dataflashparser.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace skytrace {

namespace {

// −v, saturating at INT64_MIN (whose negation does not exist).
constexpr std::int64_t saturatingNegate(std::int64_t v) noexcept
{
    return v == std::numeric_limits<std::int64_t>::min() ? std::numeric_limits<std::int64_t>::max() : -v;
}

} // namespace

static_assert(std::endian::native == std::endian::little, "DataFlash is little-endian; so is this reader");

namespace {

constexpr std::uint8_t kHead1 = 0xa3;
constexpr std::uint8_t kHead2 = 0x95;
constexpr int kFmtType = 128;
constexpr int kFmtLength = 89; // 3 + B B n(4) N(16) Z(64)
constexpr int kHeaderSize = 3;

// Bytes of a format character; 0 for an unknown one.
int codeSize(char c) noexcept
{
    switch (c) {
    case 'b':
    case 'B':
    case 'M':
        return 1;
    case 'h':
    case 'H':
    case 'c':
    case 'C':
    case 'g':
        return 2;
    case 'i':
    case 'I':
    case 'f':
    case 'e':
    case 'E':
    case 'L':
    case 'n':
        return 4;
    case 'd':
    case 'q':
    case 'Q':
        return 8;
    case 'N':
        return 16;
    case 'Z':
    case 'a':
        return 64;
    default:
        return 0;
    }
}

// The scale a character implies (centi-units, 1e-7 degrees); 0 when it implies none.
double codeScale(char c) noexcept
{
    switch (c) {
    case 'c':
    case 'C':
    case 'e':
    case 'E':
        return 0.01;
    case 'L':
        return 1e-7;
    default:
        return 0;
    }
}

bool isPlainInteger(char c) noexcept
{
    return c == 'b' || c == 'B' || c == 'h' || c == 'H' || c == 'i' || c == 'I' || c == 'q' || c == 'Q'
        || c == 'M';
}

template<typename T>
T load(const std::uint8_t *p) noexcept
{
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

double halfToDouble(std::uint16_t h) noexcept
{
    const int sign = h >> 15, exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
    double v;
    if (exponent == 0)
        v = std::ldexp(mantissa, -24);
    else if (exponent == 31)
        v = mantissa ? kNaN : std::numeric_limits<double>::infinity();
    else
        v = std::ldexp(mantissa + 1024, exponent - 25);
    return sign ? -v : v;
}

// A NUL-padded text field.
QByteArray text(const std::uint8_t *p, int size)
{
    const auto *end = static_cast<const std::uint8_t *>(std::memchr(p, 0, size_t(size)));
    return QByteArray(reinterpret_cast<const char *>(p), end ? int(end - p) : size);
}

QString printable(const QByteArray &bytes)
{
    QString out;
    for (const char c : bytes.left(64))
        out += (c >= 0x20 && c < 0x7f) ? QChar::fromLatin1(c) : QChar(u'?');
    return out;
}

// ArduPilot's multipliers (LogStructure.h), for logs with FMTU but without MULT messages.
QHash<char, double> defaultMultipliers()
{
    return { { '-', 0 }, { '?', 1 }, { '2', 1e2 }, { '1', 1e1 }, { '0', 1 }, { 'A', 1e-1 }, { 'B', 1e-2 },
        { 'C', 1e-3 }, { 'D', 1e-4 }, { 'E', 1e-5 }, { 'F', 1e-6 }, { 'G', 1e-7 }, { 'I', 1e-9 },
        { '!', 3.6 }, { '/', 3600 } };
}

DataflashFormat fmtFormat()
{
    DataflashFormat f;
    f.type = kFmtType;
    f.length = kFmtLength;
    f.name = "FMT";
    f.format = "BBnNZ";
    f.columns = { "Type", "Length", "Name", "Format", "Columns" };
    return f;
}

class Parser
{
public:
    Parser(std::span<const std::uint8_t> bytes, const QString &path, const DataflashParser::WantFn &want,
        const DataflashParser::MessageFn &onMessage)
        : m_data(bytes.data())
        , m_size(qint64(bytes.size()))
        , m_path(path)
        , m_want(want)
        , m_onMessage(onMessage)
    {
        m_summary.formats[kFmtType] = fmtFormat();
        m_summary.multipliers = defaultMultipliers();
    }

    Expected<DataflashSummary> run()
    {
        qint64 pos = 0;
        while (pos < m_size) {
            const DataflashFormat *format = formatAt(pos);
            if (!format) {
                if (m_size - pos < kHeaderSize && m_fmtMessages > 0 && m_data[pos] == kHead1) {
                    cutOff(pos, m_size - pos, kHeaderSize);
                    break;
                }
                pos = resync(pos);
                continue;
            }
            if (m_size - pos < format->length) {
                cutOff(pos, m_size - pos, format->length);
                break;
            }
            const std::uint8_t *message = m_data + pos;
            ++m_summary.messages;
            if (format->type == kFmtType) {
                readFmt(message, pos);
            } else {
                if (format->name == "MULT")
                    readMult(*format, message);
                else if (format->name == "FMTU")
                    readFmtu(*format, message);
                if (m_wanted[size_t(format->type)] && m_onMessage)
                    m_onMessage(*format, message, pos);
            }
            pos += format->length;
        }
        if (m_fmtMessages == 0)
            return makeError(m_size == 0
                    ? QStringLiteral("the file is empty")
                    : QStringLiteral("not an ArduPilot DataFlash log (no FMT message: no bytes "
                                     "A3 95 80 with a valid format)"),
                m_path);
        if (m_summary.truncated)
            warn(m_cutOffset,
                QStringLiteral("the last message is cut off (the file ends after %1 of its %2 bytes); "
                               "the log was read up to it")
                    .arg(m_cutHave)
                    .arg(m_cutNeed));
        return std::move(m_summary);
    }

private:
    void warn(qint64 offset, const QString &message)
    {
        if (m_summary.warnings.size() < DataflashParser::kMaxWarnings)
            m_summary.warnings << QStringLiteral("byte %1: %2").arg(offset).arg(message);
    }

    void cutOff(qint64 pos, qint64 have, qint64 need)
    {
        m_summary.truncated = true;
        m_cutOffset = pos;
        m_cutHave = have;
        m_cutNeed = need;
    }

    // The format of a message starting at pos, or nullptr when none starts there.
    const DataflashFormat *formatAt(qint64 pos) const
    {
        if (m_size - pos < kHeaderSize || m_data[pos] != kHead1 || m_data[pos + 1] != kHead2)
            return nullptr;
        const auto &f = m_summary.formats[m_data[pos + 2]];
        return f ? &*f : nullptr;
    }

    // From bytes that start no known message to the next that does (or the end).
    qint64 resync(qint64 from)
    {
        qint64 pos = from + 1;
        while (pos < m_size) {
            const auto *hit
                = static_cast<const std::uint8_t *>(std::memchr(m_data + pos, kHead1, size_t(m_size - pos)));
            if (!hit) {
                pos = m_size;
                break;
            }
            pos = qint64(hit - m_data);
            if (formatAt(pos))
                break;
            if (m_size - pos < kHeaderSize && m_fmtMessages > 0) {
                // A header cut by the end of the file: the cut-off warning says it.
                m_summary.corruptBytes += pos - from;
                if (pos > from)
                    warn(from,
                        QStringLiteral("%1 bytes that start no known message were skipped").arg(pos - from));
                return pos;
            }
            ++pos;
        }
        m_summary.corruptBytes += pos - from;
        // Garbage before the first FMT is not worth a warning per run; one note will do.
        if (m_fmtMessages > 0 || !m_warnedLeading) {
            m_warnedLeading = true;
            warn(from,
                pos < m_size
                    ? QStringLiteral("%1 bytes that start no known message were skipped").arg(pos - from)
                    : QStringLiteral("%1 bytes at the end start no known message; skipped").arg(pos - from));
        }
        return pos;
    }

    void readFmt(const std::uint8_t *m, qint64 offset)
    {
        DataflashFormat f;
        f.type = m[3];
        f.length = m[4];
        f.name = text(m + 5, 4);
        f.format = text(m + 9, 16);
        f.columns = text(m + 25, 64).split(',');
        f.offset = offset;
        int size = kHeaderSize;
        bool knownCodes = !f.format.isEmpty();
        for (const char c : f.format) {
            knownCodes = knownCodes && codeSize(c) > 0;
            size += codeSize(c);
        }
        if (f.type == kFmtType) {
            ++m_fmtMessages;
            if (f.length != kFmtLength || f.format != "BBnNZ")
                warn(offset, QStringLiteral("an FMT redefines FMT itself; ignored"));
            return;
        }
        if (f.name.isEmpty() || !knownCodes || size != f.length || f.columns.size() != f.format.size()) {
            QString why;
            if (!knownCodes)
                why = QStringLiteral("its format \"%1\" has an unknown character").arg(printable(f.format));
            else if (size != f.length)
                why = QStringLiteral("it says %1 bytes, its format \"%2\" makes %3")
                          .arg(f.length)
                          .arg(printable(f.format))
                          .arg(size);
            else
                why = QStringLiteral("its format \"%1\" has %2 fields but %3 columns")
                          .arg(printable(f.format))
                          .arg(f.format.size())
                          .arg(f.columns.size());
            warn(offset,
                QStringLiteral("the FMT of type %1 (%2) is refused: %3; its messages are skipped")
                    .arg(f.type)
                    .arg(printable(f.name), why));
            m_summary.formats[size_t(f.type)].reset();
            m_wanted[size_t(f.type)] = false;
            return;
        }
        ++m_fmtMessages;
        m_wanted[size_t(f.type)] = m_want && m_want(f);
        m_summary.formats[size_t(f.type)] = std::move(f);
    }

    void readMult(const DataflashFormat &format, const std::uint8_t *m)
    {
        const auto id = format.find("Id");
        const auto mult = format.find("Mult");
        if (id && mult && (mult->code == 'd' || mult->code == 'f'))
            m_summary.multipliers.insert(char(id->integer(m)), mult->value(m));
    }

    void readFmtu(const DataflashFormat &format, const std::uint8_t *m)
    {
        const auto type = format.find("FmtType");
        const int multIndex = format.indexOf("MultIds");
        if (!type || multIndex < 0 || format.format[multIndex] != 'N')
            return;
        const auto ids = format.find("MultIds");
        auto &target = m_summary.formats[size_t(type->integer(m) & 0xff)];
        if (!target || target->type == kFmtType)
            return;
        m_summary.sawFmtu = true;
        target->multIds = text(m + ids->offset, 16);
        target->multipliers.assign(size_t(target->columns.size()), 1.0);
        for (qsizetype i = 0; i < target->multIds.size() && i < target->columns.size(); ++i) {
            const double v = m_summary.multipliers.value(target->multIds[i], 1.0);
            target->multipliers[size_t(i)] = v == 0 ? 1.0 : v; // '-': none
        }
    }

    const std::uint8_t *m_data;
    qint64 m_size;
    const QString &m_path;
    const DataflashParser::WantFn &m_want;
    const DataflashParser::MessageFn &m_onMessage;
    DataflashSummary m_summary;
    std::array<bool, 256> m_wanted {};
    qint64 m_fmtMessages = 0;
    bool m_warnedLeading = false;
    qint64 m_cutOffset = 0, m_cutHave = 0, m_cutNeed = 0;
};

} // namespace

double DataflashField::value(const std::uint8_t *m) const noexcept
{
    const std::uint8_t *p = m + offset;
    double v;
    switch (code) {
    case 'b':
        v = load<std::int8_t>(p);
        break;
    case 'B':
    case 'M':
        v = *p;
        break;
    case 'h':
    case 'c':
        v = load<std::int16_t>(p);
        break;
    case 'H':
    case 'C':
        v = load<std::uint16_t>(p);
        break;
    case 'i':
    case 'e':
    case 'L':
        v = load<std::int32_t>(p);
        break;
    case 'I':
    case 'E':
        v = load<std::uint32_t>(p);
        break;
    case 'q':
        v = double(load<std::int64_t>(p));
        break;
    case 'Q':
        v = double(load<std::uint64_t>(p));
        break;
    case 'f':
        v = load<float>(p);
        break;
    case 'd':
        v = load<double>(p);
        break;
    case 'g':
        v = halfToDouble(load<std::uint16_t>(p));
        break;
    default:
        return kNaN;
    }
    return v * scale;
}

std::int64_t DataflashField::integer(const std::uint8_t *m) const noexcept
{
    const std::uint8_t *p = m + offset;
    switch (code) {
    case 'q':
        return load<std::int64_t>(p);
    case 'Q': {
        const std::uint64_t v = load<std::uint64_t>(p);
        return v > std::uint64_t(std::numeric_limits<std::int64_t>::max())
            ? std::numeric_limits<std::int64_t>::max()
            : std::int64_t(v);
    }
    default: {
        const double v = DataflashField { code, offset, 1.0 }.value(m);
        return std::isfinite(v) && std::abs(v) < 9e18 ? std::int64_t(v) : 0;
    }
    }
}

std::optional<DataflashField> DataflashFormat::find(const QByteArray &column) const
{
    const int index = indexOf(column);
    if (index < 0 || index >= format.size())
        return std::nullopt;
    DataflashField f;
    f.offset = kHeaderSize;
    for (int i = 0; i < index; ++i)
        f.offset += codeSize(format[i]);
    f.code = format[index];
    if (const double s = codeScale(f.code); s > 0)
        f.scale = s;
    else if (isPlainInteger(f.code) && size_t(index) < multipliers.size())
        f.scale = multipliers[size_t(index)];
    return f;
}

Expected<DataflashSummary> DataflashParser::parse(
    std::span<const std::uint8_t> bytes, const QString &path, const WantFn &want, const MessageFn &onMessage)
{
    return Parser(bytes, path, want, onMessage).run();
}

namespace {

constexpr std::int64_t kGpsEpochUnix = 315964800; // 1980-01-06T00:00:00Z
constexpr std::int64_t kSecondsPerWeek = 604800;

constexpr std::int64_t daysFromCivil(int y, unsigned m, unsigned d) noexcept
{
    y -= m <= 2;
    const int era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = unsigned(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return std::int64_t(era) * 146097 + std::int64_t(doe) - 719468;
}

// The UTC dates from which GPS time was one more second ahead of UTC (IERS Bulletin C).
struct LeapDate
{
    int year;
    unsigned month;
};
constexpr LeapDate kLeapDates[] = { { 1981, 7 }, { 1982, 7 }, { 1983, 7 }, { 1985, 7 }, { 1988, 1 },
    { 1990, 1 }, { 1991, 1 }, { 1992, 7 }, { 1993, 7 }, { 1994, 7 }, { 1996, 1 }, { 1997, 7 }, { 1999, 1 },
    { 2006, 1 }, { 2009, 1 }, { 2012, 7 }, { 2015, 7 }, { 2017, 1 } };

} // namespace

int gpsLeapSeconds(std::int64_t gpsSeconds) noexcept
{
    int leap = 0;
    for (const LeapDate &d : kLeapDates) {
        const std::int64_t utc = daysFromCivil(d.year, d.month, 1) * 86400;
        // In effect from that UTC midnight, which is GPS time utc − epoch + (leap + 1).
        if (gpsSeconds >= utc - kGpsEpochUnix + leap + 1)
            ++leap;
        else
            break;
    }
    return leap;
}

std::int64_t gpsToUtcUs(std::int64_t week, std::int64_t msOfWeek) noexcept
{
    const std::int64_t gpsMs = week * kSecondsPerWeek * 1000 + msOfWeek;
    const int leap = gpsLeapSeconds(gpsMs / 1000);
    return (kGpsEpochUnix * 1000 + gpsMs - std::int64_t(leap) * 1000) * 1000;
}

namespace {

struct GpsLayout
{
    std::optional<DataflashField> timeUs, status, week, ms, lat, lng, alt, instance;
    qint64 formatOffset = -1; // the FMT it was made for
};

struct Sample
{
    std::int64_t timeUs = 0;
    std::int64_t utcUs = 0; // 0: none
    double lat = kNaN, lon = kNaN, alt = kNaN;
    int status = -1; // -1: POS, which has none
    int leap = 0; // GPS−UTC applied to utcUs
    qint64 offset = 0;
};

// A 3-D fix with a position (a forged FMT may make Lat a float, and NaN); POS has no status: a
// position off 0, 0 (where the EKF starts without an origin) is its fix.
bool hasFix(const Sample &s)
{
    if (!std::isfinite(s.lat) || !std::isfinite(s.lon))
        return false;
    return s.status >= 0 ? s.status >= 3 : !(s.lat == 0 && s.lon == 0);
}

} // namespace

Expected<DataflashGpsTrack> readDataflashGps(
    std::span<const std::uint8_t> bytes, const QString &path, const DataflashGpsOptions &options)
{
    const bool wantPos = options.message == "POS";
    if (!wantPos && options.message != "GPS")
        return makeError(QStringLiteral("the DataFlash message \"%1\" is not a track (use GPS or POS)")
                             .arg(printable(options.message)),
            path);
    std::array<GpsLayout, 256> layouts;
    QHash<int, std::vector<Sample>> gps; // by instance
    std::vector<Sample> pos;
    const auto want = [&](const DataflashFormat &f) {
        return f.name == "GPS" || f.name == "GPS2" || (wantPos && f.name == "POS");
    };
    const auto onMessage = [&](const DataflashFormat &f, const std::uint8_t *m, qint64 offset) {
        GpsLayout &l = layouts[size_t(f.type)];
        if (l.formatOffset != f.offset) {
            l = {};
            l.formatOffset = f.offset;
            l.timeUs = f.find("TimeUS");
            l.status = f.find("Status");
            l.week = f.find("GWk");
            l.ms = f.find("GMS");
            l.lat = f.find("Lat");
            l.lng = f.find("Lng");
            l.alt = f.find("Alt");
            l.instance = f.find("I");
        }
        if (!l.lat || !l.lng)
            return;
        Sample s;
        s.offset = offset;
        s.timeUs = l.timeUs ? l.timeUs->integer(m) : 0;
        s.lat = l.lat->value(m);
        s.lon = l.lng->value(m);
        s.alt = l.alt ? l.alt->value(m) : kNaN;
        if (f.name == "POS") {
            pos.push_back(s);
            return;
        }
        s.status = l.status ? int(l.status->integer(m)) : 0;
        if (l.week && l.ms) {
            const std::int64_t week = l.week->integer(m), ms = l.ms->integer(m);
            if (week > 0 && week < 10000 && ms >= 0 && ms < kSecondsPerWeek * 1000) {
                s.utcUs = gpsToUtcUs(week, ms);
                s.leap = gpsLeapSeconds(week * kSecondsPerWeek + ms / 1000);
            }
        }
        const int instance = l.instance ? int(l.instance->integer(m)) : f.name == "GPS2" ? 1 : 0;
        gps[instance].push_back(s);
    };
    auto summary = DataflashParser::parse(bytes, path, want, onMessage);
    if (!summary)
        return summary.error();

    DataflashGpsTrack out;
    out.message = options.message;
    // The instance: the lowest with a 3-D fix (or the one asked for).
    QList<int> instances = gps.keys();
    std::sort(instances.begin(), instances.end());
    int chosen = -1;
    for (const int i : instances) {
        if (options.instance >= 0 && i != options.instance)
            continue;
        const auto &samples = gps[i];
        if (std::any_of(
                samples.begin(), samples.end(), [](const Sample &s) { return hasFix(s) && s.utcUs > 0; })) {
            chosen = i;
            break;
        }
    }
    const QString gpsName = options.instance >= 0 ? QStringLiteral("GPS instance %1").arg(options.instance)
                                                  : QStringLiteral("GPS");
    if (chosen < 0) {
        if (gps.isEmpty())
            return makeError(QStringLiteral("the DataFlash log has no GPS data (no GPS messages)"), path);
        QStringList seen;
        for (const int i : instances)
            seen << QStringLiteral("instance %1: %2 messages").arg(i).arg(gps[i].size());
        return makeError(
            QStringLiteral("the DataFlash log has no 3-D GPS fix with a GPS time in %1 (Status < 3 or "
                           "GWk 0 throughout; %2)")
                .arg(gpsName, seen.join(QStringLiteral(", "))),
            path);
    }
    const std::vector<Sample> &chosenGps = gps[chosen];
    const Sample *anchor = nullptr;
    for (const Sample &s : chosenGps)
        if (hasFix(s) && s.utcUs > 0) {
            anchor = &s;
            break;
        }
    // Saturating: a forged log may hold any clock values (the range check then refuses the time).
    const std::int64_t offsetUs = saturatingAdd(anchor->utcUs, saturatingNegate(anchor->timeUs));
    const std::vector<Sample> &samples = wantPos ? pos : chosenGps;
    out.instance = wantPos ? 0 : chosen;
    out.samples = qint64(samples.size());
    qint64 fromOffset = 0;
    for (const Sample &s : samples) {
        if (!hasFix(s)) {
            ++out.noFix;
            continue;
        }
        std::int64_t utc = s.utcUs;
        if (utc <= 0) {
            utc = saturatingAdd(s.timeUs, offsetUs);
            ++fromOffset;
        }
        GeoFix fix;
        fix.t = saturatingMul(utc, 1000);
        fix.lat = s.lat;
        fix.lon = s.lon;
        fix.alt = s.alt;
        fix.sourceLine = s.offset;
        out.fixes.push_back(fix);
    }
    if (wantPos && pos.empty())
        return makeError(QStringLiteral("the DataFlash log has no POS messages"), path);
    const QString anchorText
        = QStringLiteral("TimeUS + %1 s (GWk/GMS of the GPS fix at byte %2, GPS−UTC %3 s)")
              .arg(double(offsetUs) * 1e-6, 0, 'f', 6)
              .arg(anchor->offset)
              .arg(anchor->leap);
    if (fromOffset == 0)
        out.timeBase = QStringLiteral("GWk/GMS of each fix, GPS−UTC %1 s").arg(anchor->leap);
    else if (fromOffset == qint64(out.fixes.size()))
        out.timeBase = anchorText;
    else
        out.timeBase = QStringLiteral("GWk/GMS of each fix; where GWk is 0, %1").arg(anchorText);
    out.summary = std::move(summary).value();
    return out;
}

} // namespace skytrace
