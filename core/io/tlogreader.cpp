#include "io/tlogreader.h"

#include "io/mappedfile.h"
#include "io/trackassembler.h"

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
    TrackAssembler assembler(path, options, report);
    assembler.report().preset = QStringLiteral("tlog");
    assembler.report().timeFormat = QStringLiteral("utc");
    assembler.report().timeAnchor = log->timeBase;
    for (const QString &w : log->summary.warnings)
        assembler.warn(path + QStringLiteral(": ") + w);
    const QString source = QStringLiteral("%1 of system %2 component %3")
                               .arg(QString::fromLatin1(log->message))
                               .arg(log->system)
                               .arg(log->component);
    if (log->noFix > 0)
        assembler.warn(QStringLiteral("%1: %2 of the %3 messages (%4) have no fix (%5) and were dropped")
                           .arg(path)
                           .arg(log->noFix)
                           .arg(log->samples)
                           .arg(source,
                               log->message == "GPS_RAW_INT" ? QStringLiteral("fix_type < 3")
                                                             : QStringLiteral("lat = lon = 0")));
    assembler.reserve(log->fixes.size());
    for (const GeoFix &fix : log->fixes) {
        assembler.countRow();
        SourceRow row;
        row.place = RowPlace(fix.sourceLine); // the byte offset of its message
        row.lat = fix.lat;
        row.lon = fix.lon;
        row.alt = fix.alt;
        row.time = RowTime::fromUtc(fix.t);
        assembler.add(row);
    }
    if (log->fixes.empty())
        return makeError(
            QStringLiteral("no usable fix in %1 (%2 messages)").arg(source).arg(log->samples), path);
    return assembler.finishTrack();
}

Expected<std::vector<Sensor>> TlogReader::readSensors(const QString &path, const ReadOptions &, ReadReport *)
{
    return makeError(
        QStringLiteral("a MAVLink telemetry log holds no sensor positions; give the sensors as CSV, "
                       "KML, GeoJSON, GeoPackage or Shapefile"),
        path);
}

} // namespace skytrace
