// CsvReader (the RFC 4180 tokenizer): the same records, quote flags, line numbers and error whatever
// the block boundaries. The reference reads everything in one 256 KiB block; the other run gets the
// data from a device that returns 1–16 bytes per read. Header bytes of the input:
//   [0] delimiter: 0 detect, else one of , ; TAB |     [1] chunk size 1–16
//   [2] bit 0: put a 60–64 KiB '#' comment prefix in front, so that the data lies past the reader's
//       64 KiB detection probe (which is always read whole) and really arrives piece by piece;
//       [3] fine-tunes the prefix length so that the 64 KiB mark falls at any offset of the data.

#include "fuzzcommon.h"
#include "io/csvreader.h"

#include <QBuffer>

#include <string>
#include <vector>

using namespace skytrace;

namespace {

struct Record
{
    qint64 line = 0;
    std::vector<std::pair<std::string, bool>> fields;
    bool operator==(const Record &) const = default;
};

struct Result
{
    bool started = false;
    char delimiter = 0;
    std::vector<Record> records;
    std::optional<Error> error;
};

Result tokenize(QIODevice *device, qsizetype blockSize, char delimiter)
{
    Result r;
    CsvReader csv(device, blockSize);
    const Status s = csv.start(delimiter);
    if (!s) {
        r.error = s.error();
        return r;
    }
    r.started = true;
    r.delimiter = csv.delimiter();
    qint64 lastLine = 0;
    while (csv.next()) {
        Record rec;
        rec.line = csv.line();
        fuzz::check(rec.line > lastLine, "record lines not increasing");
        fuzz::check(csv.size() >= 1, "a record without fields");
        lastLine = rec.line;
        for (int i = 0; i < csv.size(); ++i)
            rec.fields.emplace_back(std::string(csv.field(i)), csv.isQuoted(i));
        r.records.push_back(std::move(rec));
    }
    r.error = csv.error();
    return r;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 4 || size > 65536)
        return 0;
    static constexpr char kDelimiters[] = { 0, ',', ';', '\t', '|' };
    const char delimiter = kDelimiters[data[0] % sizeof(kDelimiters)];
    const qint64 chunk = 1 + data[1] % 16;
    QByteArray text;
    qint64 prefix = 0;
    if (data[2] & 1) {
        // '#' comment lines of 64 bytes, then a shorter one to set the length exactly.
        prefix = 65536 - 4096 + qint64(data[3]) * 16 + (data[2] >> 1) % 16;
        text.reserve(prefix + qsizetype(size));
        while (text.size() + 64 <= prefix)
            text += QByteArray(63, '#') + '\n';
        if (text.size() < prefix)
            text += QByteArray(prefix - text.size() - 1, '#') + '\n';
    }
    text.append(reinterpret_cast<const char *>(data) + 4, qsizetype(size) - 4);

    QBuffer whole;
    whole.setData(text);
    whole.open(QIODevice::ReadOnly);
    const Result reference = tokenize(&whole, qsizetype(256) << 10, delimiter); // all of it in one block

    fuzz::ChunkedDevice pieces(text, prefix, chunk);
    const Result chunked = tokenize(&pieces, 4 + data[1] / 16, delimiter);

    // The harness itself: past the prefix the data really came in pieces (unless a read failed early).
    if (prefix > 0 && chunked.started && !chunked.error)
        fuzz::check(pieces.reads() >= (qint64(size) - 4) / chunk, "the device was not read piece by piece",
            QString::number(pieces.reads()));
    fuzz::check(reference.started == chunked.started, "start() differs with the block size");
    fuzz::check(reference.delimiter == chunked.delimiter, "delimiter differs with the block size");
    fuzz::check(reference.records.size() == chunked.records.size(),
        "record count differs with the block size",
        QStringLiteral("%1 vs %2").arg(reference.records.size()).arg(chunked.records.size()));
    for (size_t i = 0; i < reference.records.size(); ++i)
        fuzz::check(reference.records[i] == chunked.records[i], "record differs with the block size",
            QStringLiteral("record %1 (line %2 vs %3)")
                .arg(i)
                .arg(reference.records[i].line)
                .arg(chunked.records[i].line));
    fuzz::check(
        reference.error.has_value() == chunked.error.has_value(), "error differs with the block size");
    if (reference.error) {
        fuzz::check(reference.error->line == chunked.error->line
                && reference.error->message == chunked.error->message,
            "error differs with the block size",
            reference.error->toString() + QStringLiteral(" vs ") + chunked.error->toString());
        fuzz::checkError(*reference.error);
    }
    return 0;
}
