#include "io/dataflashreader.h"

#include "io/inputfile.h"
#include "io/trackassembler.h"

#include <QFile>

namespace skytrace {

namespace {

// The bytes of a file, mapped (or read when it cannot be mapped), for as long as it lives.
class LogBytes
{
public:
    Status open(const QString &path)
    {
        if (Status s = checkInputFile(path); !s)
            return s;
        m_file.setFileName(path);
        if (!m_file.open(QIODevice::ReadOnly))
            return makeError(QStringLiteral("cannot open: %1").arg(m_file.errorString()), path);
        if (m_file.size() == 0)
            return makeError(QStringLiteral("the file is empty"), path);
        if (uchar *map = m_file.map(0, m_file.size())) {
            m_bytes = { map, size_t(m_file.size()) };
            return Ok {};
        }
        m_copy = m_file.readAll();
        m_bytes = { reinterpret_cast<const std::uint8_t *>(m_copy.constData()), size_t(m_copy.size()) };
        return Ok {};
    }
    std::span<const std::uint8_t> bytes() const noexcept { return m_bytes; }

private:
    QFile m_file;
    QByteArray m_copy;
    std::span<const std::uint8_t> m_bytes;
};

} // namespace

Expected<Track> DataflashReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    return readTrack(path, DataflashGpsOptions {}, options, report);
}

Expected<Track> DataflashReader::readTrack(
    const QString &path, const DataflashGpsOptions &gps, const ReadOptions &options, ReadReport *report)
{
    LogBytes file;
    if (Status s = file.open(path); !s)
        return s.error();
    auto log = readDataflashGps(file.bytes(), path, gps);
    if (!log)
        return log.error();
    TrackAssembler assembler(path, options, report);
    assembler.report().preset = QStringLiteral("dataflash");
    assembler.report().timeFormat = QStringLiteral("utc");
    assembler.report().timeAnchor = log->timeBase;
    for (const QString &w : log->summary.warnings)
        assembler.warn(path + QStringLiteral(": ") + w);
    const QString source = log->message == "POS" ? QStringLiteral("POS")
                                                 : QStringLiteral("GPS instance %1").arg(log->instance);
    if (log->noFix > 0)
        assembler.warn(
            QStringLiteral("%1: %2 of the %3 messages of %4 have no 3-D fix (%5) and were dropped")
                .arg(path)
                .arg(log->noFix)
                .arg(log->samples)
                .arg(source,
                    log->message == "POS" ? QStringLiteral("lat = lon = 0") : QStringLiteral("Status < 3")));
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
            QStringLiteral("no usable GPS fix in %1 (%2 messages)").arg(source).arg(log->samples), path);
    return assembler.finishTrack();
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
