#include "io/gdalreader.h"

#include "data/timeparser.h"
#include "io/columnmatcher.h"
#include "io/fixcollector.h"
#include "io/inputfile.h"
#include "io/readerregistry.h"
#include "io/readersetup.h"

#include "util/gdalhandles.h"
#include "util/oneline.h"
#include "util/progress.h"
#include <QFileInfo>

#include <cpl_error.h>
#include <gdal.h>

#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace skytrace {

namespace {

using namespace gdal;

QString withGdalMessage(const QString &text)
{
    const QString gdal = lastGdalMessage();
    return gdal.isEmpty() ? text : text + QStringLiteral(" (GDAL: ") + gdal + QLatin1Char(')');
}

// The OGR driver of the format in the reader registry; nullptr (GDAL decides) for auto.
const char *driverFor(const QString &format)
{
    const ReaderInfo *reader = readerForFormat(format);
    return reader ? reader->gdalDriver : nullptr;
}

struct FieldInfo
{
    QString name;
    OGRFieldType type = OFTString;
};

std::vector<FieldInfo> layerFields(OGRLayerH layer)
{
    std::vector<FieldInfo> fields;
    OGRFeatureDefnH defn = OGR_L_GetLayerDefn(layer);
    const int n = OGR_FD_GetFieldCount(defn);
    for (int i = 0; i < n; ++i) {
        OGRFieldDefnH fd = OGR_FD_GetFieldDefn(defn, i);
        fields.push_back({ QString::fromUtf8(OGR_Fld_GetNameRef(fd)), OGR_Fld_GetType(fd) });
    }
    return fields;
}

QString fieldList(const std::vector<FieldInfo> &fields)
{
    QStringList names;
    for (const FieldInfo &f : fields)
        names << f.name;
    return names.isEmpty() ? QStringLiteral("(none)") : excerptList(names);
}

// -1 = none; an explicit mapping must exist (error otherwise).
Expected<int> findField(const std::vector<FieldInfo> &fields, const ReadOptions &options, const char *role,
    std::initializer_list<const char *> aliases)
{
    if (const auto index = options.columnIndices.constFind(QLatin1String(role));
        index != options.columnIndices.cend()) {
        if (*index >= 0 && std::size_t(*index) < fields.size())
            return *index;
        return makeError(
            QStringLiteral("field index %1 given for %2 is not in the layer (fields 0 to %3: %4)")
                .arg(*index)
                .arg(QLatin1String(role))
                .arg(qsizetype(fields.size()) - 1)
                .arg(fieldList(fields)));
    }
    const QString wanted = options.columns.value(QLatin1String(role)).trimmed();
    if (!wanted.isEmpty()) {
        for (size_t i = 0; i < fields.size(); ++i)
            if (fields[i].name.compare(wanted, Qt::CaseInsensitive) == 0
                || ColumnMatcher::normalize(fields[i].name) == ColumnMatcher::normalize(wanted))
                return int(i);
        return makeError(QStringLiteral("field \"%1\" given for %2 is not in the layer (fields: %3)")
                             .arg(wanted, QLatin1String(role), fieldList(fields)));
    }
    for (const char *alias : aliases)
        for (size_t i = 0; i < fields.size(); ++i)
            if (ColumnMatcher::normalize(fields[i].name) == QLatin1String(alias))
                return int(i);
    return -1;
}

// One field, one role (as ColumnMatcher::match for CSV columns): the first field that two of
// `roles` (role, field index; -1 none) share, as a message; nullopt when none is shared.
std::optional<QString> sameFieldProblem(const std::vector<FieldInfo> &fields, const ReadOptions &options,
    std::initializer_list<std::pair<const char *, int>> roles)
{
    if (const auto problem = ColumnMatcher::mappingProblem(options.columns, options.columnIndices))
        return problem;
    for (auto a = roles.begin(); a != roles.end(); ++a)
        for (auto b = a + 1; b != roles.end(); ++b)
            if (a->second >= 0 && a->second == b->second)
                return QStringLiteral("field \"%1\" would be both %2 and %3; each role needs a field of its "
                                      "own (map them in \"columns\")")
                    .arg(excerpt(fields[size_t(a->second)].name), QLatin1String(a->first),
                        QLatin1String(b->first));
    return std::nullopt;
}

bool isPointLayer(OGRLayerH layer)
{
    const OGRwkbGeometryType t = wkbFlatten(OGR_L_GetGeomType(layer));
    return t == wkbPoint || t == wkbUnknown;
}

// GPX: the named layers in order of preference; others: the first point layer. `count` = the
// chosen GPX layer's feature count (GPX must be counted to know that a layer is not empty).
OGRLayerH chooseLayer(GDALDatasetH ds, bool gpx, bool forSensors, GIntBig &count)
{
    if (gpx) {
        static constexpr const char *kForSensors[] = { "waypoints", "track_points", "route_points" };
        static constexpr const char *kForTracks[] = { "track_points", "route_points", "waypoints" };
        for (const char *name : forSensors ? kForSensors : kForTracks) {
            OGRLayerH layer = GDALDatasetGetLayerByName(ds, name);
            if (!layer)
                continue;
            count = OGR_L_GetFeatureCount(layer, TRUE);
            if (count > 0)
                return layer;
        }
        return nullptr;
    }
    const int n = GDALDatasetGetLayerCount(ds);
    for (int i = 0; i < n; ++i) {
        OGRLayerH layer = GDALDatasetGetLayer(ds, i);
        if (isPointLayer(layer))
            return layer;
    }
    return n > 0 ? GDALDatasetGetLayer(ds, 0) : nullptr;
}

struct OpenedLayer
{
    DatasetPtr dataset;
    OGRLayerH layer = nullptr;
    TransformPtr toWgs84; // null when the layer is WGS84 (or has no CRS) already
    bool gpx = false;
    GIntBig featureCount = -1; // -1 = unknown without a scan (then no fraction is reported)
};

// Every kProgressEvery features: the fraction of the layer read; false when the read must stop.
constexpr qint64 kProgressEvery = 4096;

bool continueReading(ProgressReporter *progress, qint64 featureNumber, GIntBig count)
{
    if (!progress || featureNumber % kProgressEvery != 0)
        return true;
    if (count > 0)
        progress->report(double(featureNumber) / double(count));
    return !progress->isCancelled();
}

Expected<OpenedLayer> openLayer(const QString &path, const ReadOptions &options, bool forSensors)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    GdalReader::ensureRegistered();
    const char *driver = driverFor(options.format);
    const char *const allowed[] = { driver, nullptr };
    OpenedLayer out;
    out.dataset.reset(GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
        driver ? allowed : nullptr, nullptr, nullptr));
    if (!out.dataset)
        return makeError(withGdalMessage(driver
                                 ? QStringLiteral("cannot open as %1 vector data").arg(QLatin1String(driver))
                                 : QStringLiteral("cannot open as vector data")),
            path);
    GDALDriverH used = GDALGetDatasetDriver(out.dataset.get());
    out.gpx = used && QLatin1String(GDALGetDriverShortName(used)) == QLatin1String("GPX");
    out.layer = chooseLayer(out.dataset.get(), out.gpx, forSensors, out.featureCount);
    if (!out.layer)
        return makeError(out.gpx ? QStringLiteral("GPX has no track points, route points or waypoints")
                                 : QStringLiteral("no layer with point features"),
            path);
    if (!out.gpx)
        out.featureCount = OGR_L_GetFeatureCount(out.layer, FALSE);
    if (OGRSpatialReferenceH src = OGR_L_GetSpatialRef(out.layer)) {
        SrsPtr wgs84(OSRNewSpatialReference(nullptr));
        OSRImportFromEPSG(wgs84.get(), 4326);
        OSRSetAxisMappingStrategy(wgs84.get(), OAMS_TRADITIONAL_GIS_ORDER);
        SrsPtr source(OSRClone(src));
        OSRSetAxisMappingStrategy(source.get(), OAMS_TRADITIONAL_GIS_ORDER);
        if (!OSRIsSame(source.get(), wgs84.get())) {
            out.toWgs84.reset(OCTNewCoordinateTransformation(source.get(), wgs84.get()));
            if (!out.toWgs84)
                return makeError(
                    withGdalMessage(QStringLiteral("cannot transform the layer's CRS to WGS84")), path);
        }
    }
    return out;
}

