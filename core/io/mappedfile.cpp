#include "io/mappedfile.h"

#include "io/inputfile.h"
#include "io/trackassembler.h"

namespace skytrace {

Status MappedFile::open(const QString &path)
{
    if (Status s = checkInputFile(path); !s)
        return s;
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(m_file.errorString()), path);
    if (m_file.size() == 0)
        return makeError(QStringLiteral("the file is empty"), path);
    if (uchar *map = m_file.map(0, m_file.size())) {
        m_bytes = { map, std::size_t(m_file.size()) };
        return Ok {};
    }
    m_copy = m_file.readAll();
    m_bytes = { reinterpret_cast<const std::uint8_t *>(m_copy.constData()), std::size_t(m_copy.size()) };
    return Ok {};
}

Expected<Track> assembleFlightLogTrack(
    const QString &path, const ReadOptions &options, ReadReport *report, const FlightLogFixes &log)
{
    TrackAssembler assembler(path, options, report);
    assembler.report().preset = QString::fromLatin1(log.preset);
    assembler.report().timeFormat = QStringLiteral("utc");
    assembler.report().timeAnchor = log.timeBase;
    for (const QString &w : log.warnings)
        assembler.warn(path + QStringLiteral(": ") + w);
    if (!log.noFixWarning.isEmpty())
        assembler.warn(log.noFixWarning);
    assembler.reserve(log.fixes.size());
    for (const GeoFix &fix : log.fixes) {
        assembler.countRow();
        SourceRow row;
        row.place = RowPlace(fix.sourceLine); // the byte offset of its message
        row.lat = fix.lat;
        row.lon = fix.lon;
        row.alt = fix.alt;
        row.time = RowTime::fromUtc(fix.t);
        assembler.add(row);
    }
    if (log.fixes.empty())
        return makeError(log.noFixError, path);
    return assembler.finishTrack();
}

} // namespace skytrace
