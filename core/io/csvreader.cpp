#include "io/csvreader.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace skytrace {

CsvReader::CsvReader(QIODevice *device, qsizetype blockSize)
    : m_device(device)
    , m_blockSize(std::max<qsizetype>(blockSize, 4))
{ }

void CsvReader::setProgress(ProgressReporter *progress)
{
    m_progress = progress;
    m_deviceSize = progress && !m_device->isSequential() ? m_device->size() : 0;
}

bool CsvReader::fill()
{
    if (m_eof)
        return false;
    if (m_pos > 0) {
        std::memmove(m_buffer.data(), m_buffer.data() + m_pos, size_t(m_end - m_pos));
        m_consumedBefore += m_pos;
        m_end -= m_pos;
        m_pos = 0;
    }
    if (m_progress) { // once per block: nothing in the per-record path
        if (m_deviceSize > 0)
            m_progress->report(double(m_consumedBefore) / double(m_deviceSize));
        if (m_progress->isCancelled()) {
            m_error = cancelledError();
            m_eof = true;
            return false;
        }
    }
    if (m_buffer.empty()) {
        // A small file needs no 4 MiB block (zeroed on allocation: most of reading a sensors file,
        // and what kept the CSV fuzzers at ~100 inputs a second). A device that holds more than it
        // said still reads right: the buffer grows.
        qsizetype size = m_blockSize;
        if (!m_device->isSequential() && m_device->size() >= 0)
            size = std::min(size, std::max<qsizetype>(qsizetype(m_device->size() - m_device->pos()) + 1, 4));
        m_buffer.resize(size_t(size));
    }
    if (m_end == qsizetype(m_buffer.size())) // one record larger than the buffer: grow
        m_buffer.resize(m_buffer.size() * 2);
    const qint64 n = m_device->read(m_buffer.data() + m_end, qint64(m_buffer.size()) - m_end);
    if (n < 0) {
        m_error = makeError(QStringLiteral("read error: %1").arg(m_device->errorString()));
        m_eof = true;
        return false;
    }
    if (n == 0) {
        m_eof = true;
        if (m_progress)
            m_progress->finish();
        return false;
    }
    m_end += qsizetype(n);
    return true;
}

Status CsvReader::start(char delimiter)
{
    // Detection looks at the probe's bytes (the first 64 KiB by default, or the whole data when
    // shorter), whatever else the reads brought in.
    while (!m_eof && m_end < m_probe)
        fill();
    if (m_error)
        return *m_error;
    if (m_end >= 2
        && ((uchar(m_buffer[0]) == 0xFF && uchar(m_buffer[1]) == 0xFE)
            || (uchar(m_buffer[0]) == 0xFE && uchar(m_buffer[1]) == 0xFF))) {
        m_error = makeError(QStringLiteral("the file is UTF-16 text; save it as UTF-8"));
        return *m_error;
    }
    if (m_end >= 3 && uchar(m_buffer[0]) == 0xEF && uchar(m_buffer[1]) == 0xBB && uchar(m_buffer[2]) == 0xBF)
        m_pos = 3;
    const qsizetype probe = std::min<qsizetype>(m_end, m_probe);
    const void *nul = std::memchr(m_buffer.data(), 0, size_t(probe));
    if (nul) {
        const qsizetype at = static_cast<const char *>(nul) - m_buffer.data();
        qint64 line = 1;
        for (qsizetype i = 0; i < at; ++i)
            line += m_buffer[size_t(i)] == '\n';
        m_error
            = makeError(QStringLiteral("not a text file (binary data at byte %1)").arg(at), QString(), line);
        return *m_error;
    }
    m_delimiter = delimiter != 0 ? delimiter
                                 : detectDelimiter(std::string_view(
                                     m_buffer.data() + m_pos, size_t(std::max<qsizetype>(probe - m_pos, 0))));
    return Ok {};
}

char CsvReader::detectDelimiter(std::string_view sample)
{
    static constexpr std::array<char, 4> kCandidates = { ',', ';', '\t', '|' };
    constexpr int kLines = 10;
    std::array<std::array<int, kLines>, 4> counts {};
    int lines = 0;
    bool inQuotes = false;
    bool lineStart = true;
    bool comment = false;
    std::array<int, 4> current {};
    for (size_t i = 0; i < sample.size() && lines < kLines; ++i) {
        const char c = sample[i];
        if (lineStart) {
            lineStart = false;
            comment = c == '#';
            if (c == '\n' || c == '\r') { // blank line
                lineStart = true;
                continue;
            }
        }
        if (c == '"') {
            inQuotes = !inQuotes;
        } else if (!inQuotes && (c == '\n' || c == '\r')) {
            if (!comment) {
                for (size_t k = 0; k < kCandidates.size(); ++k)
                    counts[k][size_t(lines)] = current[k];
                ++lines;
            }
            current = {};
            lineStart = true;
        } else if (!inQuotes && !comment) {
            for (size_t k = 0; k < kCandidates.size(); ++k)
                current[k] += c == kCandidates[k];
        }
    }
    if (lines < kLines && !comment && current != std::array<int, 4> {}) { // a last line without newline
        for (size_t k = 0; k < kCandidates.size(); ++k)
            counts[k][size_t(lines)] = current[k];
        ++lines;
    }
    // The header decides (names rarely contain delimiters, while data may hold decimal commas);
    // among equals, prefer the candidate whose count is the same on every line.
    int best = -1;
    long bestScore = 0;
    for (size_t k = 0; k < kCandidates.size(); ++k) {
        const int header = lines > 0 ? counts[k][0] : 0;
        if (header == 0)
            continue;
        int consistent = 0;
        for (int l = 1; l < lines; ++l)
            consistent += counts[k][size_t(l)] == header;
        const long score = long(header) * 1000 + consistent;
        if (score > bestScore) {
            bestScore = score;
            best = int(k);
        }
    }
    return best < 0 ? ',' : kCandidates[size_t(best)];
}