// Position of a point feature in WGS84; false when the feature is not a usable point.
bool pointOf(OGRFeatureH feature, OGRCoordinateTransformationH ct, double &lat, double &lon, double &z,
    bool &hasZ, QString &problem)
{
    OGRGeometryH g = OGR_F_GetGeometryRef(feature);
    if (!g) {
        problem = QStringLiteral("no geometry");
        return false;
    }
    if (wkbFlatten(OGR_G_GetGeometryType(g)) == wkbMultiPoint && OGR_G_GetGeometryCount(g) == 1)
        g = OGR_G_GetGeometryRef(g, 0);
    if (wkbFlatten(OGR_G_GetGeometryType(g)) != wkbPoint || OGR_G_IsEmpty(g)) {
        problem = QStringLiteral("not a point (%1)").arg(QString::fromUtf8(OGR_G_GetGeometryName(g)));
        return false;
    }
    double x = OGR_G_GetX(g, 0), y = OGR_G_GetY(g, 0);
    hasZ = OGR_G_GetCoordinateDimension(g) == 3;
    z = hasZ ? OGR_G_GetZ(g, 0) : 0.0;
    if (ct && !OCTTransform(ct, 1, &x, &y, &z)) {
        problem = QStringLiteral("cannot be transformed to WGS84");
        return false;
    }
    lon = x;
    lat = y;
    return true;
}

