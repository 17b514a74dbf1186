#pragma once

// TlogReader: the truth track of a MAVLink telemetry log (`.tlog`, DESIGN §2) — an adapter from the
// fixes that readTlogGps() (tlogparser.h) finds to the TrackAssembler's row policy. The file is mapped,
// not read into memory; the fixes are the only copy kept. Errors name the file (and the byte offset
// where the log itself is at fault); warnings of the parser (a cut-off last record, records with a
// wrong CRC, skipped corrupt bytes) and the fixes dropped without a fix go to the ReadReport, the time
// base (SYSTEM_TIME, GPS_RAW_INT.time_usec or the record timestamps) to its timeAnchor. A telemetry log
// holds no sensor positions: readSensors is an Error saying so. Stateless.

#include "data/track.h"
#include "io/readoptions.h"
#include "io/tlogparser.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

class TlogReader
{
public:
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    // The same with the message (GLOBAL_POSITION_INT or GPS_RAW_INT) and system chosen (TlogGpsOptions:
    // the default is GLOBAL_POSITION_INT when the log has it, else GPS_RAW_INT, of the lowest sender).
    static Expected<Track> readTrack(const QString &path, const TlogGpsOptions &gps,
        const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
};

} // namespace skytrace
