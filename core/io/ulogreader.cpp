#include "io/ulogreader.h"

#include "io/mappedfile.h"

namespace skytrace {

Expected<Track> UlogReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    return readTrack(path, UlogGpsOptions {}, options, report);
}

Expected<Track> UlogReader::readTrack(
    const QString &path, const UlogGpsOptions &gps, const ReadOptions &options, ReadReport *report)
{
    MappedFile file;
    if (Status s = file.open(path); !s)
        return s.error();
    auto log = readUlogGps(file.bytes(), path, gps);
    if (!log)
        return log.error();
    const QString source
        = QStringLiteral("%1 instance %2").arg(QString::fromLatin1(log->topic)).arg(log->instance);
    return assembleFlightLogTrack(path, options, report,
        { .preset = "ulog",
            .timeBase = log->timeBase,
            .warnings = log->summary.warnings,
            .noFixWarning = log->noFix > 0
                ? QStringLiteral(
                    "%1: %2 of the %3 samples of %4 have no 3-D fix (fix_type < 3) and were dropped")
                      .arg(path)
                      .arg(log->noFix)
                      .arg(log->samples)
                      .arg(source)
                : QString(),
            .fixes = log->fixes,
            .noFixError
            = QStringLiteral("no usable GPS fix in %1 (%2 samples)").arg(source).arg(log->samples) });
}

Expected<std::vector<Sensor>> UlogReader::readSensors(const QString &path, const ReadOptions &, ReadReport *)
{
    return makeError(
        QStringLiteral("a PX4 ULog flight log holds no sensor positions; give the sensors as CSV, "
                       "KML, GeoJSON, GeoPackage or Shapefile"),
        path);
}

} // namespace skytrace
