#include "io/gdalreader.h"

#include "data/timeparser.h"
#include "io/columnmatcher.h"
#include "io/inputfile.h"
#include "io/readerregistry.h"
#include "io/trackassembler.h"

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

// The fields of a track layer: its time, altitude and σ, and their units.
struct TrackFields
{
    int time = -1;
    int alt = -1; // -1 = none
    int sigma = -1;
    QString timeName;
    bool ogrDateTime = false; // an OGR Date/DateTime field, else text through TimeParser
    double altScale = 1.0; // to metres
    double sigmaScale = 1.0; // to a σ in metres (a CEP field: 1 / kCepPerSigma)
};

// The fields of the roles time (mapped, or by name, else the first DateTime field), alt and sigma;
// the Error names no file.
Expected<TrackFields> trackFields(const std::vector<FieldInfo> &fields, const ReadOptions &options)
{
    auto timeField = findField(fields, options, "time", { "time", "timestamp", "datetime", "t" });
    if (!timeField)
        return timeField.error();
    TrackFields out;
    out.time = *timeField;
    for (size_t i = 0; i < fields.size() && out.time < 0; ++i)
        if (fields[i].type == OFTDateTime)
            out.time = int(i);
    if (out.time < 0)
        return makeError(QStringLiteral("no time field (expected time, timestamp, datetime or a DateTime "
                                        "field; or map role \"time\"); the layer has: %1")
                             .arg(fieldList(fields)));
    auto altField = findField(fields, options, "alt", kAltFields);
    auto sigmaField = findField(fields, options, "sigma", { "sigma_m", "cep_m", "sigma", "cep" });
    if (!altField || !sigmaField)
        return !altField ? altField.error() : sigmaField.error();
    out.alt = *altField;
    out.sigma = *sigmaField;
    if (const auto problem = sameFieldProblem(
            fields, options, { { "time", out.time }, { "alt", out.alt }, { "sigma", out.sigma } }))
        return makeError(*problem);
    const FieldInfo &time = fields[size_t(out.time)];
    out.timeName = time.name;
    out.ogrDateTime = time.type == OFTDateTime || time.type == OFTDate;
    QString unit;
    if (out.alt >= 0) {
        ColumnMatcher::normalize(fields[size_t(out.alt)].name, &unit);
        out.altScale = metresPerUnit(unit);
    }
    if (out.sigma >= 0) {
        const QString name = ColumnMatcher::normalize(fields[size_t(out.sigma)].name, &unit);
        out.sigmaScale = sigmaPerValue(name, unit);
    }
    return out;
}

// A text time field: its format detected from the first values.
Status resolveTextTimes(OGRLayerH layer, const TrackFields &fields, TrackAssembler &assembler)
{
    std::vector<std::string> texts;
    OGR_L_ResetReading(layer);
    while (texts.size() < 20) {
        FeaturePtr f(OGR_L_GetNextFeature(layer));
        if (!f)
            break;
        if (OGR_F_IsFieldSetAndNotNull(f.get(), fields.time))
            texts.emplace_back(OGR_F_GetFieldAsString(f.get(), fields.time));
    }
    const std::vector<std::string_view> samples(texts.begin(), texts.end());
    return assembler.resolveTimeFormat(samples, QStringLiteral("time field \"%1\"").arg(fields.timeName));
}

// The fields of the track layer, the time set up and the report's preset and format.
Expected<TrackFields> setUpTrack(
    const OpenedLayer &opened, const ReadOptions &options, TrackAssembler &assembler)
{
    auto fields = trackFields(layerFields(opened.layer), options);
    if (!fields) {
        Error e = fields.error();
        e.file = assembler.path();
        return e;
    }
    if (Status s = assembler.setUpTime(fields->timeName); !s)
        return s.error();
    if (fields->ogrDateTime)
        assembler.setTimeFormatName(QStringLiteral("ogr datetime"));
    else if (Status s = resolveTextTimes(opened.layer, *fields, assembler); !s)
        return s.error();
    assembler.report().preset = opened.gpx ? QStringLiteral("gpx") : QStringLiteral("ogr");
    // The count is the file's own claim (a GeoPackage stores it): never reserve more features than
    // the file's bytes can hold (no format stores a timed point in under 16 bytes).
    if (opened.featureCount > 0)
        assembler.reserve(
            size_t(std::min<qint64>(opened.featureCount, QFileInfo(assembler.path()).size() / 16)));
    return fields;
}

// The time of a feature: an OGR DateTime (with milliseconds and zone flag) as a civil time, a text
// field's value as text.
RowTime featureTime(OGRFeatureH feature, const TrackFields &fields)
{
    RowTime time;
    if (!OGR_F_IsFieldSetAndNotNull(feature, fields.time))
        return time;
    time.text = OGR_F_GetFieldAsString(feature, fields.time);
    if (!fields.ogrDateTime)
        return RowTime::fromText(time.text);
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, tz = 0;
    float sec = 0;
    if (!OGR_F_GetFieldAsDateTimeEx(feature, fields.time, &y, &mo, &d, &h, &mi, &sec, &tz) || mo < 1 || d < 1)
        return time;
    const qint64 ms = std::llround(double(sec) * 1000.0);
    TimeParser::CivilTime civil;
    civil.localSeconds
        = TimeParser::daysFromCivil(y, unsigned(mo), unsigned(d)) * 86400 + h * 3600 + mi * 60 + ms / 1000;
    civil.nanos = qint32((ms % 1000) * kNsPerMs);
    civil.hasZone = tz >= 2; // 0 unknown, 1 local time, 100 = UTC, 100 ± n = n·15 min
    civil.zoneOffsetS = (tz - 100) * 15 * 60;
    return RowTime::fromCivil(civil, time.text);
}

