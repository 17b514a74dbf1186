// CsvReader (the RFC 4180 tokenizer): the same records, quote flags, line numbers and error whatever
// the block boundaries. The reference reads everything in one 256 KiB block; the other run gets the
// data from a device that returns 1–16 bytes per read. Header bytes of the input:
//   [0] delimiter: 0 detect, else one of , ; TAB |     [1] chunk size 1–16
//   [2] bits 0–1: 1 or 3 = a small detection probe (CsvReader::setProbeSize, 4 + [3] % 61 bytes,
//       the same in both runs), so that the data past it really arrives piece by piece — the cheap
//       way, half of all inputs; 2 with bits 2–3 clear (1 input in 16) = the real 64 KiB probe
//       with a 60–64 KiB '#' comment prefix in front, [3] and bits 4–7 placing the 64 KiB mark at
//       any offset of the data (the prefix costs ~50× more per input); else the whole data lies
//       inside the default probe.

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

Result tokenize(QIODevice *device, qsizetype blockSize, char delimiter, qsizetype probe)
{
    Result r;
    CsvReader csv(device, blockSize);
    csv.setProbeSize(probe);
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
    qsizetype probe = CsvReader::kDefaultProbe;
    const int mode = data[2] & 3;
    if (mode == 1 || mode == 3) {
        probe = 4 + data[3] % 61;
    } else if (mode == 2 && (data[2] & 12) == 0) {
        // '#' comment lines of 64 bytes, then a shorter one to set the length exactly.
        prefix = 65536 - 4096 + qint64(data[3]) * 16 + (data[2] >> 4);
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
    const Result reference = tokenize(&whole, qsizetype(256) << 10, delimiter, probe); // in one block

    fuzz::ChunkedDevice pieces(text, prefix, chunk);
    const Result chunked = tokenize(&pieces, 4 + data[1] / 16, delimiter, probe);

    // The harness itself: past the prefix or the small probe the data really came in pieces
    // (unless a read failed early).
    if ((prefix > 0 || probe < CsvReader::kDefaultProbe) && chunked.started && !chunked.error)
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
