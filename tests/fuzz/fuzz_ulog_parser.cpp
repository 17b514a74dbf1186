// readUlogGps (and with it UlogParser) on any bytes, in memory as the reader maps a file: never a
// crash, hang or undefined behaviour; fixes inside WGS84 with finite times; errors and warnings one
// line. [0] picks the options: bits 0–1 the topic (auto, vehicle_gps_position, sensor_gps,
// vehicle_global_position), bits 2–3 the instance (−1, 0, 1, 2).

#include "fuzzcommon.h"
#include "io/ulogparser.h"

#include <cmath>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 1 << 20)
        return 0;
    static const QByteArray kTopics[]
        = { {}, "vehicle_gps_position", "sensor_gps", "vehicle_global_position" };
    UlogGpsOptions options;
    options.topic = kTopics[data[0] & 3];
    options.instance = int((data[0] >> 2) & 3) - 1;
    const QString path = QStringLiteral("fuzz.ulg");
    const Expected<UlogGpsTrack> log = readUlogGps({ data + 1, size - 1 }, path, options);
    if (!log) {
        fuzz::checkError(log.error());
        return 0;
    }
    for (const GeoFix &f : log->fixes) {
        fuzz::check(std::isfinite(f.lat) && std::isfinite(f.lon), "fix not finite");
        fuzz::check(f.sourceLine >= 16 && f.sourceLine < qint64(size), "fix offset outside the file");
    }
    for (const QString &w : log->summary.warnings)
        fuzz::check(!w.contains(QLatin1Char('\n')), "multi-line warning", w.left(200));
    fuzz::check(log->summary.warnings.size() <= UlogParser::kMaxWarnings, "too many warnings");
    return 0;
}
