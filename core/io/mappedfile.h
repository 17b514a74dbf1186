#pragma once

// What the flight-log readers (ulogreader, dataflashreader, tlogreader) share: the file's bytes,
// mapped (or read whole when it cannot be mapped) for as long as a MappedFile lives — open() checks
// the file as every reader does (io/inputfile.h) and refuses an empty one, its Errors naming the
// file — and the track of the fixes a log parser found (assembleFlightLogTrack).

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <span>
#include <vector>

namespace skytrace {

class MappedFile
{
public:
    Status open(const QString &path);
    std::span<const std::uint8_t> bytes() const noexcept { return m_bytes; }

private:
    QFile m_file;
    QByteArray m_copy;
    std::span<const std::uint8_t> m_bytes;
};

// A flight log's fixes (UTC, each at the byte offset of its message) as a track, through the
// TrackAssembler: report preset and time base, the parser's warnings ("<path>: …"), `noFixWarning`
// when not empty, then the fixes; no fix at all is the Error `noFixError` naming the file.
struct FlightLogFixes
{
    const char *preset; // "ulog"
    QString timeBase; // ReadReport::timeAnchor: which clock gave UTC
    const QStringList &warnings;
    QString noFixWarning;
    const std::vector<GeoFix> &fixes;
    QString noFixError;
};
Expected<Track> assembleFlightLogTrack(
    const QString &path, const ReadOptions &options, ReadReport *report, const FlightLogFixes &log);

} // namespace skytrace