// The OGR adapter: a feature as a row (false, and skipped, when it is not a usable point). The
// altitude is the alt field's, else the geometry's Z; altitude and σ in metres.
bool featureRow(TrackAssembler &assembler, OGRFeatureH feature, OGRCoordinateTransformationH toWgs84,
    const TrackFields &fields, SourceRow &row)
{
    double z = 0;
    bool hasZ = false;
    QString problem;
    if (!pointOf(feature, toWgs84, row.lat, row.lon, z, hasZ, problem)) {
        assembler.skip(row.place, RowProblem::BadGeometry, { .value = problem });
        return false;
    }
    row.time = featureTime(feature, fields);
    double value = 0;
    if (numberField(feature, fields.alt, value))
        row.alt = value * fields.altScale;
    else if (hasZ)
        row.alt = z;
    if (numberField(feature, fields.sigma, value))
        row.sigma = value * fields.sigmaScale;
    return true;
}

// The name and altitude fields of a sensor layer (-1 = none); the Error names no file.
struct SensorFields
{
    int name = -1;
    int alt = -1;
};

Expected<SensorFields> sensorFields(const std::vector<FieldInfo> &fields, const ReadOptions &options)
{
    auto nameField
        = findField(fields, options, "name", { "name", "id", "sensor", "sensor_name", "sensor_id" });
    auto altField = findField(fields, options, "alt", kAltFields);
    if (!nameField || !altField)
        return !nameField ? nameField.error() : altField.error();
    if (const auto problem
        = sameFieldProblem(fields, options, { { "name", *nameField }, { "alt", *altField } }))
        return makeError(*problem);
    return SensorFields { *nameField, *altField };
}

// A feature as a sensor (its name empty when it has none); false, and skipped, when it is not a
// usable point.
bool featureSensor(TrackAssembler &assembler, OGRFeatureH feature, OGRCoordinateTransformationH toWgs84,
    const SensorFields &fields, const RowPlace &place, Sensor &sensor)
{
    double z = 0;
    bool hasZ = false;
    QString problem;
    if (!pointOf(feature, toWgs84, sensor.lat, sensor.lon, z, hasZ, problem)) {
        assembler.skip(place, RowProblem::BadGeometry, { .value = problem });
        return false;
    }
    if (!assembler.position(place, sensor.lat, sensor.lon))
        return false;
    double alt = 0;
    if (numberField(feature, fields.alt, alt))
        sensor.alt = alt;
    else if (hasZ)
        sensor.alt = z;
    if (fields.name >= 0 && OGR_F_IsFieldSetAndNotNull(feature, fields.name))
        sensor.name = QString::fromUtf8(OGR_F_GetFieldAsString(feature, fields.name)).trimmed();
    return true;
}

} // namespace

void GdalReader::ensureRegistered() { ensureGdalRegistered(); }

Expected<Track> GdalReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    QuietGdalErrors quiet;
    if (ProgressReporter::isCancelled(options.progress))
        return cancelledError(path);
    auto opened = openLayer(path, options, false);
    if (!opened)
        return opened.error();
    TrackAssembler assembler(path, options, report);
    auto fields = setUpTrack(*opened, options, assembler);
    if (!fields)
        return fields.error();
    OGRLayerH layer = opened->layer;
    OGR_L_ResetReading(layer);
    qint64 featureNumber = 0;
    while (FeaturePtr feature = FeaturePtr(OGR_L_GetNextFeature(layer))) {
        ++featureNumber;
        if (!assembler.continueReading(featureNumber, opened->featureCount))
            return cancelledError(path);
        assembler.countRow();
        SourceRow row;
        row.place = RowPlace::feature(featureNumber);
        if (featureRow(assembler, feature.get(), opened->toWgs84.get(), *fields, row))
            assembler.add(row);
    }
    if (featureNumber == 0)
        return makeError(
            QStringLiteral("the layer \"%1\" has no features").arg(QString::fromUtf8(OGR_L_GetName(layer))),
            path);
    return assembler.finishTrack();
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
    const auto fields = sensorFields(layerFields(layer), options);
    if (!fields)
        return makeError(fields.error().message, path);
    TrackAssembler assembler(path, options, report);
    assembler.report().preset = QStringLiteral("sensors");
    std::vector<Sensor> sensors;
    OGR_L_ResetReading(layer);
    qint64 featureNumber = 0;
    while (FeaturePtr feature = FeaturePtr(OGR_L_GetNextFeature(layer))) {
        ++featureNumber;
        if (!assembler.continueReading(featureNumber, opened->featureCount))
            return cancelledError(path);
        assembler.countRow();
        Sensor sensor;
        if (!featureSensor(assembler, feature.get(), opened->toWgs84.get(), *fields,
                RowPlace::feature(featureNumber), sensor))
            continue;
        if (sensor.name.isEmpty())
            sensor.name = QStringLiteral("S%1").arg(sensors.size() + 1);
        sensors.push_back(sensor);
    }
    if (Status s = assembler.checkRows(qint64(sensors.size())); !s)
        return s.error();
    assembler.report().rowsKept = qint64(sensors.size());
    if (options.progress)
        options.progress->finish();
    return sensors;
}

} // namespace skytrace
