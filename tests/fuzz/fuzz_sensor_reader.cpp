// CsvTrackReader::readSensors on any bytes: never a crash or undefined behaviour; sensors come back
// with a name and coordinates inside the WGS84 ranges; an error is one line.
//   [0] bit 0: an explicit "name" column mapping   rest: the file

#include "fuzzcommon.h"
#include "io/csvtrackreader.h"

#include <QBuffer>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 65536)
        return 0;
    ReadOptions options;
    if (data[0] & 1)
        options.columns.insert(QStringLiteral("name"), QStringLiteral("id"));
    if (data[0] & 2)
        options.maxBadRowFraction = 1.0;
    QBuffer buffer;
    buffer.setData(reinterpret_cast<const char *>(data) + 1, qsizetype(size) - 1);
    buffer.open(QIODevice::ReadOnly);
    ReadReport report;
    const Expected<std::vector<Sensor>> sensors
        = CsvTrackReader::readSensors(&buffer, QStringLiteral("sensors.csv"), options, &report);
    if (!sensors) {
        fuzz::checkError(sensors.error());
        return 0;
    }
    fuzz::check(!sensors->empty(), "a sensor file without sensors was accepted");
    for (const Sensor &s : *sensors)
        fuzz::check(s.lat >= -90 && s.lat <= 90 && s.lon >= -180 && s.lon <= 180, "sensor outside WGS84",
            s.name.left(100));
    for (const QString &m : report.messages)
        fuzz::check(!m.contains(QLatin1Char('\n')), "multi-line row message", m.left(200));
    return 0;
}