bool numberField(OGRFeatureH feature, int index, double &out)
{
    if (index < 0 || !OGR_F_IsFieldSetAndNotNull(feature, index))
        return false;
    out = OGR_F_GetFieldAsDouble(feature, index);
    return std::isfinite(out);
}

constexpr std::initializer_list<const char *> kAltFields
    = { "ele", "alt", "altitude", "height", "elevation" };

} // namespace

void GdalReader::ensureRegistered() { ensureGdalRegistered(); }

Expected<Track> GdalReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    QuietGdalErrors quiet;
    if (ProgressReporter::isCancelled(options.progress))
        return cancelledError(path);
    auto opened = openLayer(path, options, false);
    if (!opened)
        return opened.error();
    OGRLayerH layer = opened->layer;
    const std::vector<FieldInfo> fields = layerFields(layer);

    auto timeField = findField(fields, options, "time", { "time", "timestamp", "datetime", "t" });
    if (!timeField)
        return makeError(timeField.error().message, path);
    int timeIndex = *timeField;
    for (size_t i = 0; i < fields.size() && timeIndex < 0; ++i)
        if (fields[i].type == OFTDateTime)
            timeIndex = int(i);
    if (timeIndex < 0)
        return makeError(
            QStringLiteral("no time field (expected time, timestamp, datetime or a DateTime field; "
                           "or map role \"time\"); the layer has: %1")
                .arg(fieldList(fields)),
            path);
    auto altField = findField(fields, options, "alt", kAltFields);
    auto sigmaField = findField(fields, options, "sigma", { "sigma_m", "cep_m", "sigma", "cep" });
    if (!altField || !sigmaField)
        return makeError((!altField ? altField.error() : sigmaField.error()).message, path);
    const int altIndex = *altField;
    const int sigmaIndex = *sigmaField;
    if (const auto problem = sameFieldProblem(
            fields, options, { { "time", timeIndex }, { "alt", altIndex }, { "sigma", sigmaIndex } }))
        return makeError(*problem, path);
    double altScale = 1.0;
    if (altIndex >= 0) {
        QString unit;
        ColumnMatcher::normalize(fields[size_t(altIndex)].name, &unit);
        if (unit == QLatin1String("feet") || unit == QLatin1String("ft"))
            altScale = 0.3048;
    }
    // A CEP field holds the circular error probable: its σ is CEP / √(2 ln 2) (as for CSV columns).
    double sigmaScale = 1.0;
    if (sigmaIndex >= 0) {
        const QString name = ColumnMatcher::normalize(fields[size_t(sigmaIndex)].name);
        if (name == QLatin1String("cep") || name == QLatin1String("cep_m"))
            sigmaScale = 1.0 / kCepPerSigma;
    }

    auto parserOr = makeTimeParser(options, path);
    if (!parserOr)
        return parserOr.error();
    TimeParser parser = std::move(parserOr).value();
    const OGRFieldType timeType = fields[size_t(timeIndex)].type;
    const bool ogrDateTime = timeType == OFTDateTime || timeType == OFTDate;
    const QString timeName = fields[size_t(timeIndex)].name;
    if (!ogrDateTime) {
        // Detect the text format from the first values.
        std::vector<std::string> texts;
        OGR_L_ResetReading(layer);
        while (texts.size() < 20) {
            FeaturePtr f(OGR_L_GetNextFeature(layer));
            if (!f)
                break;
            if (OGR_F_IsFieldSetAndNotNull(f.get(), timeIndex))
                texts.emplace_back(OGR_F_GetFieldAsString(f.get(), timeIndex));
        }
        std::vector<std::string_view> samples(texts.begin(), texts.end());
        if (Status s = parser.resolve(samples); !s)
            return makeError(
                QStringLiteral("time field \"%1\": %2 (first value \"%3\")")
                    .arg(timeName, s.error().message,
                        texts.empty() ? QString() : excerpt(QString::fromStdString(texts.front()))),
                path);
    }

    FixCollector collector(path, options.maxBadRowFraction, report);
    ReadReport &rep = collector.report();
    rep.preset = opened->gpx ? QStringLiteral("gpx") : QStringLiteral("ogr");
    rep.timeFormat = ogrDateTime ? QStringLiteral("ogr datetime") : TimeParser::formatName(parser.format());
    Q_UNUSED(role);
    const GIntBig count = opened->featureCount;
    // The count is the file's own claim (a GeoPackage stores it): never reserve more features than
    // the file's bytes can hold (no format stores a timed point in under 16 bytes).
    if (count > 0)
        collector.reserve(size_t(std::min<qint64>(count, QFileInfo(path).size() / 16)));

    OGR_L_ResetReading(layer);
    qint64 featureNumber = 0;
    DayRollover rollover; // times of day that pass midnight (TimeParser::parseInSequence)
    for (;;) {
        FeaturePtr feature(OGR_L_GetNextFeature(layer));
        if (!feature)
            break;
        ++featureNumber;
        if (!continueReading(options.progress, featureNumber, count))
            return cancelledError(path);
        collector.countRow();
        const QString where = QStringLiteral("feature %1").arg(featureNumber);
        GeoFix fix;
        fix.sourceLine = featureNumber;
        double z = 0;
        bool hasZ = false;
        QString problem;
        if (!pointOf(feature.get(), opened->toWgs84.get(), fix.lat, fix.lon, z, hasZ, problem)) {
            collector.skipRow(0, QStringLiteral("bad geometry"), where + QStringLiteral(": ") + problem);
            continue;
        }
        if (!std::isfinite(fix.lat) || !std::isfinite(fix.lon)) {
            collector.skipRow(
                0, QStringLiteral("bad number"), where + QStringLiteral(": coordinates are not numbers"));
            continue;
        }
        if (!(fix.lat >= -90.0 && fix.lat <= 90.0) || !(fix.lon >= -180.0 && fix.lon <= 180.0)) {
            collector.skipRow(0,
                fix.lat < -90.0 || fix.lat > 90.0 ? QStringLiteral("latitude out of range")
                                                  : QStringLiteral("longitude out of range"),
                where + QStringLiteral(": %1, %2").arg(fix.lat).arg(fix.lon));
            continue;
        }
        bool timeOk = false;
        if (OGR_F_IsFieldSetAndNotNull(feature.get(), timeIndex)) {
            if (ogrDateTime) {
                int y = 0, mo = 0, d = 0, h = 0, mi = 0, tz = 0;
                float sec = 0;
                if (OGR_F_GetFieldAsDateTimeEx(feature.get(), timeIndex, &y, &mo, &d, &h, &mi, &sec, &tz)
                    && mo >= 1 && d >= 1) {
                    const qint64 ms = std::llround(double(sec) * 1000.0);
                    TimeParser::CivilTime civil;
                    civil.localSeconds = TimeParser::daysFromCivil(y, unsigned(mo), unsigned(d)) * 86400
                        + h * 3600 + mi * 60 + ms / 1000;
                    civil.nanos = qint32((ms % 1000) * kNsPerMs);
                    civil.hasZone = tz >= 2; // 0 unknown, 1 local time, 100 = UTC, 100 ± n = n·15 min
                    civil.zoneOffsetS = (tz - 100) * 15 * 60;
                    if (!parser.toUtc(civil, fix.t)) {
                        // As the CSV and KML readers: a local time the clocks skip is no time.
                        collector.skipRow(0, QStringLiteral("local time in a daylight-saving gap"),
                            where
                                + QStringLiteral(": %1 \"%2\" does not exist in %3 (the clocks skip it)")
                                      .arg(timeName,
                                          excerpt(QString::fromUtf8(
                                              OGR_F_GetFieldAsString(feature.get(), timeIndex))),
                                          oneLine(effectiveTimezone(options), 60)));
                        continue;
                    }
                    timeOk = true;
                }
            } else {
                const int day = parser.sequenceDay();
                timeOk = parser.parseInSequence(OGR_F_GetFieldAsString(feature.get(), timeIndex), fix.t);
                if (parser.sequenceDay() > day && rollover.at == 0)
                    rollover = { featureNumber, parser.sequenceDay() };
            }
        }
        if (!timeOk) {
            collector.skipRow(0, QStringLiteral("bad time"),
                where
                    + QStringLiteral(": %1 \"%2\" is not a time")
                          .arg(timeName,
                              excerpt(QString::fromUtf8(OGR_F_GetFieldAsString(feature.get(), timeIndex)))));
            continue;
        }
        if (!collector.checkTime(0, fix.t, where))
            continue;
        double alt = 0;
        if (numberField(feature.get(), altIndex, alt))
            fix.alt = alt * altScale;
        else if (hasZ)
            fix.alt = z;
        double sigma = 0;
        if (numberField(feature.get(), sigmaIndex, sigma)) {
            fix.sigma = sigma * sigmaScale;
            if (!collector.checkSigma(0, sigma, where))
                continue;
        }
        collector.add(fix);
    }
    if (featureNumber == 0)
        return makeError(
            QStringLiteral("the layer \"%1\" has no features").arg(QString::fromUtf8(OGR_L_GetName(layer))),
            path);
    if (options.progress)
        options.progress->finish();
    rollover.note(collector, options.date, QStringLiteral("feature %1").arg(rollover.at));
    return collector.finishTrack();
}

