// readTlogGps (and with it TlogParser) on any bytes, in memory as the reader maps a file: never a
// crash, hang or undefined behaviour; fixes inside the file with finite positions; errors and warnings
// one line. [0] picks the options: bits 0–1 the message (auto, GLOBAL_POSITION_INT, GPS_RAW_INT), bit 2
// system 1 only.

#include "fuzzcommon.h"
#include "io/tlogparser.h"

#include <cmath>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 20)
        return 0;
    TlogGpsOptions options;
    const int message = data[0] & 3;
    options.message = message == 1 ? QByteArray("GLOBAL_POSITION_INT")
        : message == 2             ? QByteArray("GPS_RAW_INT")
                                   : QByteArray();
    options.system = data[0] & 4 ? 1 : -1;
    const Expected<TlogGpsTrack> log
        = readTlogGps({ data + 1, size - 1 }, QStringLiteral("fuzz.tlog"), options);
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
    fuzz::check(log->summary.warnings.size() <= 3, "too many warnings");
    fuzz::check(!log->timeBase.contains(QLatin1Char('\n')), "multi-line time base");
    return 0;
}
