#include "io/trackreader.h"

#include "io/gdalreader.h"
#include "io/inputfile.h"
#include "io/kmlreader.h"

#include <QFileInfo>

namespace skytrace {

QString inputRoleName(InputRole role)
{
    switch (role) {
    case InputRole::Truth:
        return QStringLiteral("truth");
    case InputRole::Estimates:
        return QStringLiteral("estimates");
    case InputRole::Sensors:
        return QStringLiteral("sensors");
    }
    return {};
}

Expected<QString> resolveInputFormat(const QString &path, const QString &format)
{
    static const QStringList kFormats = { QStringLiteral("csv"), QStringLiteral("gpx"), QStringLiteral("kml"),
        QStringLiteral("geojson"), QStringLiteral("gpkg"), QStringLiteral("shp") };
    const QString f = format.trimmed().toLower();
    if (!f.isEmpty() && f != QLatin1String("auto")) {
        if (f == QLatin1String("tsv") || f == QLatin1String("txt"))
            return QStringLiteral("csv");
        if (f == QLatin1String("json"))
            return QStringLiteral("geojson");
        if (!kFormats.contains(f))
            return makeError(QStringLiteral("unknown format \"%1\" (use auto, %2)")
                                 .arg(format, kFormats.join(QStringLiteral(", "))),
                path);
        return f;
    }
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("csv") || ext == QLatin1String("tsv") || ext == QLatin1String("txt"))
        return QStringLiteral("csv");
    if (ext == QLatin1String("json") || ext == QLatin1String("geojson"))
        return QStringLiteral("geojson");
    if (kFormats.contains(ext))
        return ext;
    return makeError(
        QStringLiteral("cannot tell the format from the extension \".%1\"; set format to one of: %2")
            .arg(ext, kFormats.join(QStringLiteral(", "))),
        path);
}

Expected<Track> readTrack(const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    const auto format = resolveInputFormat(path, options.format);
    if (!format)
        return format.error();
    if (*format == QLatin1String("csv"))
        return CsvTrackReader::readTrack(path, role, options, report);
    if (*format == QLatin1String("kml"))
        return KmlReader::readTrack(path, role, options, report);
    ReadOptions gdalOptions = options;
    gdalOptions.format = *format;
    return GdalReader::readTrack(path, role, gdalOptions, report);
}

Expected<std::vector<Sensor>> readSensors(const QString &path, const ReadOptions &options, ReadReport *report)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    const auto format = resolveInputFormat(path, options.format);
    if (!format)
        return format.error();
    if (*format == QLatin1String("csv"))
        return CsvTrackReader::readSensors(path, options, report);
    if (*format == QLatin1String("kml"))
        return KmlReader::readSensors(path, options, report);
    ReadOptions gdalOptions = options;
    gdalOptions.format = *format;
    return GdalReader::readSensors(path, gdalOptions, report);
}

Expected<CsvPreview> previewCsv(const QString &path, int maxRows, InputRole role, const ReadOptions &options)
{
    return CsvTrackReader::preview(path, maxRows, role, options);
}

} // namespace skytrace
