#include "io/tlogreader.h"

#include "io/mappedfile.h"

namespace skytrace {

Expected<Track> TlogReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    return readTrack(path, TlogGpsOptions {}, options, report);
}

Expected<Track> TlogReader::readTrack(
    const QString &path, const TlogGpsOptions &gps, const ReadOptions &options, ReadReport *report)
{
    MappedFile file;
    if (Status s = file.open(path); !s)
        return s.error();
    auto log = readTlogGps(file.bytes(), path, gps);
    if (!log)
        return log.error();
    const QString source = QStringLiteral("%1 of system %2 component %3")
                               .arg(QString::fromLatin1(log->message))
                               .arg(log->system)
                               .arg(log->component);
    return assembleFlightLogTrack(path, options, report,
        { .preset = "tlog",
            .timeBase = log->timeBase,
            .warnings = log->summary.warnings,
            .noFixWarning = log->noFix > 0
                ? QStringLiteral("%1: %2 of the %3 messages (%4) have no fix (%5) and were dropped")
                      .arg(path)
                      .arg(log->noFix)
                      .arg(log->samples)
                      .arg(source,
                          log->message == "GPS_RAW_INT" ? QStringLiteral("fix_type < 3")
                                                        : QStringLiteral("lat = lon = 0"))
                : QString(),
            .fixes = log->fixes,
            .noFixError
            = QStringLiteral("no usable fix in %1 (%2 messages)").arg(source).arg(log->samples) });
}

Expected<std::vector<Sensor>> TlogReader::readSensors(const QString &path, const ReadOptions &, ReadReport *)
{
    return makeError(
        QStringLiteral("a MAVLink telemetry log holds no sensor positions; give the sensors as CSV, "
                       "KML, GeoJSON, GeoPackage or Shapefile"),
        path);
}

} // namespace skytrace
