#pragma once

// DataflashParser decodes ArduPilot DataFlash logs (`.bin`, the format of ArduPilot's
// libraries/AP_Logger/LogStructure.h) from bytes in memory (a mapped file): each message is 0xA3 0x95,
// a type byte and the fields its FMT message (type 128, itself fixed: B B n N Z) describes, with the
// format characters b B h H i I f d n N Z c C e E L M q Q a g; the units and multipliers of FMTU and
// MULT messages where the log has them. Each message of a type the caller asked for goes to its
// callback (nothing is kept), so memory follows what the caller keeps.
//
// Robust against any bytes: every read is bounds-checked and a message's length comes from its FMT
// (at most 255 bytes). Bytes that do not start a message of a known type are skipped to the next one
// that does (resynchronisation), with a warning naming the byte offset; an FMT whose length does not
// match its format characters is refused (its messages are then skipped as corrupt bytes); a
// message cut off by the end of the file is a warning. The only Errors: not a DataFlash log.
//
// readDataflashGps() builds the GPS truth of a log on it (DESIGN §2).

#include "data/track.h"
#include "util/expected.h"

#include <QByteArray>
#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace skytrace {

// A field of a message type: where it is and how its bytes become a value.
struct DataflashField
{
    char code = 0; // the format character
    int offset = 0; // bytes from the start of the message (its 3 header bytes included)
    double scale
        = 1.0; // of the character (c C e E: 0.01, L: 1e-7) or, for plain integers, of FMTU's multiplier

    // The value (scaled) in a message of its type; NaN for a text field.
    double value(const std::uint8_t *message) const noexcept;
    // The raw integer (unscaled), for times and counters.
    std::int64_t integer(const std::uint8_t *message) const noexcept;
};

struct DataflashFormat
{
    int type = 0;
    int length = 0; // of a whole message, header included
    QByteArray name; // "GPS"
    QByteArray format; // "QBIHBcLLefffB"
    QList<QByteArray> columns; // "TimeUS", "Status", …
    QByteArray multIds; // FMTU's, one per column, when the log has them
    std::vector<double> multipliers; // their values (MULT's, else ArduPilot's table), one per column
    qint64 offset = 0; // of its FMT message

    std::optional<DataflashField> find(const QByteArray &column) const;
    int indexOf(const QByteArray &column) const { return int(columns.indexOf(column)); }
};

struct DataflashSummary
{
    std::array<std::optional<DataflashFormat>, 256> formats; // by type
    QHash<char, double> multipliers; // MULT's (or ArduPilot's table when the log has none)
    qint64 messages = 0; // decoded
    qint64 corruptBytes = 0; // skipped to resynchronise
    bool truncated = false; // the last message was cut off
    bool sawFmtu = false;
    QStringList warnings; // "byte 1234: …", at most kMaxWarnings
};

class DataflashParser
{
public:
    static constexpr int kMaxWarnings = 20;

    // Which types' messages go to the callback (called when a type's FMT is read).
    using WantFn = std::function<bool(const DataflashFormat &format)>;
    // One message of a wanted type: all format.length bytes, header included, and its byte offset.
    using MessageFn
        = std::function<void(const DataflashFormat &format, const std::uint8_t *message, qint64 offset)>;

    static Expected<DataflashSummary> parse(std::span<const std::uint8_t> bytes, const QString &path,
        const WantFn &want, const MessageFn &onMessage);
};

// GPS−UTC in seconds at a GPS time (seconds since the GPS epoch 1980-01-06): 18 since 2017-01-01.
int gpsLeapSeconds(std::int64_t gpsSeconds) noexcept;
// UTC in µs since 1970 of a GPS week and millisecond of the week.
std::int64_t gpsToUtcUs(std::int64_t week, std::int64_t msOfWeek) noexcept;

struct DataflashGpsOptions
{
    QByteArray message = "GPS"; // or "POS" (the EKF's position, its time anchored on GPS)
    int instance = -1; // GPS instance (column I, or GPS2 as 1); -1: the first with a 3-D fix
};

struct DataflashGpsTrack
{
    std::vector<GeoFix> fixes; // in file order; sourceLine = the byte offset of the message
    QByteArray message;
    int instance = 0;
    qint64 samples = 0; // messages of the chosen kind (and instance)
    qint64 noFix = 0; // of them without a 3-D fix (Status < 3), dropped
    QString timeBase; // how absolute time was found, for ReadReport::timeAnchor
    DataflashSummary summary;
};

Expected<DataflashGpsTrack> readDataflashGps(
    std::span<const std::uint8_t> bytes, const QString &path, const DataflashGpsOptions &options = {});

} // namespace skytrace
