#pragma once

// TlogParser decodes MAVLink telemetry logs (`.tlog`, as MAVProxy, Mission Planner and QGroundControl
// write them) from bytes in memory (a mapped file): records of an 8-byte big-endian timestamp (µs since
// 1970, the ground station's clock when it received the message) followed by one MAVLink frame, v1
// (0xFE: length, sequence, system, component, message id, payload, CRC) or v2 (0xFD: length,
// incompatibility and compatibility flags, sequence, system, component, 24-bit message id, payload,
// CRC, and a 13-byte signature when incompatibility flag 0x01 says so; the signature is skipped, not
// verified). The CRC is X.25 (MCRF4XX) over the frame after its magic byte and the message's CRC_EXTRA
// (tlogmessages.h). A MAVLink 2 payload cut after its last non-zero byte is extended with zeros to the
// message's length. Each message of an id the caller asked for goes to its callback (nothing is
// kept), so memory follows what the caller keeps.
//
// Robust against any bytes: every read is bounds-checked and a frame is at most 8 + 280 bytes. A record
// whose CRC is wrong is skipped and counted (one warning with the count and the first offset); bytes
// that start no record are skipped to the next record whose CRC is right (resynchronisation), counted
// the same way; a frame of an id whose definition is unknown is passed over unchecked (unless it
// follows corrupt bytes: then only a checked record ends the resynchronisation); a v2 frame with an
// unknown incompatibility flag is skipped as corrupt (the MAVLink 2 rule); a record cut off by the end
// of the file is a warning. The only Error: not a telemetry log (no record with a right CRC).
//
// readTlogGps() builds the GPS truth of a log on it (DESIGN §2).

#include "data/track.h"
#include "util/expected.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace skytrace {

// One message, its payload extended with zeros to the message's full length.
struct TlogMessage
{
    std::uint32_t id = 0;
    int version = 1; // 1 (0xFE) or 2 (0xFD)
    std::uint8_t system = 0;
    std::uint8_t component = 0;
    bool isSigned = false;
    const std::uint8_t *payload = nullptr; // `length` bytes
    int length = 0; // max(the message's length, the bytes sent)
    int sentLength = 0; // the payload bytes in the frame
    std::uint64_t recordUs = 0; // the record's timestamp
    qint64 offset = 0; // of the record (its timestamp)
};

struct TlogSummary
{
    qint64 records = 0; // frames read (checked or of an unknown id)
    qint64 checked = 0; // of them with a CRC checked and right
    qint64 unknown = 0; // of an id whose definition is unknown (passed over unchecked)
    qint64 v1 = 0, v2 = 0, signedFrames = 0;
    qint64 badCrc = 0; // records skipped for a wrong CRC
    qint64 firstBadCrc = -1; // the offset of the first
    qint64 corruptBytes = 0; // skipped to resynchronise, in `corruptRuns` places
    qint64 corruptRuns = 0;
    qint64 firstCorrupt = -1;
    bool truncated = false; // the last record was cut off
    QStringList warnings; // one line each, "byte 1234: …" or counts
};

class TlogParser
{
public:
    // Which message ids go to the callback.
    using WantFn = std::function<bool(std::uint32_t id)>;
    using MessageFn = std::function<void(const TlogMessage &message)>;

    static Expected<TlogSummary> parse(std::span<const std::uint8_t> bytes, const QString &path,
        const WantFn &want, const MessageFn &onMessage);
};

// The message ids of the truth (common.xml).
inline constexpr std::uint32_t kMavlinkSystemTime = 2;
inline constexpr std::uint32_t kMavlinkGpsRawInt = 24;
inline constexpr std::uint32_t kMavlinkGlobalPositionInt = 33;

struct TlogGpsOptions
{
    // "GLOBAL_POSITION_INT", "GPS_RAW_INT", or empty: GLOBAL_POSITION_INT when the log has it, else
    // GPS_RAW_INT.
    QByteArray message;
    int system = -1; // MAVLink system id; -1: the lowest (system, component) sending the message
};

struct TlogGpsTrack
{
    std::vector<GeoFix> fixes; // in file order; sourceLine = the byte offset of the record
    QByteArray message; // GLOBAL_POSITION_INT or GPS_RAW_INT
    int system = 0, component = 0;
    qint64 samples = 0; // messages of the chosen kind from the chosen sender
    qint64 noFix = 0; // of them without a fix (GPS_RAW_INT fix_type < 3; lat = lon = 0), dropped
    QString timeBase; // how absolute time was found, for ReadReport::timeAnchor
    TlogSummary summary;
};

Expected<TlogGpsTrack> readTlogGps(
    std::span<const std::uint8_t> bytes, const QString &path, const TlogGpsOptions &options = {});

} // namespace skytrace
