#include "io/readerregistry.h"

#include "io/csvtrackreader.h"
#include "io/dataflashreader.h"
#include "io/gdalreader.h"
#include "io/kmlreader.h"
#include "io/tlogreader.h"
#include "io/ulogreader.h"

#include <QFileInfo>
#include <QtGlobal>

namespace skytrace {

namespace {

constexpr const char *kCsvExtensions[] = { "csv", "tsv", "txt" };
constexpr const char *kCsvAliases[] = { "tsv", "txt" };
constexpr const char *kGpxExtensions[] = { "gpx" };
constexpr const char *kKmlExtensions[] = { "kml" };
constexpr const char *kGeoJsonExtensions[] = { "geojson", "json" };
constexpr const char *kGeoJsonAliases[] = { "json" };
constexpr const char *kGpkgExtensions[] = { "gpkg" };
constexpr const char *kShpExtensions[] = { "shp" };
constexpr const char *kUlogExtensions[] = { "ulg" };
constexpr const char *kDataflashExtensions[] = { "bin" };
constexpr const char *kTlogExtensions[] = { "tlog" };

Expected<Track> readCsvTrack(const QString &path, InputRole role, const ReadOptions &o, ReadReport *r)
{
    return CsvTrackReader::readTrack(path, role, o, r);
}
Expected<std::vector<Sensor>> readCsvSensors(const QString &path, const ReadOptions &o, ReadReport *r)
{
    return CsvTrackReader::readSensors(path, o, r);
}
Expected<Track> readKmlTrack(const QString &path, InputRole role, const ReadOptions &o, ReadReport *r)
{
    return KmlReader::readTrack(path, role, o, r);
}
Expected<std::vector<Sensor>> readKmlSensors(const QString &path, const ReadOptions &o, ReadReport *r)
{
    return KmlReader::readSensors(path, o, r);
}
Expected<Track> readOgrTrack(const QString &path, InputRole role, const ReadOptions &o, ReadReport *r)
{
    return GdalReader::readTrack(path, role, o, r);
}
Expected<std::vector<Sensor>> readOgrSensors(const QString &path, const ReadOptions &o, ReadReport *r)
{
    return GdalReader::readSensors(path, o, r);
}

// The titles are translated where they are shown (the import dialog).
const ReaderInfo kReaders[] = {
    { .format = "csv",
        .title = QT_TRANSLATE_NOOP("Readers", "CSV / TSV text"),
        .extensions = kCsvExtensions,
        .aliases = kCsvAliases,
        .gdalDriver = nullptr,
        .textPreview = true,
        .readTrack = readCsvTrack,
        .readSensors = readCsvSensors },
    { .format = "gpx",
        .title = QT_TRANSLATE_NOOP("Readers", "GPX"),
        .extensions = kGpxExtensions,
        .aliases = {},
        .gdalDriver = "GPX",
        .textPreview = false,
        .readTrack = readOgrTrack,
        .readSensors = readOgrSensors },
    { .format = "kml",
        .title = QT_TRANSLATE_NOOP("Readers", "KML (gx:Track, timed placemarks)"),
        .extensions = kKmlExtensions,
        .aliases = {},
        .gdalDriver = nullptr,
        .textPreview = false,
        .readTrack = readKmlTrack,
        .readSensors = readKmlSensors },
    { .format = "geojson",
        .title = QT_TRANSLATE_NOOP("Readers", "GeoJSON"),
        .extensions = kGeoJsonExtensions,
        .aliases = kGeoJsonAliases,
        .gdalDriver = "GeoJSON",
        .textPreview = false,
        .readTrack = readOgrTrack,
        .readSensors = readOgrSensors },
    { .format = "gpkg",
        .title = QT_TRANSLATE_NOOP("Readers", "GeoPackage"),
        .extensions = kGpkgExtensions,
        .aliases = {},
        .gdalDriver = "GPKG",
        .textPreview = false,
        .readTrack = readOgrTrack,
        .readSensors = readOgrSensors },
    { .format = "shp",
        .title = QT_TRANSLATE_NOOP("Readers", "Shapefile"),
        .extensions = kShpExtensions,
        .aliases = {},
        .gdalDriver = "ESRI Shapefile",
        .textPreview = false,
        .readTrack = readOgrTrack,
        .readSensors = readOgrSensors },
    { .format = "ulog",
        .title = QT_TRANSLATE_NOOP("Readers", "PX4 ULog flight log"),
        .extensions = kUlogExtensions,
        .aliases = {},
        .gdalDriver = nullptr,
        .textPreview = false,
        .readTrack = UlogReader::readTrack,
        .readSensors = UlogReader::readSensors },
    { .format = "dataflash",
        .title = QT_TRANSLATE_NOOP("Readers", "ArduPilot DataFlash log"),
        .extensions = kDataflashExtensions,
        .aliases = {},
        .gdalDriver = nullptr,
        .textPreview = false,
        .readTrack = DataflashReader::readTrack,
        .readSensors = DataflashReader::readSensors },
    { .format = "tlog",
        .title = QT_TRANSLATE_NOOP("Readers", "MAVLink telemetry log"),
        .extensions = kTlogExtensions,
        .aliases = {},
        .gdalDriver = nullptr,
        .textPreview = false,
        .readTrack = TlogReader::readTrack,
        .readSensors = TlogReader::readSensors },
};

bool contains(std::span<const char *const> names, const QString &name)
{
    for (const char *n : names)
        if (name == QLatin1String(n))
            return true;
    return false;
}

} // namespace

std::span<const ReaderInfo> readerRegistry() { return kReaders; }

const ReaderInfo *readerForFormat(const QString &format)
{
    const QString f = format.trimmed().toLower();
    for (const ReaderInfo &r : kReaders)
        if (f == QLatin1String(r.format) || contains(r.aliases, f))
            return &r;
    return nullptr;
}

const ReaderInfo *readerForPath(const QString &path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    for (const ReaderInfo &r : kReaders)
        if (contains(r.extensions, ext))
            return &r;
    return nullptr;
}

QString readerFormatNames()
{
    QStringList names;
    for (const ReaderInfo &r : kReaders)
        names << QLatin1String(r.format);
    return names.join(QStringLiteral(", "));
}

QString readerFilePatterns()
{
    QStringList patterns;
    for (const ReaderInfo &r : kReaders)
        for (const char *ext : r.extensions)
            patterns << QStringLiteral("*.") + QLatin1String(ext);
    return patterns.join(QLatin1Char(' '));
}

} // namespace skytrace
