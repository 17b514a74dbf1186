#pragma once

// UlogParser decodes PX4 ULog (`.ulg`, the PX4 user guide's "ULog File Format", version 1) from bytes
// in memory (a mapped file): the 16-byte header (magic, version, start time), the definitions
// (flag bits 'B', formats 'F', info 'I', multi-info 'M', parameters 'P' and defaults 'Q') and the data
// (subscriptions 'A' / 'R', data 'D', log strings 'L' / 'C', sync 'S', dropouts 'O'), including data
// appended at the offsets of the flag bits. Nested formats and arrays are resolved by field name on
// demand (`UlogSubscription::find`); trailing `_padding` fields may be left out of a sample, as PX4
// does. It keeps no sample: each data message of a subscription the caller asked for goes to its
// callback, so memory follows what the caller keeps, not the file.
//
// Robust against any bytes: every read is bounds-checked, sizes come from 16-bit message lengths (no
// allocation beyond the file's own definitions), a format that refers to itself (directly or through
// others) or nests deeper than kMaxNesting is refused. A message cut off by the end of the file (a log
// whose writer stopped) is a warning and ends the parse; corrupt bytes in the data section are skipped
// to the next sync message, with a warning naming the byte offset. Errors are for what makes the file
// unreadable: not a ULog, an unknown incompatible flag, a header or definitions cut short.
//
// readUlogGps() builds the GPS truth of a log on it (DESIGN §2): the fixes of `vehicle_gps_position`
// or `sensor_gps` (or `vehicle_global_position`) with their UTC times.

#include "data/track.h"
#include "util/expected.h"

#include <QByteArray>
#include <QHash>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace skytrace {

enum class UlogType : std::uint8_t
{
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Float,
    Double,
    Bool,
    Char,
    Nested // a field whose type is another format
};

// One field of a format as defined ("float[3] accel": Float, 3, "accel").
struct UlogFormatField
{
    QByteArray typeName; // "float", or the nested format's name
    UlogType type = UlogType::Nested;
    int arraySize = 0; // 0: not an array
    QByteArray name;
};

// A scalar found in a sample by UlogSubscription::find: where it is and what it holds.
struct UlogScalar
{
    UlogType type = UlogType::UInt8;
    int offset = 0; // bytes from the start of the sample (after the message id)
    int count = 1; // elements when the field is an array (find returns its first)

    // The value in `sample` (which must hold offset + size bytes: UlogSubscription::minSize covers
    // every field found) as a double; int64 values beyond 2^53 lose their last bits, use int64().
    double number(const std::uint8_t *sample) const noexcept;
    std::int64_t int64(const std::uint8_t *sample) const noexcept;
};

struct UlogFormats;

// A topic instance the log subscribed to ('A'), with the layout of its samples.
struct UlogSubscription
{
    QByteArray topic; // the format name, "vehicle_gps_position"
    int multiId = 0; // the instance
    int msgId = 0;
    int minSize = 0; // bytes of a sample without trailing _padding fields
    int maxSize = 0; // with them
    qint64 samples = 0; // data messages read
    qint64 firstOffset = -1; // byte offset of its first data message
    std::shared_ptr<const UlogFormats> formats;

    // A field by name: "lat", "accel[2]", "esc[1].rpm" (nested formats are walked); nullopt when the
    // sample has no such field inside minSize.
    std::optional<UlogScalar> find(const QByteArray &name) const;
};

struct UlogSummary
{
    int version = 0;
    std::uint64_t startUs = 0; // the header's timestamp (µs since boot)
    std::uint64_t lastUs = 0; // the latest sample timestamp seen
    QHash<QByteArray, QByteArray> info; // 'I' values as raw bytes, by key name ("sys_name")
    qint64 infoMulti = 0, parameters = 0, defaultParameters = 0, logStrings = 0, syncs = 0;
    qint64 dropouts = 0, dropoutMs = 0;
    qint64 appendedSegments = 0; // data appended after the log (flag bits)
    qint64 corruptBytes = 0; // skipped to resynchronise
    bool truncated = false; // the last message was cut off
    std::vector<UlogSubscription> subscriptions; // in the order of their 'A' messages
    QStringList warnings; // "byte 1234: …", at most kMaxWarnings
};

class UlogParser
{
public:
    static constexpr int kMaxNesting = 16;
    static constexpr int kMaxWarnings = 20;
    static constexpr int kMaxFormats = 65536;

    // Which subscriptions' samples go to the callback (by topic name; called once per 'A').
    using WantFn = std::function<bool(const QByteArray &topic)>;
    // One data message of a wanted subscription: its sample (size bytes, ≥ minSize) and the byte
    // offset of the message in the file.
    using SampleFn = std::function<void(
        const UlogSubscription &subscription, const std::uint8_t *sample, int size, qint64 offset)>;

    // `path` only names the file in errors.
    static Expected<UlogSummary> parse(std::span<const std::uint8_t> bytes, const QString &path,
        const WantFn &want, const SampleFn &onSample);
};

// The GPS track of a log (DESIGN §2).
struct UlogGpsOptions
{
    // "vehicle_gps_position", "sensor_gps" or "vehicle_global_position"; empty: the first of the two
    // GPS topics that has a 3-D fix.
    QByteArray topic;
    int instance = -1; // the multi-instance; -1: the first with a 3-D fix
};

struct UlogGpsTrack
{
    std::vector<GeoFix> fixes; // in file order; sourceLine = the byte offset of the data message
    QByteArray topic;
    int instance = 0;
    qint64 samples = 0; // of the chosen topic instance
    qint64 noFix = 0; // of them without a 3-D fix (fix_type < 3), dropped
    qint64 noTime = 0; // dropped because no UTC anchor was known for them
    QString timeBase; // how absolute time was found, for ReadReport::timeAnchor
    UlogSummary summary;
};

Expected<UlogGpsTrack> readUlogGps(
    std::span<const std::uint8_t> bytes, const QString &path, const UlogGpsOptions &options = {});

} // namespace skytrace
