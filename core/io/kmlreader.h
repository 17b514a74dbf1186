#pragma once

// KmlReader reads KML with QXmlStreamReader (DESIGN §2; GDAL's LIBKML driver drops timestamps):
// Placemark Points with <name> as sensors, and gx:Track (<when> + <gx:coord> "lon lat alt") — or
// Points with a <TimeStamp><when> — as timed tracks. A KML that holds only LineStrings has no
// times: reading a track from it is an Error saying so, with the line of the first LineString.
// Stateless; XML errors become an Error with the reader's line number. ReadOptions::progress hears
// the bytes parsed (the first 70 % of a track read) and the points converted, every 4096 XML tokens
// or points, and can stop the read there.

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

class KmlReader
{
public:
    static Expected<Track> readTrack(
        const QString &path, InputRole role, const ReadOptions &options, ReadReport *report = nullptr);
    static Expected<std::vector<Sensor>> readSensors(
        const QString &path, const ReadOptions &options, ReadReport *report = nullptr);
};

} // namespace skytrace
