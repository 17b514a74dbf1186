// KmlReader on any bytes (written to a file under /dev/shm, as the reader takes a path): never a
// crash, hang or undefined behaviour; tracks sorted without duplicates inside WGS84, sensors inside
// WGS84; errors one line. [0] bit 0: read sensors instead of a track; bit 1: estimates role.

#include "fuzzcommon.h"
#include "io/kmlreader.h"

#include <QFile>

#include <unistd.h>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > 65536)
        return 0;
    static const QString path = QStringLiteral("/dev/shm/skytrace-fuzz-kml-%1.kml").arg(::getpid());
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
            fuzz::fail("cannot write", path);
        f.write(reinterpret_cast<const char *>(data) + 1, qint64(size) - 1);
    }
    ReadOptions options;
    ReadReport report;
    if (data[0] & 1) {
        const Expected<std::vector<Sensor>> sensors = KmlReader::readSensors(path, options, &report);
        if (!sensors) {
            fuzz::checkError(sensors.error());
            return 0;
        }
        for (const Sensor &s : *sensors)
            fuzz::check(s.lat >= -90 && s.lat <= 90 && s.lon >= -180 && s.lon <= 180, "sensor outside WGS84");
        return 0;
    }
    const Expected<Track> track
        = KmlReader::readTrack(path, data[0] & 2 ? InputRole::Estimates : InputRole::Truth, options, &report);
    if (!track) {
        fuzz::checkError(track.error());
        return 0;
    }
    const std::vector<GeoFix> &fixes = track->fixes;
    fuzz::check(!fixes.empty(), "a track without fixes was accepted");
    for (size_t i = 0; i < fixes.size(); ++i) {
        fuzz::check(fixes[i].lat >= -90 && fixes[i].lat <= 90 && fixes[i].lon >= -180 && fixes[i].lon <= 180,
            "fix outside WGS84");
        if (i > 0)
            fuzz::check(fixes[i - 1].t < fixes[i].t, "fixes not strictly increasing in time");
    }
    for (const QString &w : report.warnings)
        fuzz::check(!w.contains(QLatin1Char('\n')), "multi-line warning", w.left(200));
    return 0;
}
