// CsvTrackReader::readTrack on any bytes, with the options a project can set: never a crash or
// undefined behaviour; a track comes back sorted by time without duplicates, every fix inside the
// WGS84 ranges and at a real source line; an error is one line; the report adds up.
//   [0] role (truth / estimates) and time format   [1] time zone and date   rest: the file

#include "fuzzcommon.h"
#include "io/csvtrackreader.h"

#include <QBuffer>

#include <cmath>

using namespace skytrace;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 || size > 65536)
        return 0;
    static const char *const kFormats[]
        = { "auto", "iso", "datetime", "epoch_s", "epoch_ms", "hms", "relative" };
    static const char *const kZones[] = { "UTC", "+02:00", "Europe/Berlin", "America/New_York" };
    const InputRole role = data[0] & 1 ? InputRole::Estimates : InputRole::Truth;
    ReadOptions options;
    options.timeFormat = QLatin1String(kFormats[(data[0] >> 1) % 7]);
    options.timezone = QLatin1String(kZones[data[1] % 4]);
    if (data[1] & 4)
        options.date = QDate(2024, 3, 31);
    if (data[1] & 8)
        options.maxBadRowFraction = 1.0;
    QBuffer buffer;
    buffer.setData(reinterpret_cast<const char *>(data) + 2, qsizetype(size) - 2);
    buffer.open(QIODevice::ReadOnly);
    ReadReport report;
    const Expected<Track> track
        = CsvTrackReader::readTrack(&buffer, QStringLiteral("fuzz.csv"), role, options, &report);
    if (!track) {
        fuzz::checkError(track.error());
        return 0;
    }
    const std::vector<GeoFix> &fixes = track->fixes;
    fuzz::check(!fixes.empty(), "a track without fixes was accepted");
    for (size_t i = 0; i < fixes.size(); ++i) {
        const GeoFix &f = fixes[i];
        fuzz::check(f.lat >= -90 && f.lat <= 90 && f.lon >= -180 && f.lon <= 180, "fix outside WGS84");
        fuzz::check(f.sourceLine >= 1, "fix without a source line");
        if (i > 0)
            fuzz::check(fixes[i - 1].t < f.t, "fixes not strictly increasing in time");
    }
    fuzz::check(report.rowsKept == qint64(fixes.size()), "rowsKept is not the number of fixes");
    fuzz::check(report.rowsKept + report.rowsSkipped + report.noFixDropped + report.duplicatesDropped
            <= report.rowsRead,
        "the report counts more rows than were read");
    for (const QString &m : report.messages)
        fuzz::check(!m.contains(QLatin1Char('\n')), "multi-line row message", m.left(200));
    for (const QString &w : report.warnings)
        fuzz::check(!w.contains(QLatin1Char('\n')), "multi-line warning", w.left(200));
    return 0;
}
