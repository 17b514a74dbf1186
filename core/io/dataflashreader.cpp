#include "io/dataflashreader.h"

#include "io/mappedfile.h"

namespace skytrace {

Expected<Track> DataflashReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    return readTrack(path, DataflashGpsOptions {}, options, report);
}

Expected<Track> DataflashReader::readTrack(
    const QString &path, const DataflashGpsOptions &gps, const ReadOptions &options, ReadReport *report)
{
    MappedFile file;
    if (Status s = file.open(path); !s)
        return s.error();
    auto log = readDataflashGps(file.bytes(), path, gps);
    if (!log)
        return log.error();
    const QString source = log->message == "POS" ? QStringLiteral("POS")
                                                 : QStringLiteral("GPS instance %1").arg(log->instance);
    return assembleFlightLogTrack(path, options, report,
        { .preset = "dataflash",
            .timeBase = log->timeBase,
            .warnings = log->summary.warnings,
            .noFixWarning = log->noFix > 0
                ? QStringLiteral("%1: %2 of the %3 messages of %4 have no 3-D fix (%5) and were dropped")
                      .arg(path)
                      .arg(log->noFix)
                      .arg(log->samples)
                      .arg(source,
                          log->message == "POS" ? QStringLiteral("lat = lon = 0")
                                                : QStringLiteral("Status < 3"))
                : QString(),
            .fixes = log->fixes,
            .noFixError
            = QStringLiteral("no usable GPS fix in %1 (%2 messages)").arg(source).arg(log->samples) });
}

Expected<std::vector<Sensor>> DataflashReader::readSensors(
    const QString &path, const ReadOptions &, ReadReport *)
{
    return makeError(
        QStringLiteral(
            "an ArduPilot DataFlash flight log holds no sensor positions; give the sensors as CSV, "
            "KML, GeoJSON, GeoPackage or Shapefile"),
        path);
}

} // namespace skytrace
