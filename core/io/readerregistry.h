#pragma once

// The input formats, one ReaderInfo each, in one table (DESIGN §2): the format name used by the
// project key `format`, the file extensions that select it under "auto", other names the key
// accepts, the OGR driver for formats read through GDAL, and the reader's functions. The front door
// (trackreader.h), the GDAL reader's driver choice, the project file's message and the import
// dialog's file filter all read this table: a new format is a reader file, one entry in
// readerregistry.cpp and its test (docs/ARCHITECTURE.md, "Where to add…").

#include "data/track.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>
#include <QStringList>

#include <span>
#include <vector>

namespace skytrace {

struct ReaderInfo
{
    using TrackFn
        = Expected<Track> (*)(const QString &path, InputRole role, const ReadOptions &, ReadReport *);
    using SensorsFn
        = Expected<std::vector<Sensor>> (*)(const QString &path, const ReadOptions &, ReadReport *);

    const char *format; // "csv": the project key's value and ReadOptions::format
    const char *title; // "CSV / TSV text": for file dialogs (QT_TRANSLATE_NOOP("Readers", …))
    std::span<const char *const> extensions; // lower case, without the dot; the first is the usual one
    std::span<const char *const> aliases; // further names accepted for `format` ("tsv", "json")
    const char *gdalDriver; // OGR short name for formats read through GDAL, else nullptr
    bool textPreview; // the import dialog can show the first rows as a table (CsvTrackReader::preview)
    TrackFn readTrack;
    SensorsFn readSensors;
};

// Every format, in the order file dialogs list them.
std::span<const ReaderInfo> readerRegistry();

// By format name or alias (case and surrounding blanks ignored), or by a path's extension;
// nullptr when none matches.
const ReaderInfo *readerForFormat(const QString &format);
const ReaderInfo *readerForPath(const QString &path);

// "csv, gpx, kml, geojson, gpkg, shp": for messages listing the valid values.
QString readerFormatNames();
// "*.csv *.tsv *.txt *.gpx …": every extension, for a file dialog's filter.
QString readerFilePatterns();

} // namespace skytrace
