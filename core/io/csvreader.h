#pragma once

// CsvReader is a streaming RFC 4180 tokenizer over a QIODevice (DESIGN §2). It reads big blocks,
// splits records on bytes and hands out fields as string_views into its own buffer — no QString
// per cell. Handles: delimiter detection among , ; TAB | (from the first lines), quoted fields with
// delimiters, doubled quotes and newlines (line numbers stay right), a UTF-8 BOM, CRLF or LF line
// ends, blank lines and '#' comment lines (skipped).
// The device is not owned and must stay open while reading. Field views are valid until the next
// call to next(). Failures (I/O error, binary data, UTF-16, an unterminated quote) end the
// iteration; error() then says what and where. With a ProgressReporter (not owned) it reports the
// bytes consumed / device size before reading each block and 1 at the end, and a cancel ends the
// iteration with cancelledError() at the next block.

#include "util/expected.h"
#include "util/progress.h"

#include <QIODevice>

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skytrace {

class CsvReader
{
public:
    explicit CsvReader(QIODevice *device, qsizetype blockSize = qsizetype(4) << 20);

    // Before start(); null = no reporting. Sequential devices (no size) only report the end.
    void setProgress(ProgressReporter *progress);

    // Before start(): how many bytes start() reads first and looks at to reject binary data and
    // detect the delimiter (kDefaultProbe; at least 4, so that a BOM or a UTF-16 mark is always seen whole).
    // The fuzz harness makes it small so that short inputs also arrive in pieces after it.
    static constexpr qsizetype kDefaultProbe = 65536;
    void setProbeSize(qsizetype bytes) noexcept { m_probe = std::max<qsizetype>(bytes, 4); }

    // Reads the probe (at least its first bytes, or all data when shorter), skips a BOM, rejects
    // binary data in it and detects the delimiter from it (delimiter 0 = detect). Fails on an I/O
    // error or when the data is not text. What it decides depends on the probe's bytes only, never
    // on how many more bytes the device handed over with them.
    Status start(char delimiter = 0);

    // Advances to the next record; false at the end of the data or on an error (see error()).
    bool next();

    char delimiter() const noexcept { return m_delimiter; }
    qint64 line() const noexcept { return m_recordLine; } // 1-based line where the record starts
    int size() const noexcept { return int(m_fields.size()); }
    std::string_view field(int i) const noexcept
    {
        const Field &f = m_fields[size_t(i)];
        return { (f.inScratch ? m_scratch.data() : m_buffer.data()) + f.begin, size_t(f.size) };
    }
    bool isQuoted(int i) const noexcept { return m_fields[size_t(i)].quoted; }
    qint64 bytesConsumed() const noexcept { return m_consumedBefore + m_pos; }

    const std::optional<Error> &error() const noexcept { return m_error; }

    // The most plausible delimiter of a text sample (its first lines); ',' when none occurs.
    static char detectDelimiter(std::string_view sample);

private:
    struct Field
    {
        qsizetype begin = 0;
        qsizetype size = 0;
        bool quoted = false;
        bool inScratch = false;
    };
    enum class Parse
    {
        Record,
        NeedMore,
        End,
        Failed
    };

    bool fill();
    Parse parseRecord();

    QIODevice *m_device;
    qsizetype m_blockSize;
    qsizetype m_probe = kDefaultProbe;
    ProgressReporter *m_progress = nullptr;
    qint64 m_deviceSize = 0; // for progress; 0 = unknown
    std::vector<char> m_buffer;
    qsizetype m_pos = 0; // first unconsumed byte
    qsizetype m_end = 0; // end of valid data
    qint64 m_consumedBefore = 0;
    bool m_eof = false;
    char m_delimiter = ',';
    qint64 m_nextLine = 1;
    qint64 m_recordLine = 0;
    std::vector<Field> m_fields;
    std::string m_scratch; // unescaped quoted fields ("" → ")
    std::optional<Error> m_error;
};

} // namespace skytrace
