#pragma once

// The front door of the input readers (DESIGN §2), used by the pipeline and the GUI: checks the
// file (inputfile.h), picks the reader from ReadOptions::format or the file extension through the
// reader registry (readerregistry.h) and returns the track / sensors or an Error naming file, line
// and problem (the headless run prints Error::toString() and exits 2).
//   .csv .tsv .txt → own CSV reader        .gpx .geojson .json .gpkg .shp → GDAL/OGR
//   .kml → QXmlStreamReader (gx:Track, Placemark points)
// Tracks come back sorted by time without duplicate timestamps; `report` (optional, caller-owned)
// says what was skipped, dropped or sorted.

#include "data/track.h"
#include "io/csvtrackreader.h"
#include "io/readoptions.h"
#include "util/expected.h"

#include <QString>

#include <vector>

namespace skytrace {

Expected<Track> readTrack(
    const QString &path, InputRole role, const ReadOptions &options = {}, ReadReport *report = nullptr);
Expected<std::vector<Sensor>> readSensors(
    const QString &path, const ReadOptions &options = {}, ReadReport *report = nullptr);

// For the GUI import dialog: header + the first maxRows rows as text, detected delimiter, preset,
// column roles and time format (CsvPreview::problem says what detection could not resolve).
Expected<CsvPreview> previewCsv(const QString &path, int maxRows = 20, InputRole role = InputRole::Truth,
    const ReadOptions &options = {});

// The registry's format name ("csv", "gpx", …) for options.format, or from the extension when
// "auto"; an Error for an unknown format or extension.
Expected<QString> resolveInputFormat(const QString &path, const QString &format);

} // namespace skytrace
