#include "io/tlogparser.h"

#include "data/timestamp.h"
#include "io/tlogmessages.h"

#include <QMap>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <optional>

namespace skytrace {

static_assert(
    std::endian::native == std::endian::little, "MAVLink payloads are little-endian; so is this reader");

namespace {

constexpr std::uint8_t kMagicV1 = 0xfe;
constexpr std::uint8_t kMagicV2 = 0xfd;
constexpr int kStampSize = 8;
constexpr int kHeaderV1 = 6; // magic, length, sequence, system, component, id
constexpr int kHeaderV2 = 10; // magic, length, incompat, compat, sequence, system, component, id × 3
constexpr int kCrcSize = 2;
constexpr int kSignatureSize = 13;
constexpr std::uint8_t kIncompatSigned = 0x01;
// Before 2000-01-01 a µs count is a time since boot, not a Unix time.
constexpr std::uint64_t kUnixUsMin = 946'684'800ULL * 1'000'000ULL;

// X.25 / MCRF4XX, as the MAVLink serialisation spec gives it.
std::uint16_t crcAccumulate(std::uint8_t b, std::uint16_t crc) noexcept
{
    std::uint8_t t = std::uint8_t(b ^ std::uint8_t(crc & 0xff));
    t = std::uint8_t(t ^ std::uint8_t(t << 4));
    return std::uint16_t((crc >> 8) ^ (std::uint16_t(t) << 8) ^ (std::uint16_t(t) << 3) ^ (t >> 4));
}

template<typename T>
T load(const std::uint8_t *p) noexcept
{
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

std::uint64_t loadBigEndian64(const std::uint8_t *p) noexcept
{
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
        v = (v << 8) | p[i];
    return v;
}

enum class Frame
{
    Checked, // complete, CRC right
    Unknown, // complete, an id without a definition: unchecked
    BadCrc, // complete, CRC wrong
    Truncated, // a start cut off by the end of the bytes
    NotARecord,
};

struct FrameInfo
{
    Frame kind = Frame::NotARecord;
    qint64 size = 0; // of the whole record, timestamp included
    int version = 1;
    std::uint32_t id = 0;
    int header = 0;
    int length = 0; // payload bytes sent
    bool isSigned = false;
    const MavlinkMessageInfo *info = nullptr;
};

FrameInfo examine(std::span<const std::uint8_t> bytes, qint64 pos)
{
    FrameInfo f;
    const qint64 size = qint64(bytes.size());
    const qint64 frame = pos + kStampSize;
    if (frame >= size)
        return { .kind = Frame::Truncated };
    const std::uint8_t *b = bytes.data() + frame;
    const qint64 left = size - frame;
    if (b[0] == kMagicV1) {
        f.version = 1;
        f.header = kHeaderV1;
    } else if (b[0] == kMagicV2) {
        f.version = 2;
        f.header = kHeaderV2;
    } else {
        return f;
    }
    if (left < f.header) {
        f.kind = Frame::Truncated;
        return f;
    }
    f.length = b[1];
    if (f.version == 1) {
        f.id = b[5];
    } else {
        if (b[2] & ~kIncompatSigned)
            return f; // an incompatibility flag this reader does not know: the frame must be dropped
        f.isSigned = (b[2] & kIncompatSigned) != 0;
        f.id = std::uint32_t(b[7]) | (std::uint32_t(b[8]) << 8) | (std::uint32_t(b[9]) << 16);
    }
    const qint64 frameSize = f.header + f.length + kCrcSize + (f.isSigned ? kSignatureSize : 0);
    f.size = kStampSize + frameSize;
    if (left < frameSize) {
        f.kind = Frame::Truncated;
        return f;
    }
    f.info = mavlinkMessageInfo(f.id);
    if (!f.info) {
        f.kind = Frame::Unknown;
        return f;
    }
    std::uint16_t crc = 0xffff;
    for (int i = 1; i < f.header + f.length; ++i)
        crc = crcAccumulate(b[i], crc);
    crc = crcAccumulate(f.info->crcExtra, crc);
    f.kind = crc == load<std::uint16_t>(b + f.header + f.length) ? Frame::Checked : Frame::BadCrc;
    return f;
}

} // namespace

Expected<TlogSummary> TlogParser::parse(
    std::span<const std::uint8_t> bytes, const QString &path, const WantFn &want, const MessageFn &onMessage)
{
    TlogSummary s;
    const qint64 size = qint64(bytes.size());
    std::array<std::uint8_t, 256> payload {};
    qint64 pos = 0;
    bool resyncing = false; // after corrupt bytes or a wrong CRC: only a checked record ends it
    qint64 runStart = 0;
    const auto endRun = [&](qint64 end) {
        if (!resyncing)
            return;
        resyncing = false;
        if (end > runStart) {
            s.corruptBytes += end - runStart;
            ++s.corruptRuns;
            if (s.firstCorrupt < 0)
                s.firstCorrupt = runStart;
        }
    };
    while (pos < size) {
        const FrameInfo f = examine(bytes, pos);
        const bool accept = f.kind == Frame::Checked || (f.kind == Frame::Unknown && !resyncing);
        if (accept) {
            endRun(pos);
            ++s.records;
            ++(f.version == 1 ? s.v1 : s.v2);
            s.signedFrames += f.isSigned;
            if (f.kind == Frame::Unknown) {
                ++s.unknown;
            } else {
                ++s.checked;
                if (want(f.id)) {
                    const std::uint8_t *b = bytes.data() + pos + kStampSize;
                    TlogMessage m;
                    m.id = f.id;
                    m.version = f.version;
                    m.system = f.version == 1 ? b[3] : b[5];
                    m.component = f.version == 1 ? b[4] : b[6];
                    m.isSigned = f.isSigned;
                    std::memcpy(payload.data(), b + f.header, size_t(f.length));
                    std::fill(payload.begin() + f.length, payload.end(), std::uint8_t(0));
                    m.payload = payload.data();
                    m.sentLength = f.length;
                    m.length = std::max(f.length, int(f.info->length));
                    m.recordUs = loadBigEndian64(bytes.data() + pos);
                    m.offset = pos;
                    onMessage(m);
                }
            }
            pos += f.size;
            continue;
        }
        if (f.kind == Frame::Truncated && !resyncing) {
            s.truncated = true;
            s.warnings << QStringLiteral(
                "byte %1: the last record is cut off (%2 of its bytes are in the file)")
                              .arg(pos)
                              .arg(size - pos);
            break;
        }
        if (f.kind == Frame::BadCrc && !resyncing) {
            ++s.badCrc;
            if (s.firstBadCrc < 0)
                s.firstBadCrc = pos;
            // Most often a damaged payload: the next record follows it. Else (a damaged length, say) look
            // for one byte by byte from the next byte on.
            const FrameInfo next = examine(bytes, pos + f.size);
            if (pos + f.size >= size || next.kind != Frame::NotARecord) {
                pos += f.size;
                continue;
            }
            resyncing = true;
            runStart = pos;
            ++pos;
            continue;
        }
        if (!resyncing) {
            resyncing = true;
            runStart = pos;
        }
        ++pos;
    }
    endRun(std::min(pos, size));
    if (s.checked == 0)
        return makeError(QStringLiteral("not a MAVLink telemetry log (no record of an 8-byte timestamp and a "
                                        "MAVLink frame with a right CRC)"),
            path);
    if (s.badCrc > 0)
        s.warnings << QStringLiteral("%1 records with a wrong CRC were skipped (the first at byte %2)")
                          .arg(s.badCrc)
                          .arg(s.firstBadCrc);
    if (s.corruptRuns > 0)
        s.warnings << QStringLiteral(
            "%1 bytes in %2 places that start no MAVLink record were skipped (the first "
            "at byte %3)")
                          .arg(s.corruptBytes)
                          .arg(s.corruptRuns)
                          .arg(s.firstCorrupt);
    return s;
}

namespace {

struct Sample
{
    qint64 offset = 0;
    std::uint64_t timeUs = 0; // time_boot_ms × 1000 (GLOBAL_POSITION_INT) or time_usec (GPS_RAW_INT)
    std::uint64_t recordUs = 0;
    double lat = 0, lon = 0, alt = kNaN;
    bool fix = false;
};

struct Anchor
{
    qint64 offset = -1; // of the SYSTEM_TIME record
    std::int64_t offsetUs = 0; // UTC − boot time
};

struct Sender
{
    std::vector<Sample> global, raw;
    Anchor anchor;
};

std::int64_t saturatingSub(std::uint64_t a, std::uint64_t b) noexcept
{
    const std::uint64_t kMax = std::uint64_t(std::numeric_limits<std::int64_t>::max());
    return saturatingAdd(std::int64_t(std::min(a, kMax)), -std::int64_t(std::min(b, kMax)));
}

} // namespace

Expected<TlogGpsTrack> readTlogGps(
    std::span<const std::uint8_t> bytes, const QString &path, const TlogGpsOptions &options)
{
    const bool wantRaw = options.message == "GPS_RAW_INT";
    const bool wantGlobal = options.message == "GLOBAL_POSITION_INT";
    if (!options.message.isEmpty() && !wantRaw && !wantGlobal)
        return makeError(
            QStringLiteral("the MAVLink message \"%1\" is not a track (use GLOBAL_POSITION_INT or "
                           "GPS_RAW_INT)")
                .arg(QString::fromLatin1(options.message.left(64))),
            path);
    QMap<int, Sender> senders; // by system × 256 + component
    const auto want = [](std::uint32_t id) {
        return id == kMavlinkSystemTime || id == kMavlinkGpsRawInt || id == kMavlinkGlobalPositionInt;
    };
    const auto onMessage = [&](const TlogMessage &m) {
        if (options.system >= 0 && m.system != options.system)
            return;
        Sender &sender = senders[m.system * 256 + m.component];
        const std::uint8_t *p = m.payload;
        if (m.id == kMavlinkSystemTime) {
            // time_unix_usec u64 @0, time_boot_ms u32 @8; the first with a Unix time anchors boot time.
            const auto unixUs = load<std::uint64_t>(p);
            if (sender.anchor.offset < 0 && unixUs >= kUnixUsMin) {
                sender.anchor.offset = m.offset;
                sender.anchor.offsetUs
                    = saturatingSub(unixUs, std::uint64_t(load<std::uint32_t>(p + 8)) * 1000);
            }
            return;
        }
        Sample s;
        s.offset = m.offset;
        s.recordUs = m.recordUs;
        if (m.id == kMavlinkGlobalPositionInt) {
            // time_boot_ms u32 @0, lat i32 @4, lon i32 @8, alt i32 mm MSL @12, relative_alt @16, …
            s.timeUs = std::uint64_t(load<std::uint32_t>(p)) * 1000;
            s.lat = load<std::int32_t>(p + 4) * 1e-7;
            s.lon = load<std::int32_t>(p + 8) * 1e-7;
            s.alt = load<std::int32_t>(p + 12) * 1e-3;
            s.fix = load<std::int32_t>(p + 4) != 0 || load<std::int32_t>(p + 8) != 0;
            sender.global.push_back(s);
        } else {
            // time_usec u64 @0, lat @8, lon @12, alt @16 (i32, mm MSL), eph epv vel cog, fix_type u8 @28
            s.timeUs = load<std::uint64_t>(p);
            s.lat = load<std::int32_t>(p + 8) * 1e-7;
            s.lon = load<std::int32_t>(p + 12) * 1e-7;
            s.alt = load<std::int32_t>(p + 16) * 1e-3;
            s.fix = p[28] >= 3;
            sender.raw.push_back(s);
        }
    };
    auto summary = TlogParser::parse(bytes, path, want, onMessage);
    if (!summary)
        return summary.error();

    // The message: GLOBAL_POSITION_INT when any sender has one (or the one asked for); the sender: the
    // lowest with a fix of it.
    bool global = wantGlobal;
    if (!wantGlobal && !wantRaw)
        global
            = std::any_of(senders.begin(), senders.end(), [](const Sender &s) { return !s.global.empty(); });
    const auto samplesOf
        = [global](const Sender &s) -> const std::vector<Sample> & { return global ? s.global : s.raw; };
    const QString messageName
        = global ? QStringLiteral("GLOBAL_POSITION_INT") : QStringLiteral("GPS_RAW_INT");
    const QString from
        = options.system >= 0 ? QStringLiteral(" from system %1").arg(options.system) : QString();
    int chosen = -1;
    qint64 seen = 0;
    for (auto it = senders.begin(); it != senders.end(); ++it) {
        const auto &samples = samplesOf(*it);
        seen += qint64(samples.size());
        if (chosen < 0 && std::any_of(samples.begin(), samples.end(), [](const Sample &s) { return s.fix; }))
            chosen = it.key();
    }
    if (chosen < 0) {
        if (seen == 0 && !wantGlobal && !wantRaw)
            return makeError(
                QStringLiteral("the MAVLink telemetry log has no position (no GLOBAL_POSITION_INT or "
                               "GPS_RAW_INT message%1 among its %2 records)")
                    .arg(from)
                    .arg(summary->records),
                path);
        return makeError(
            QStringLiteral("the MAVLink telemetry log has no %1 with a position%2 (%3 messages; %4)")
                .arg(messageName, from)
                .arg(seen)
                .arg(global ? QStringLiteral("lat = lon = 0 throughout")
                            : QStringLiteral("fix_type < 3 throughout")),
            path);
    }
    const Sender &sender = senders[chosen];
    // SYSTEM_TIME from the sender itself, else from another component of its system.
    Anchor anchor = sender.anchor;
    for (auto it = senders.begin(); anchor.offset < 0 && it != senders.end(); ++it)
        if (it.key() / 256 == chosen / 256)
            anchor = it->anchor;
    const std::vector<Sample> &samples = samplesOf(sender);
    TlogGpsTrack out;
    out.message = messageName.toLatin1();
    out.system = chosen / 256;
    out.component = chosen % 256;
    out.samples = qint64(samples.size());
    qint64 ownUnix = 0, anchored = 0, record = 0;
    for (const Sample &s : samples) {
        if (!s.fix) {
            ++out.noFix;
            continue;
        }
        std::int64_t utcUs;
        if (!global && s.timeUs >= kUnixUsMin) {
            utcUs = saturatingSub(s.timeUs, 0);
            ++ownUnix;
        } else if (anchor.offset >= 0) {
            utcUs = saturatingAdd(saturatingSub(s.timeUs, 0), anchor.offsetUs);
            ++anchored;
        } else if (s.recordUs >= kUnixUsMin) {
            utcUs = saturatingSub(s.recordUs, 0);
            ++record;
        } else {
            return makeError(
                QStringLiteral("the MAVLink telemetry log has no absolute time for the %1 at byte %2 "
                               "(no SYSTEM_TIME with a Unix time from system %3, %4and a record "
                               "timestamp of %5 µs, not a Unix time)")
                    .arg(messageName)
                    .arg(s.offset)
                    .arg(out.system)
                    .arg(global ? QString() : QStringLiteral("time_usec not a Unix time "))
                    .arg(s.recordUs),
                path, s.offset);
        }
        GeoFix fix;
        fix.t = saturatingMul(utcUs, 1000);
        fix.lat = s.lat;
        fix.lon = s.lon;
        fix.alt = s.alt;
        fix.sourceLine = s.offset;
        out.fixes.push_back(fix);
    }
    QStringList bases;
    if (ownUnix > 0)
        bases << QStringLiteral("GPS_RAW_INT.time_usec (a Unix time) for %1 fixes").arg(ownUnix);
    if (anchored > 0)
        bases << QStringLiteral(
            "boot time + %1 s (SYSTEM_TIME at byte %2: time_unix_usec − time_boot_ms) for %3 "
            "fixes")
                     .arg(double(anchor.offsetUs) * 1e-6, 0, 'f', 6)
                     .arg(anchor.offset)
                     .arg(anchored);
    if (record > 0)
        bases << QStringLiteral("the record timestamps (the ground station's clock on receipt) for %1 fixes")
                     .arg(record);
    out.timeBase = QStringLiteral("%1 of system %2 component %3: %4")
                       .arg(messageName)
                       .arg(out.system)
                       .arg(out.component)
                       .arg(bases.join(QStringLiteral("; ")));
    out.summary = std::move(summary).value();
    return out;
}

} // namespace skytrace
