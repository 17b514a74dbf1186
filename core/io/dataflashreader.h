#pragma once

// DataflashReader: the truth track of an ArduPilot DataFlash log (`.bin`, DESIGN §2) — an adapter from the
// GPS fixes that readDataflashGps() (dataflashparser.h) finds to the TrackAssembler's row policy. The file is
// mapped, not read into memory; the fixes are the only copy kept. Errors name the file (and the byte offset
// where the log itself is at fault); warnings of the parser (a cut-off last message, skipped corrupt
// bytes) and the fixes dropped without a 3-D fix (Status < 3) go to the ReadReport. A flight log holds no
// sensor positions: readSensors is an Error saying so. Stateless.

#include "data/track.h"
#include "io/dataflashparser.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

class DataflashReader
{
public:
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    // The same with the message (GPS or POS) and GPS instance chosen (DataflashGpsOptions: the default is
    // GPS, its first instance with a 3-D fix).
    static Expected<Track> readTrack(const QString &path, const DataflashGpsOptions &gps,
        const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
};

} // namespace skytrace