Expected<std::vector<Sensor>> GdalReader::readSensors(
    const QString &path, const ReadOptions &options, ReadReport *report)
{
    QuietGdalErrors quiet;
    if (ProgressReporter::isCancelled(options.progress))
        return cancelledError(path);
    auto opened = openLayer(path, options, true);
    if (!opened)
        return opened.error();
    OGRLayerH layer = opened->layer;
    const std::vector<FieldInfo> fields = layerFields(layer);
    auto nameField
        = findField(fields, options, "name", { "name", "id", "sensor", "sensor_name", "sensor_id" });
    auto altField = findField(fields, options, "alt", kAltFields);
    if (!nameField || !altField)
        return makeError((!nameField ? nameField.error() : altField.error()).message, path);
    if (const auto problem
        = sameFieldProblem(fields, options, { { "name", *nameField }, { "alt", *altField } }))
        return makeError(*problem, path);
    FixCollector collector(path, options.maxBadRowFraction, report);
    collector.report().preset = QStringLiteral("sensors");
    std::vector<Sensor> sensors;
    OGR_L_ResetReading(layer);
    qint64 featureNumber = 0;
    for (;;) {
        FeaturePtr feature(OGR_L_GetNextFeature(layer));
        if (!feature)
            break;
        ++featureNumber;
        if (!continueReading(options.progress, featureNumber, opened->featureCount))
            return cancelledError(path);
        collector.countRow();
        const QString where = QStringLiteral("feature %1").arg(featureNumber);
        Sensor sensor;
        double z = 0;
        bool hasZ = false;
        QString problem;
        if (!pointOf(feature.get(), opened->toWgs84.get(), sensor.lat, sensor.lon, z, hasZ, problem)) {
            collector.skipRow(0, QStringLiteral("bad geometry"), where + QStringLiteral(": ") + problem);
            continue;
        }
        if (!(sensor.lat >= -90.0 && sensor.lat <= 90.0) || !(sensor.lon >= -180.0 && sensor.lon <= 180.0)) {
            collector.skipRow(0, QStringLiteral("position out of range"),
                where + QStringLiteral(": %1, %2").arg(sensor.lat).arg(sensor.lon));
            continue;
        }
        double alt = 0;
        if (numberField(feature.get(), *altField, alt))
            sensor.alt = alt;
        else if (hasZ)
            sensor.alt = z;
        if (*nameField >= 0 && OGR_F_IsFieldSetAndNotNull(feature.get(), *nameField))
            sensor.name = QString::fromUtf8(OGR_F_GetFieldAsString(feature.get(), *nameField)).trimmed();
        if (sensor.name.isEmpty())
            sensor.name = QStringLiteral("S%1").arg(sensors.size() + 1);
        sensors.push_back(sensor);
    }
    if (Status s = collector.checkRows(qint64(sensors.size())); !s)
        return s.error();
    collector.report().rowsKept = qint64(sensors.size());
    if (options.progress)
        options.progress->finish();
    return sensors;
}

} // namespace skytrace
