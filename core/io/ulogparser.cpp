#include "io/ulogparser.h"

#include <QSet>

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

static_assert(std::endian::native == std::endian::little, "ULog is little-endian; so is this reader");

// The formats of a log by name, with the size of each (computed once, after the definitions).
struct UlogFormats
{
    struct Format
    {
        std::vector<UlogFormatField> fields;
        qint64 offset = 0; // of its 'F' message
        int size = -1; // bytes; -1: unusable (an unknown type in it)
        int state = 0; // 0 new, 1 being sized, 2 sized
    };
    QHash<QByteArray, Format> byName;

    const Format *get(const QByteArray &name) const
    {
        const auto it = byName.constFind(name);
        return it == byName.constEnd() ? nullptr : &*it;
    }
};

namespace {

constexpr std::uint8_t kMagic[7] = { 0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35 };
constexpr std::uint8_t kSyncMagic[8] = { 0x2f, 0x73, 0x13, 0x20, 0x25, 0x0c, 0xbb, 0x12 };
constexpr int kHeaderSize = 16;
constexpr int kMessageHeaderSize = 3;
// A message of an unknown type longer than this is taken for corruption (as pyulog does).
constexpr int kMaxUnknownMessageSize = 10000;
constexpr int kMaxSampleSize = 65535; // a 'D' message holds msg_id + at most this many bytes
constexpr int kMaxInfoEntries = 4096;
constexpr size_t kMaxSubscriptions = 65536;

int scalarSize(UlogType type) noexcept
{
    switch (type) {
    case UlogType::Int8:
    case UlogType::UInt8:
    case UlogType::Bool:
    case UlogType::Char:
        return 1;
    case UlogType::Int16:
    case UlogType::UInt16:
        return 2;
    case UlogType::Int32:
    case UlogType::UInt32:
    case UlogType::Float:
        return 4;
    case UlogType::Int64:
    case UlogType::UInt64:
    case UlogType::Double:
        return 8;
    case UlogType::Nested:
        return 0;
    }
    return 0;
}

UlogType typeFromName(const QByteArray &name) noexcept
{
    static const struct
    {
        const char *name;
        UlogType type;
    } kTypes[] = { { "int8_t", UlogType::Int8 }, { "uint8_t", UlogType::UInt8 },
        { "int16_t", UlogType::Int16 }, { "uint16_t", UlogType::UInt16 }, { "int32_t", UlogType::Int32 },
        { "uint32_t", UlogType::UInt32 }, { "int64_t", UlogType::Int64 }, { "uint64_t", UlogType::UInt64 },
        { "float", UlogType::Float }, { "double", UlogType::Double }, { "bool", UlogType::Bool },
        { "char", UlogType::Char } };
    for (const auto &t : kTypes)
        if (name == t.name)
            return t.type;
    return UlogType::Nested;
}

template<typename T>
T load(const std::uint8_t *p) noexcept
{
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

QString printable(const QByteArray &bytes)
{
    QString out;
    for (const char c : bytes.left(64))
        out += (c >= 0x20 && c < 0x7f) ? QChar::fromLatin1(c) : QChar(u'?');
    return out;
}

// "name:type field;type[4] field;…" → the format; nullopt when it is not of that shape.
std::optional<std::pair<QByteArray, std::vector<UlogFormatField>>> parseFormatText(const QByteArray &text)
{
    const qsizetype colon = text.indexOf(':');
    if (colon <= 0)
        return std::nullopt;
    QByteArray name = text.left(colon);
    std::vector<UlogFormatField> fields;
    for (const QByteArray &part : text.mid(colon + 1).split(';')) {
        if (part.isEmpty())
            continue;
        const qsizetype space = part.indexOf(' ');
        if (space <= 0 || space == part.size() - 1)
            return std::nullopt;
        UlogFormatField f;
        f.typeName = part.left(space);
        f.name = part.mid(space + 1);
        if (const qsizetype open = f.typeName.indexOf('['); open >= 0) {
            if (open == 0 || !f.typeName.endsWith(']'))
                return std::nullopt;
            bool ok = false;
            const int n = f.typeName.mid(open + 1, f.typeName.size() - open - 2).toInt(&ok);
            if (!ok || n <= 0 || n > kMaxSampleSize)
                return std::nullopt;
            f.arraySize = n;
            f.typeName.truncate(open);
        }
        f.type = typeFromName(f.typeName);
        fields.push_back(std::move(f));
    }
    return std::make_pair(std::move(name), std::move(fields));
}

// Sizes every format (depth-first, memoised): a format that refers to itself, or nests deeper than
// kMaxNesting, is an Error; one that uses an unknown type, or would not fit a message, gets size -1.
Status sizeFormat(UlogFormats &formats, const QByteArray &name, int depth, const QString &path)
{
    auto it = formats.byName.find(name);
    if (it == formats.byName.end())
        return Ok {};
    if (it->state == 2)
        return Ok {};
    if (it->state == 1)
        return makeError(QStringLiteral("byte %1: the ULog format \"%2\" refers to itself")
                             .arg(it->offset)
                             .arg(printable(name)),
            path);
    if (depth > UlogParser::kMaxNesting)
        return makeError(QStringLiteral("byte %1: the ULog format \"%2\" nests more than %3 formats deep")
                             .arg(it->offset)
                             .arg(printable(name))
                             .arg(UlogParser::kMaxNesting),
            path);
    it->state = 1;
    qint64 size = 0;
    bool usable = true;
    // The hash may grow no further while sizing (no insertions), but iterators of other entries are
    // looked up afresh after each recursion all the same.
    const std::vector<UlogFormatField> fields = it->fields;
    for (const UlogFormatField &f : fields) {
        qint64 element = scalarSize(f.type);
        if (f.type == UlogType::Nested) {
            if (Status s = sizeFormat(formats, f.typeName, depth + 1, path); !s)
                return s;
            const UlogFormats::Format *nested = formats.get(f.typeName);
            element = nested ? nested->size : -1;
        }
        if (element < 0) {
            usable = false;
            continue;
        }
        size += element * std::max(1, f.arraySize);
        if (size > kMaxSampleSize)
            usable = false;
    }
    it = formats.byName.find(name);
    it->state = 2;
    it->size = usable ? int(size) : -1;
    return Ok {};
}

int fieldSize(const UlogFormats &formats, const UlogFormatField &f)
{
    if (f.type != UlogType::Nested)
        return scalarSize(f.type);
    const UlogFormats::Format *nested = formats.get(f.typeName);
    return nested ? nested->size : -1;
}

class Parser
{
public:
    Parser(std::span<const std::uint8_t> bytes, const QString &path, const UlogParser::WantFn &want,
        const UlogParser::SampleFn &onSample)
        : m_data(bytes.data())
        , m_size(qint64(bytes.size()))
        , m_path(path)
        , m_want(want)
        , m_onSample(onSample)
        , m_formats(std::make_shared<UlogFormats>())
    { }

    Expected<UlogSummary> run()
    {
        if (m_size < kHeaderSize) {
            if (m_size >= 7 && std::memcmp(m_data, kMagic, 7) == 0)
                return makeError(
                    QStringLiteral("the ULog header is cut off (%1 of 16 bytes)").arg(m_size), m_path);
            return makeError(
                QStringLiteral("not a PX4 ULog file (too short for its 16-byte header)"), m_path);
        }
        if (std::memcmp(m_data, kMagic, 7) != 0)
            return makeError(
                QStringLiteral("not a PX4 ULog file (the first bytes are not \"ULog\" 01 12 35)"), m_path);
        m_summary.version = m_data[7];
        m_summary.startUs = load<std::uint64_t>(m_data + 8);
        if (m_summary.version > 1)
            warn(7,
                QStringLiteral("ULog version %1 is newer than 1; read as version 1").arg(m_summary.version));
        if (Status s = readDefinitions(); !s)
            return s.error();
        if (Status s = readDataSegments(); !s)
            return s.error();
        for (const UlogSubscription &sub : m_subscriptions)
            m_summary.subscriptions.push_back(sub);
        return std::move(m_summary);
    }

private:
    struct Message
    {
        qint64 offset = 0; // of its 3-byte header
        int size = 0; // of its body
        char type = 0;
        const std::uint8_t *body = nullptr;
    };

    void warn(qint64 offset, const QString &text)
    {
        if (m_summary.warnings.size() < UlogParser::kMaxWarnings)
            m_summary.warnings << QStringLiteral("byte %1: %2").arg(offset).arg(text);
    }

    // The message at `pos`, or nullopt at the end (m_cut set when one is cut off before `end`).
    std::optional<Message> next(qint64 pos, qint64 end)
    {
        if (pos >= end)
            return std::nullopt;
        if (end - pos < kMessageHeaderSize) {
            cutOff(pos, end - pos, kMessageHeaderSize);
            return std::nullopt;
        }
        Message m;
        m.offset = pos;
        m.size = load<std::uint16_t>(m_data + pos);
        m.type = char(m_data[pos + 2]);
        m.body = m_data + pos + kMessageHeaderSize;
        if (end - pos - kMessageHeaderSize < m.size) {
            cutOff(pos, end - pos, kMessageHeaderSize + m.size);
            return std::nullopt;
        }
        return m;
    }

    void cutOff(qint64 pos, qint64 have, qint64 need)
    {
        m_cut = true;
        m_cutOffset = pos;
        m_cutHave = have;
        m_cutNeed = need;
    }

    Status readDefinitions()
    {
        qint64 pos = kHeaderSize;
        bool first = true;
        while (auto m = next(pos, m_size)) {
            if (m->type == 'A' || m->type == 'L' || m->type == 'C' || m->type == 'D') {
                m_dataStart = pos;
                break;
            }
            if (m->type == 'B') {
                if (Status s = readFlagBits(*m, first); !s)
                    return s;
            } else if (m->type == 'F') {
                if (Status s = readFormat(*m); !s)
                    return s;
            } else if (m->type == 'I') {
                readInfo(*m);
            } else if (m->type == 'M') {
                if (m->size < 2 || m->body[1] > m->size - 2)
                    warn(m->offset, QStringLiteral("a multi-info message is malformed; skipped"));
                ++m_summary.infoMulti;
            } else if (m->type == 'P') {
                if (m->size < 1 || m->body[0] > m->size - 1)
                    warn(m->offset, QStringLiteral("a parameter message is malformed; skipped"));
                ++m_summary.parameters;
            } else if (m->type == 'Q') {
                if (m->size < 2 || m->body[1] > m->size - 2)
                    warn(m->offset, QStringLiteral("a default-parameter message is malformed; skipped"));
                ++m_summary.defaultParameters;
            } else if (m->type == 0 || m->size == 0 || m->size > kMaxUnknownMessageSize) {
                // Corrupt: step one byte and look again (pyulog does the same here).
                ++m_summary.corruptBytes;
                if (!m_warnedDefinitionCorruption) {
                    m_warnedDefinitionCorruption = true;
                    warn(pos, QStringLiteral("corrupt bytes in the definitions; skipped byte by byte"));
                }
                ++pos;
                first = false;
                continue;
            }
            // Other types: a newer writer's; skipped.
            first = false;
            pos = m->offset + kMessageHeaderSize + m->size;
            m_dataStart = pos;
        }
        if (m_dataStart < 0)
            m_dataStart = m_size; // definitions only
        // Size the formats in a stable order (so that the first bad one reported is the first in the file).
        std::vector<std::pair<qint64, QByteArray>> order;
        for (auto it = m_formats->byName.cbegin(); it != m_formats->byName.cend(); ++it)
            order.emplace_back(it->offset, it.key());
        std::sort(order.begin(), order.end());
        for (const auto &[offset, name] : order)
            if (Status s = sizeFormat(*m_formats, name, 0, m_path); !s)
                return s;
        return Ok {};
    }

    Status readFlagBits(const Message &m, bool first)
    {
        if (!first)
            warn(m.offset, QStringLiteral("the flag bits are not the first message; read all the same"));
        if (m.size < 40) {
            warn(m.offset, QStringLiteral("the flag-bits message is %1 bytes, not 40; ignored").arg(m.size));
            return Ok {};
        }
        const std::uint8_t *incompat = m.body + 8;
        const bool appended = incompat[0] & 1;
        bool unknown = incompat[0] & ~1;
        for (int i = 1; i < 8; ++i)
            unknown = unknown || incompat[i];
        if (unknown)
            return makeError(
                QStringLiteral("byte %1: the ULog sets an incompatible flag this reader does not know "
                               "(written by a newer PX4); cannot read it")
                    .arg(m.offset),
                m_path);
        if (!appended)
            return Ok {};
        for (int i = 0; i < 3; ++i) {
            const std::uint64_t offset = load<std::uint64_t>(m.body + 16 + 8 * i);
            if (offset == 0)
                break;
            if (offset >= std::uint64_t(m_size)
                || (!m_appended.empty() && qint64(offset) <= m_appended.back())) {
                warn(m.offset,
                    QStringLiteral("appended data at byte %1 lies outside the file or out of order; ignored")
                        .arg(offset));
                break;
            }
            m_appended.push_back(qint64(offset));
        }
        return Ok {};
    }

    Status readFormat(const Message &m)
    {
        const QByteArray text(reinterpret_cast<const char *>(m.body), m.size);
        auto parsed = parseFormatText(text);
        if (!parsed) {
            warn(m.offset, QStringLiteral("a format definition is not \"name:type field;…\"; skipped"));
            return Ok {};
        }
        if (m_formats->byName.size() >= UlogParser::kMaxFormats && !m_formats->byName.contains(parsed->first))
            return makeError(QStringLiteral("byte %1: more than %2 ULog formats")
                                 .arg(m.offset)
                                 .arg(UlogParser::kMaxFormats),
                m_path);
        UlogFormats::Format &f = m_formats->byName[parsed->first];
        f.fields = std::move(parsed->second);
        f.offset = m.offset;
        return Ok {};
    }

    void readInfo(const Message &m)
    {
        if (m.size < 1 || m.body[0] > m.size - 1) {
            warn(m.offset, QStringLiteral("an info message is malformed; skipped"));
            return;
        }
        const int keyLength = m.body[0];
        const QByteArray key(reinterpret_cast<const char *>(m.body + 1), keyLength);
        const qsizetype space = key.indexOf(' ');
        if (space < 0)
            return;
        if (m_summary.info.size() < kMaxInfoEntries || m_summary.info.contains(key.mid(space + 1)))
            m_summary.info.insert(key.mid(space + 1),
                QByteArray(reinterpret_cast<const char *>(m.body + 1 + keyLength), m.size - 1 - keyLength));
    }

    Status readDataSegments()
    {
        qint64 start = m_dataStart;
        for (const qint64 end : m_appended) {
            if (end > start) {
                readData(start, end);
                // A message cut by the start of the appended data is the writer's last; not a warning.
                m_cut = false;
            }
            start = std::max(start, end);
            ++m_summary.appendedSegments;
        }
        readData(start, m_size);
        if (m_cut) {
            m_summary.truncated = true;
            warn(m_cutOffset,
                QStringLiteral("the last message is cut off (the file ends after %1 of its %2 bytes); "
                               "the log was read up to it")
                    .arg(m_cutHave)
                    .arg(m_cutNeed));
        }
        return Ok {};
    }

    void readData(qint64 pos, qint64 end)
    {
        while (auto m = next(pos, end)) {
            const qint64 after = m->offset + kMessageHeaderSize + m->size;
            switch (m->type) {
            case 'A':
                addSubscription(*m);
                break;
            case 'R':
                if (m->size >= 2)
                    m_byMsgId.remove(load<std::uint16_t>(m->body));
                break;
            case 'D':
                readSample(*m);
                break;
            case 'L':
            case 'C':
                if (m->size < (m->type == 'L' ? 9 : 11))
                    warn(m->offset, QStringLiteral("a log-string message is malformed; skipped"));
                ++m_summary.logStrings;
                break;
            case 'S':
                ++m_summary.syncs;
                break;
            case 'O':
                ++m_summary.dropouts;
                if (m->size >= 2)
                    m_summary.dropoutMs += load<std::uint16_t>(m->body);
                break;
            case 'I':
                readInfo(*m);
                break;
            case 'M':
                ++m_summary.infoMulti;
                break;
            case 'P':
                ++m_summary.parameters;
                break;
            case 'Q':
                ++m_summary.defaultParameters;
                break;
            case 'B':
            case 'F':
                break; // definitions only; ignored here
            default:
                if (m->type == 0 || m->size == 0 || m->size > kMaxUnknownMessageSize) {
                    pos = resync(m->offset, end);
                    continue;
                }
                break; // a newer writer's message type
            }
            pos = after;
        }
    }

    // From corrupt bytes at `from` to just after the next sync message; `end` when there is none.
    qint64 resync(qint64 from, qint64 end)
    {
        const std::uint8_t *begin = m_data + from + 1;
        const std::uint8_t *last = m_data + end;
        const std::uint8_t *hit = std::search(begin, last, std::begin(kSyncMagic), std::end(kSyncMagic));
        if (hit == last) {
            m_summary.corruptBytes += end - from;
            warn(from,
                QStringLiteral(
                    "corrupt bytes and no sync message after them: the rest (%1 bytes) was skipped")
                    .arg(end - from));
            return end;
        }
        const qint64 to = qint64(hit - m_data) + qint64(sizeof kSyncMagic);
        m_summary.corruptBytes += to - from;
        warn(from, QStringLiteral("corrupt bytes; skipped %1 bytes to the next sync message").arg(to - from));
        return to;
    }

    void addSubscription(const Message &m)
    {
        if (m.size < 4) {
            warn(m.offset, QStringLiteral("a subscription message is malformed; skipped"));
            return;
        }
        UlogSubscription sub;
        sub.multiId = m.body[0];
        sub.msgId = load<std::uint16_t>(m.body + 1);
        sub.topic = QByteArray(reinterpret_cast<const char *>(m.body + 3), m.size - 3);
        const UlogFormats::Format *format = m_formats->get(sub.topic);
        if (!format || format->size < 0) {
            warn(m.offset,
                QStringLiteral("the subscription to \"%1\" has %2; its data is skipped")
                    .arg(printable(sub.topic),
                        format ? QStringLiteral("an unusable format") : QStringLiteral("no format")));
            m_byMsgId.remove(sub.msgId);
            return;
        }
        sub.maxSize = format->size;
        // PX4 leaves trailing padding out of the samples.
        int minSize = 0, at = 0;
        for (const UlogFormatField &f : format->fields) {
            at += fieldSize(*m_formats, f) * std::max(1, f.arraySize);
            if (!f.name.startsWith("_padding"))
                minSize = at;
        }
        sub.minSize = minSize;
        sub.formats = m_formats;
        if (m_subscriptions.size() >= kMaxSubscriptions) {
            // Never in a real log (one per topic instance); bounds the memory a forged file can take.
            if (m_subscriptions.size() == kMaxSubscriptions)
                warn(m.offset,
                    QStringLiteral("more than %1 subscriptions; the rest are skipped")
                        .arg(kMaxSubscriptions));
            m_byMsgId.remove(sub.msgId);
            return;
        }
        Route route;
        route.index = int(m_subscriptions.size());
        route.wanted = m_want && m_want(sub.topic);
        const auto t = sub.find("timestamp");
        route.timestampOffset
            = t && (t->type == UlogType::UInt64 || t->type == UlogType::Int64) ? t->offset : -1;
        m_byMsgId.insert(sub.msgId, route);
        m_subscriptions.push_back(std::move(sub));
    }

    void readSample(const Message &m)
    {
        if (m.size < 2) {
            warn(m.offset, QStringLiteral("a data message is malformed; skipped"));
            return;
        }
        const int msgId = load<std::uint16_t>(m.body);
        const auto it = m_byMsgId.constFind(msgId);
        if (it == m_byMsgId.constEnd() || it->index >= int(m_subscriptions.size())) {
            if (!m_unknownIds.contains(msgId) && m_unknownIds.size() < 64) {
                m_unknownIds.insert(msgId);
                warn(m.offset,
                    QStringLiteral("data for message id %1, which no subscription names; skipped")
                        .arg(msgId));
            }
            return;
        }
        UlogSubscription &sub = m_subscriptions[size_t(it->index)];
        const int size = m.size - 2;
        if (size < sub.minSize || size > sub.maxSize) {
            if (m_badSizeWarnings++ < 3)
                warn(m.offset,
                    QStringLiteral("a sample of \"%1\" has %2 bytes, not %3; skipped")
                        .arg(printable(sub.topic))
                        .arg(size)
                        .arg(sub.minSize));
            return;
        }
        ++sub.samples;
        if (sub.firstOffset < 0)
            sub.firstOffset = m.offset;
        if (it->timestampOffset >= 0)
            m_summary.lastUs
                = std::max(m_summary.lastUs, load<std::uint64_t>(m.body + 2 + it->timestampOffset));
        if (it->wanted && m_onSample)
            m_onSample(sub, m.body + 2, size, m.offset);
    }

    struct Route
    {
        int index = -1;
        bool wanted = false;
        int timestampOffset = -1; // of its uint64 "timestamp" field
    };

    const std::uint8_t *m_data;
    qint64 m_size;
    const QString &m_path;
    const UlogParser::WantFn &m_want;
    const UlogParser::SampleFn &m_onSample;
    std::shared_ptr<UlogFormats> m_formats;
    UlogSummary m_summary;
    std::vector<UlogSubscription> m_subscriptions;
    QHash<int, Route> m_byMsgId;
    QSet<int> m_unknownIds;
    int m_badSizeWarnings = 0;
    std::vector<qint64> m_appended;
    qint64 m_dataStart = -1;
    bool m_warnedDefinitionCorruption = false;
    bool m_cut = false;
    qint64 m_cutOffset = 0, m_cutHave = 0, m_cutNeed = 0;
};

} // namespace

double UlogScalar::number(const std::uint8_t *p) const noexcept
{
    p += offset;
    switch (type) {
    case UlogType::Int8:
        return load<std::int8_t>(p);
    case UlogType::UInt8:
    case UlogType::Bool:
    case UlogType::Char:
        return *p;
    case UlogType::Int16:
        return load<std::int16_t>(p);
    case UlogType::UInt16:
        return load<std::uint16_t>(p);
    case UlogType::Int32:
        return load<std::int32_t>(p);
    case UlogType::UInt32:
        return load<std::uint32_t>(p);
    case UlogType::Int64:
        return double(load<std::int64_t>(p));
    case UlogType::UInt64:
        return double(load<std::uint64_t>(p));
    case UlogType::Float:
        return load<float>(p);
    case UlogType::Double:
        return load<double>(p);
    case UlogType::Nested:
        return kNaN;
    }
    return kNaN;
}

std::int64_t UlogScalar::int64(const std::uint8_t *p) const noexcept
{
    switch (type) {
    case UlogType::Int64:
        return load<std::int64_t>(p + offset);
    case UlogType::UInt64: {
        const std::uint64_t v = load<std::uint64_t>(p + offset);
        return v > std::uint64_t(std::numeric_limits<std::int64_t>::max())
            ? std::numeric_limits<std::int64_t>::max()
            : std::int64_t(v);
    }
    default: {
        const double v = number(p);
        // A forged format may make any field a float: only values inside int64 convert.
        return std::isfinite(v) && std::abs(v) < 9.2e18 ? std::int64_t(v) : 0;
    }
    }
}

std::optional<UlogScalar> UlogSubscription::find(const QByteArray &name) const
{
    if (!formats)
        return std::nullopt;
    const UlogFormats::Format *format = formats->get(topic);
    int base = 0;
    const QList<QByteArray> path = name.split('.');
    for (qsizetype level = 0; level < path.size(); ++level) {
        if (!format || format->size < 0)
            return std::nullopt;
        QByteArray part = path[level];
        int index = -1;
        if (const qsizetype open = part.indexOf('['); open > 0 && part.endsWith(']')) {
            bool ok = false;
            index = part.mid(open + 1, part.size() - open - 2).toInt(&ok);
            if (!ok || index < 0)
                return std::nullopt;
            part.truncate(open);
        }
        int at = 0;
        const UlogFormatField *found = nullptr;
        for (const UlogFormatField &f : format->fields) {
            if (f.name == part) {
                found = &f;
                break;
            }
            at += fieldSize(*formats, f) * std::max(1, f.arraySize);
        }
        if (!found || index >= std::max(1, found->arraySize) || (index >= 0 && found->arraySize == 0))
            return std::nullopt;
        const int element = fieldSize(*formats, *found);
        base += at + std::max(0, index) * element;
        const bool last = level == path.size() - 1;
        if (last) {
            if (found->type == UlogType::Nested)
                return std::nullopt;
            UlogScalar s;
            s.type = found->type;
            s.offset = base;
            s.count = index >= 0 ? 1 : std::max(1, found->arraySize);
            if (base + element > minSize)
                return std::nullopt;
            return s;
        }
        if (found->type != UlogType::Nested)
            return std::nullopt;
        format = formats->get(found->typeName);
    }
    return std::nullopt;
}

Expected<UlogSummary> UlogParser::parse(
    std::span<const std::uint8_t> bytes, const QString &path, const WantFn &want, const SampleFn &onSample)
{
    return Parser(bytes, path, want, onSample).run();
}

namespace {

const QByteArray kGpsTopics[] = { "vehicle_gps_position", "sensor_gps" };
const QByteArray kGlobalPosition = "vehicle_global_position";

// The fields of one GPS-like topic, found once per subscription.
struct GpsLayout
{
    std::optional<UlogScalar> timestamp, utc, lat, lon, alt, fixType;
    bool degrees = false; // lat/lon are degrees (double), not 1e-7 degrees (int32)
    bool altMetres = false; // alt is metres, not millimetres
    bool valid = false;
};

GpsLayout layoutOf(const UlogSubscription &sub)
{
    GpsLayout l;
    l.timestamp = sub.find("timestamp");
    l.utc = sub.find("time_utc_usec");
    l.fixType = sub.find("fix_type");
    if (auto lat = sub.find("latitude_deg")) {
        l.lat = lat;
        l.lon = sub.find("longitude_deg");
        l.alt = sub.find("altitude_msl_m");
        l.degrees = l.altMetres = true;
    } else {
        l.lat = sub.find("lat");
        l.lon = sub.find("lon");
        l.alt = sub.find("alt");
        // vehicle_global_position: double degrees and float metres; the GPS topics: int32.
        l.degrees = l.lat && (l.lat->type == UlogType::Double || l.lat->type == UlogType::Float);
        l.altMetres = l.alt && (l.alt->type == UlogType::Double || l.alt->type == UlogType::Float);
    }
    l.valid = l.timestamp && l.lat && l.lon;
    return l;
}

struct Sample
{
    std::int64_t timestampUs = 0;
    std::int64_t utcUs = 0; // 0: none
    double lat = kNaN, lon = kNaN, alt = kNaN;
    int fixType = -1; // -1: the topic has none
    qint64 offset = 0;
};

struct Instance
{
    QByteArray topic;
    int multiId = 0;
    std::vector<Sample> samples;
    qint64 firstFixOffset = -1; // of its first 3-D fix
};

// A 3-D fix (vehicle_global_position has no fix type: a finite position is its fix).
bool hasFix(const Sample &s)
{
    return (s.fixType < 0 || s.fixType >= 3) && std::isfinite(s.lat) && std::isfinite(s.lon);
}

} // namespace

Expected<UlogGpsTrack> readUlogGps(
    std::span<const std::uint8_t> bytes, const QString &path, const UlogGpsOptions &options)
{
    const bool wantGlobal = options.topic == kGlobalPosition;
    if (!options.topic.isEmpty() && !wantGlobal && options.topic != kGpsTopics[0]
        && options.topic != kGpsTopics[1])
        return makeError(QStringLiteral("the ULog topic \"%1\" is not a GPS track (use vehicle_gps_position, "
                                        "sensor_gps or vehicle_global_position)")
                             .arg(printable(options.topic)),
            path);
    std::vector<Instance> instances;
    QHash<int, std::pair<int, GpsLayout>> byMsgId; // msg id → instance index, layout
    const auto want = [&](const QByteArray &topic) {
        return topic == kGpsTopics[0] || topic == kGpsTopics[1] || (wantGlobal && topic == kGlobalPosition);
    };
    const auto onSample = [&](const UlogSubscription &sub, const std::uint8_t *p, int, qint64 offset) {
        auto it = byMsgId.find(sub.msgId);
        if (it == byMsgId.end() || instances[size_t(it->first)].topic != sub.topic
            || instances[size_t(it->first)].multiId != sub.multiId) {
            int index = -1;
            for (size_t i = 0; i < instances.size(); ++i)
                if (instances[i].topic == sub.topic && instances[i].multiId == sub.multiId)
                    index = int(i);
            if (index < 0) {
                instances.push_back({ sub.topic, sub.multiId, {}, -1 });
                index = int(instances.size() - 1);
            }
            it = byMsgId.insert(sub.msgId, { index, layoutOf(sub) });
        }
        const GpsLayout &l = it->second;
        if (!l.valid)
            return;
        Instance &inst = instances[size_t(it->first)];
        Sample s;
        s.offset = offset;
        s.timestampUs = l.timestamp->int64(p);
        s.utcUs = l.utc ? l.utc->int64(p) : 0;
        s.lat = l.lat->number(p) * (l.degrees ? 1.0 : 1e-7);
        s.lon = l.lon->number(p) * (l.degrees ? 1.0 : 1e-7);
        s.alt = l.alt ? l.alt->number(p) * (l.altMetres ? 1.0 : 1e-3) : kNaN;
        s.fixType = l.fixType ? int(std::clamp<std::int64_t>(l.fixType->int64(p), 0, 255)) : -1;
        if (inst.firstFixOffset < 0 && l.fixType && s.fixType >= 3)
            inst.firstFixOffset = offset;
        inst.samples.push_back(s);
    };
    auto summary = UlogParser::parse(bytes, path, want, onSample);
    if (!summary)
        return summary.error();

    // The UTC anchor: the first 3-D fix with a UTC time, of any GPS topic instance (the earliest in the
    // file).
    const Sample *anchor = nullptr;
    for (const Instance &inst : instances) {
        if (inst.topic == kGlobalPosition)
            continue;
        for (const Sample &s : inst.samples)
            if (s.fixType >= 3 && s.utcUs > 0) {
                if (!anchor || s.offset < anchor->offset)
                    anchor = &s;
                break;
            }
    }

    // The instance: by topic (vehicle_gps_position, the receiver PX4 selected or blended, before the raw
    // sensor_gps; or the one asked for), then the lowest multi-instance with a 3-D fix (or the one asked
    // for).
    const auto priority = [&](const Instance &inst) {
        if (!options.topic.isEmpty())
            return inst.topic == options.topic ? 0 : -1;
        return inst.topic == kGpsTopics[0] ? 0 : inst.topic == kGpsTopics[1] ? 1 : -1;
    };
    const Instance *chosen = nullptr;
    for (const Instance &inst : instances) {
        const int p = priority(inst);
        if (p < 0 || (options.instance >= 0 && inst.multiId != options.instance))
            continue;
        const bool fixed = inst.topic == kGlobalPosition
            ? std::any_of(inst.samples.begin(), inst.samples.end(), [](const Sample &s) { return hasFix(s); })
            : inst.firstFixOffset >= 0;
        if (!fixed)
            continue;
        if (!chosen || p < priority(*chosen) || (p == priority(*chosen) && inst.multiId < chosen->multiId))
            chosen = &inst;
    }
    if (!chosen) {
        QStringList seen;
        for (const Instance &inst : instances)
            seen << QStringLiteral("%1 instance %2 (%3 samples)")
                        .arg(printable(inst.topic))
                        .arg(inst.multiId)
                        .arg(inst.samples.size());
        QString what = options.topic.isEmpty() ? QStringLiteral("vehicle_gps_position or sensor_gps")
                                               : printable(options.topic);
        if (options.instance >= 0)
            what += QStringLiteral(" instance %1").arg(options.instance);
        if (instances.empty())
            return makeError(QStringLiteral("the ULog has no GPS data (no %1 samples)").arg(what), path);
        return makeError(QStringLiteral("the ULog has no 3-D GPS fix in %1 (seen: %2)")
                             .arg(what, seen.join(QStringLiteral(", "))),
            path);
    }

    UlogGpsTrack out;
    out.topic = chosen->topic;
    out.instance = chosen->multiId;
    out.samples = qint64(chosen->samples.size());
    const bool ownUtc = std::any_of(chosen->samples.begin(), chosen->samples.end(),
        [](const Sample &s) { return hasFix(s) && s.utcUs > 0; });
    if (!anchor && !ownUtc)
        return makeError(
            QStringLiteral("the ULog's GPS has no UTC time (time_utc_usec is 0 in every 3-D fix of %1 "
                           "instance %2): the log has no absolute time")
                .arg(printable(chosen->topic))
                .arg(chosen->multiId),
            path);
    // An anchor of the chosen instance itself is preferred (its clock offset is the one of its samples).
    const Sample *ownAnchor = nullptr;
    for (const Sample &s : chosen->samples)
        if (hasFix(s) && s.utcUs > 0) {
            ownAnchor = &s;
            break;
        }
    if (ownAnchor)
        anchor = ownAnchor;
    // Saturating: a forged log may hold any clock values (the range check then refuses the time).
    const std::int64_t offsetUs
        = anchor ? saturatingAdd(anchor->utcUs, saturatingNegate(anchor->timestampUs)) : 0;
    out.fixes.reserve(chosen->samples.size());
    qint64 fromOffset = 0;
    for (const Sample &s : chosen->samples) {
        if (!hasFix(s)) {
            ++out.noFix;
            continue;
        }
        std::int64_t utc = s.utcUs;
        if (utc <= 0) {
            if (!anchor) {
                ++out.noTime;
                continue;
            }
            utc = saturatingAdd(s.timestampUs, offsetUs);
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
    const QString anchorText = anchor ? QStringLiteral("%1 + %2 s (the time_utc_usec of the fix at byte %3)")
                                            .arg(QStringLiteral("timestamp"))
                                            .arg(double(offsetUs) * 1e-6, 0, 'f', 6)
                                            .arg(anchor->offset)
                                      : QString();
    if (fromOffset == 0)
        out.timeBase = QStringLiteral("time_utc_usec of each fix");
    else if (fromOffset == qint64(out.fixes.size()))
        out.timeBase = anchorText;
    else
        out.timeBase = QStringLiteral("time_utc_usec of each fix; where it is 0, %1").arg(anchorText);
    out.summary = std::move(summary).value();
    return out;
}

} // namespace skytrace