namespace {

// How far a step of parseRecord got: done, or the buffer ends before the step could (more data
// needed, or the data's end), or the data is broken.
enum class Scan
{
    Ok,
    NeedMore,
    End,
    Failed
};

// Blank lines and comments between records, counted into `line`.
Scan skipGaps(const char *&p, const char *end, bool eof, qint64 &line)
{
    for (;;) {
        if (p == end)
            return eof ? Scan::End : Scan::NeedMore;
        const char c = *p;
        if (c == '\n') {
            ++p;
            ++line;
        } else if (c == '\r') {
            if (p + 1 == end && !eof)
                return Scan::NeedMore;
            ++p;
            if (p != end && *p == '\n')
                ++p;
            ++line;
        } else if (c == '#') {
            const void *nl = std::memchr(p, '\n', size_t(end - p));
            if (!nl && !eof)
                return Scan::NeedMore;
            p = nl ? static_cast<const char *>(nl) + 1 : end;
            line += nl != nullptr;
        } else {
            return Scan::Ok;
        }
    }
}

// Where a field's text is: in the buffer from `begin`, or (a quoted field with doubled quotes,
// unescaped) in the scratch string.
struct FieldText
{
    qsizetype begin = 0;
    qsizetype size = 0;
    bool inScratch = false;
};

// A quoted field from its opening quote: its text, newlines inside counted into `line`, and
// whatever stands between the closing quote and the delimiter dropped (lenient: "a" x,).
Scan quotedField(const char *&p, const char *base, const char *end, bool eof, char delim, qint64 &line,
    std::string &scratch, FieldText &f)
{
    ++p;
    f.begin = p - base;
    bool escaped = false;
    const char *segment = p;
    for (;;) {
        const char *q = static_cast<const char *>(std::memchr(p, '"', size_t(end - p)));
        if (!q)
            return eof ? Scan::Failed : Scan::NeedMore;
        line += std::count(p, q, '\n');
        if (q + 1 == end && !eof)
            return Scan::NeedMore;
        if (q + 1 == end || q[1] != '"') { // the closing quote
            if (escaped)
                scratch.append(p, size_t(q - p));
            f.size = escaped ? qsizetype(scratch.size()) - f.begin : q - segment;
            p = q + 1;
            break;
        }
        // A doubled quote: the field continues in the scratch string, unescaped.
        if (!escaped) {
            escaped = f.inScratch = true;
            f.begin = qsizetype(scratch.size());
            scratch.append(segment, size_t(q + 1 - segment));
        } else {
            scratch.append(p, size_t(q + 1 - p));
        }
        p = q + 2;
    }
    while (p != end && *p != delim && *p != '\n' && *p != '\r')
        ++p;
    return p == end && !eof ? Scan::NeedMore : Scan::Ok;
}

Scan plainField(const char *&p, const char *base, const char *end, bool eof, char delim, FieldText &f)
{
    const char *s = p;
    while (s != end) {
        const char c = *s;
        if (c == delim || c == '\n' || c == '\r')
            break;
        ++s;
    }
    if (s == end && !eof)
        return Scan::NeedMore;
    f.begin = p - base;
    f.size = s - p;
    p = s;
    return Scan::Ok;
}

// After a field: another follows (`more`), or the record ends (its line end counted).
Scan fieldEnd(const char *&p, const char *end, bool eof, char delim, qint64 &line, bool &more)
{
    more = false;
    if (p == end)
        return Scan::Ok; // last record without a newline
    if (*p == delim) {
        ++p;
        more = true;
        return Scan::Ok;
    }
    if (*p == '\r') {
        if (p + 1 == end && !eof)
            return Scan::NeedMore;
        ++p;
        if (p != end && *p == '\n')
            ++p;
    } else {
        ++p; // '\n'
    }
    ++line;
    return Scan::Ok;
}

} // namespace

CsvReader::Parse CsvReader::parseRecord()
{
    const char *const base = m_buffer.data();
    const char *p = base + m_pos;
    const char *const end = base + m_end;
    qint64 line = m_nextLine;
    if (const Scan gap = skipGaps(p, end, m_eof, line); gap != Scan::Ok)
        return gap == Scan::End ? Parse::End : Parse::NeedMore;
    const qint64 recordLine = line;
    m_fields.clear();
    m_scratch.clear();
    for (bool more = true; more;) {
        FieldText text;
        const bool quoted = p != end && *p == '"';
        const Scan scan = quoted ? quotedField(p, base, end, m_eof, m_delimiter, line, m_scratch, text)
                                 : plainField(p, base, end, m_eof, m_delimiter, text);
        if (scan == Scan::Failed) {
            m_error = makeError(
                QStringLiteral("unterminated quoted field (the quote opens here)"), QString(), recordLine);
            return Parse::Failed;
        }
        if (scan == Scan::NeedMore || fieldEnd(p, end, m_eof, m_delimiter, line, more) == Scan::NeedMore)
            return Parse::NeedMore;
        m_fields.push_back({ text.begin, text.size, quoted, text.inScratch });
    }
    m_pos = p - base;
    m_nextLine = line;
    m_recordLine = recordLine;
    return Parse::Record;
}

bool CsvReader::next()
{
    if (m_error)
        return false;
    for (;;) {
        switch (parseRecord()) {
        case Parse::Record:
            return true;
        case Parse::End:
        case Parse::Failed:
            return false;
        case Parse::NeedMore:
            if (!fill() && m_error)
                return false;
            break;
        }
    }
}

} // namespace skytrace
