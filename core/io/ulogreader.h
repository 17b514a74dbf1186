#pragma once

// UlogReader: the truth track of a PX4 ULog (`.ulg`, DESIGN §2) — an adapter from the GPS fixes
// that readUlogGps() (ulogparser.h) finds to the TrackAssembler's row policy. The file is mapped,
// not read into memory; the fixes are the only copy kept. Errors name the file (and the byte offset
// where the log itself is at fault); warnings of the parser (a cut-off last message, skipped corrupt
// bytes) and the fixes dropped without a 3-D fix go to the ReadReport. A flight log holds no sensor
// positions: readSensors is an Error saying so. Stateless.

#include "data/track.h"
#include "io/readoptions.h"
#include "io/ulogparser.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

class UlogReader
{
public:
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    // The same with the GPS topic and instance chosen (UlogGpsOptions: the default is the first 3-D fix).
    static Expected<Track> readTrack(const QString &path, const UlogGpsOptions &gps,
        const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
};

} // namespace skytrace
