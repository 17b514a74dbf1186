// readDataflashGps (and with it DataflashParser) on any bytes, in memory as the reader maps a file:
// never a crash, hang or undefined behaviour; fixes inside the file with finite positions; errors and
// warnings one line. [0] picks the options: bit 0 POS instead of GPS, bits 1–2 the instance (−1 … 2).

#include "fuzzcommon.h"
#include "io/dataflashparser.h"

#include <cmath>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 20)
        return 0;
    DataflashGpsOptions options;
    options.message = data[0] & 1 ? QByteArray("POS") : QByteArray("GPS");
    options.instance = int((data[0] >> 1) & 3) - 1;
    const Expected<DataflashGpsTrack> log
        = readDataflashGps({ data + 1, size - 1 }, QStringLiteral("fuzz.bin"), options);
    if (!log) {
        fuzz::checkError(log.error());
        return 0;
    }
    for (const GeoFix &f : log->fixes) {
        fuzz::check(std::isfinite(f.lat) && std::isfinite(f.lon), "fix not finite");
        fuzz::check(f.sourceLine >= 0 && f.sourceLine < qint64(size), "fix offset outside the file");
    }
    for (const QString &w : log->summary.warnings)
        fuzz::check(!w.contains(QLatin1Char('\n')), "multi-line warning", w.left(200));
    fuzz::check(log->summary.warnings.size() <= DataflashParser::kMaxWarnings, "too many warnings");
    return 0;
}
