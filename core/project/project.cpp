#include "project/project.h"

#include "data/timeparser.h"
#include "export/atomicwrite.h"
#include "tracking/modelregistry.h"
#include "util/oneline.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

QString segmentModelName(SegmentModel model)
{
    if (const auto m = model.motion())
        return motionModelName(*m);
    return QStringLiteral("excluded");
}

std::optional<SegmentModel> parseSegmentModel(const QString &text)
{
    if (text.trimmed().compare(QLatin1String("excluded"), Qt::CaseInsensitive) == 0)
        return SegmentModel::Excluded;
    if (const auto m = parseMotionModel(text))
        return SegmentModel(*m);
    return std::nullopt;
}

QString Project::displayName() const
{
    if (filePath.isEmpty())
        return QStringLiteral("Untitled");
    QString name = QFileInfo(filePath).fileName();
    for (const auto suffix : { QLatin1String(".skytrace.json"), QLatin1String(".json") }) {
        if (name.endsWith(suffix, Qt::CaseInsensitive)) {
            name.chop(suffix.size());
            break;
        }
    }
    return name;
}

std::optional<QString> Project::validateSegments() const
{
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment &s = segments[i];
        const QString who = QStringLiteral("segments[%1] \"%2\"").arg(i).arg(excerpt(s.name));
        if (!std::isfinite(s.startS) || !std::isfinite(s.endS))
            return QStringLiteral("%1: start_s and end_s must be finite numbers").arg(who);
        if (s.endS < s.startS)
            return QStringLiteral("%1: end_s %2 is before start_s %3").arg(who).arg(s.endS).arg(s.startS);
        if (i > 0 && s.startS <= segments[i - 1].endS)
            return QStringLiteral(
                "%1 (%2–%3 s) overlaps segments[%4] \"%5\" (%6–%7 s); segments must be sorted and "
                "must not overlap")
                .arg(who)
                .arg(s.startS)
                .arg(s.endS)
                .arg(i - 1)
                .arg(excerpt(segments[i - 1].name))
                .arg(segments[i - 1].startS)
                .arg(segments[i - 1].endS);
        // Bounded as well as positive: a q or r of 1e308 overflows the covariances to inf and the
        // filter's output to NaN.
        const auto inRange = [](double v) { return v > 0.0 && v <= kMaxNoiseValue; };
        if (s.q
            && (!inRange(s.q->qx) || !inRange(s.q->qy) || (thirdParameter(s.model) && !inRange(s.q->third))))
            return QStringLiteral("%1: q values must be positive numbers of at most %2")
                .arg(who, QString::number(kMaxNoiseValue));
        if (s.r && (!inRange(s.r->rx) || !inRange(s.r->ry)))
            return QStringLiteral("%1: r values must be positive numbers of at most %2")
                .arg(who, QString::number(kMaxNoiseValue));
    }
    return std::nullopt;
}

namespace {

// Reading helpers: every failure names the key path so the user can find it in the file.
class Reader
{
public:
    explicit Reader(QString file)
        : m_file(std::move(file))
    { }
    const std::optional<Error> &error() const { return m_error; }
    void fail(const QString &message)
    {
        if (!m_error)
            m_error = makeError(message, m_file);
    }

    double number(const QJsonObject &o, const QString &key, const QString &path, double fallback)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull())
            return fallback;
        if (!v.isDouble()) {
            fail(QStringLiteral("\"%1.%2\" must be a number").arg(path, key));
            return fallback;
        }
        return v.toDouble();
    }
    // A number within [lo, hi] (NaN and ±inf are never within); else a failure naming the key.
    double bounded(const QJsonObject &o, const QString &key, const QString &path, double fallback, double lo,
        double hi, const QString &what)
    {
        const double v = number(o, key, path, fallback);
        if (!(v >= lo && v <= hi))
            fail(QStringLiteral("\"%1.%2\" must be %3, got %4").arg(path, key, what, QString::number(v)));
        return v;
    }
    // An integer within [lo, hi]: never casts a fraction or a huge value to int (undefined behaviour).
    int integer(const QJsonObject &o, const QString &key, const QString &path, int fallback, int lo, int hi)
    {
        const double v = number(o, key, path, fallback);
        if (!(v >= lo && v <= hi && v == std::floor(v))) {
            fail(QStringLiteral("\"%1.%2\" must be a whole number from %3 to %4, got %5")
                     .arg(path, key)
                     .arg(lo)
                     .arg(hi)
                     .arg(QString::number(v)));
            return fallback;
        }
        return int(v);
    }
    QString string(const QJsonObject &o, const QString &key, const QString &path, const QString &fallback)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull())
            return fallback;
        if (!v.isString()) {
            fail(QStringLiteral("\"%1.%2\" must be a string").arg(path, key));
            return fallback;
        }
        return v.toString();
    }
    bool boolean(const QJsonObject &o, const QString &key, const QString &path, bool fallback)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull())
            return fallback;
        if (!v.isBool()) {
            fail(QStringLiteral("\"%1.%2\" must be true or false").arg(path, key));
            return fallback;
        }
        return v.toBool();
    }
    QJsonObject object(const QJsonObject &o, const QString &key, const QString &path)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() || v.isNull())
            return {};
        if (!v.isObject()) {
            fail(QStringLiteral("\"%1%2\" must be an object")
                     .arg(path.isEmpty() ? QString() : path + QLatin1Char('.'), key));
            return {};
        }
        return v.toObject();
    }

private:
    QString m_file;
    std::optional<Error> m_error;
};

QJsonObject withoutKeys(QJsonObject o, std::initializer_list<const char *> keys)
{
    for (const char *k : keys)
        o.remove(QLatin1String(k));
    return o;
}

QString resolve(const QDir &base, const QString &path)
{
    if (path.isEmpty() || path.contains(QChar(0))) // refused by the caller
        return {};
    // Qt reads a path that starts with ':' as one of the program's own resources (and as absolute):
    // in a project it is a file name like any other, relative to the project's folder (found by the
    // fuzzer: ":truth.csv" became "/:truth.csv" after Save As to another folder).
    if (path.startsWith(QLatin1Char(':')))
        return QDir::cleanPath(base.absolutePath() + QLatin1Char('/') + path);
    return QDir::cleanPath(base.absoluteFilePath(path));
}

InputSpec readInput(Reader &r, const QJsonObject &root, const QString &key, const QDir &base, bool required)
{
    InputSpec in;
    const QJsonValue v = root.value(key);
    if (v.isUndefined() || v.isNull()) {
        if (required)
            r.fail(QStringLiteral("the project has no \"%1\" input").arg(key));
        return in;
    }
    QJsonObject o;
    if (v.isString())
        o.insert(QStringLiteral("path"), v);
    else if (v.isObject())
        o = v.toObject();
    else {
        r.fail(QStringLiteral("\"%1\" must be an object with a \"path\"").arg(key));
        return in;
    }
    const QString rel = r.string(o, QStringLiteral("path"), key, {});
    if (rel.isEmpty() && required)
        r.fail(QStringLiteral("\"%1.path\" is missing").arg(key));
    if (rel.contains(QChar(0))) // no file system path has one; Qt would warn on stderr about it
        r.fail(QStringLiteral("\"%1.path\" contains a NUL character").arg(key));
    in.path = resolve(base, rel);
    in.format = r.string(o, QStringLiteral("format"), key, in.format);
    in.timeFormat = r.string(o, QStringLiteral("time_format"), key, in.timeFormat);
    in.timezone = r.string(o, QStringLiteral("timezone"), key, in.timezone);
    const QString date = r.string(o, QStringLiteral("date"), key, {});
    if (!date.isEmpty()) {
        in.date = QDate::fromString(date, Qt::ISODate);
        if (!in.date.isValid())
            r.fail(
                QStringLiteral("\"%1.date\" must be a date YYYY-MM-DD, got \"%2\"").arg(key, excerpt(date)));
    }
    in.maxBadRows = r.number(o, QStringLiteral("max_bad_rows"), key, in.maxBadRows);
    if (!(in.maxBadRows >= 0.0 && in.maxBadRows <= 1.0))
        r.fail(QStringLiteral("\"%1.max_bad_rows\" must be a fraction between 0 and 1").arg(key));
    // The time settings are project values: an unknown zone or format is the project's error, named
    // by its key (the readers used to report it against the data file).
    const auto timeFormat = TimeParser::formatFromName(in.timeFormat);
    if (!timeFormat)
        r.fail(QStringLiteral("\"%1.time_format\" must be one of %2, got \"%3\"")
                   .arg(key, TimeParser::formatNames(), excerpt(in.timeFormat)));
    TimeParser::Settings zoneOnly;
    zoneOnly.timezone = in.timezone;
    if (const auto parser = TimeParser::create(zoneOnly); !parser)
        r.fail(QStringLiteral("\"%1.timezone\": %2").arg(key, parser.error().message));
    if (timeFormat == TimeFormat::Hms && !in.date.isValid())
        r.fail(QStringLiteral("\"%1.date\" is needed when \"%1.time_format\" is \"hms\"").arg(key));
    const QJsonObject columns = r.object(o, QStringLiteral("columns"), key);
    for (auto it = columns.begin(); it != columns.end(); ++it) {
        if (!it.value().isString())
            r.fail(QStringLiteral("\"%1.columns.%2\" must be a column name").arg(key, it.key()));
        else
            in.columns.insert(it.key(), it.value().toString());
    }
    in.extra
        = withoutKeys(o, { "path", "format", "time_format", "timezone", "date", "max_bad_rows", "columns" });
    return in;
}

QJsonObject writeInput(const InputSpec &in, const QDir &base)
{
    QJsonObject o = in.extra;
    o.insert(QStringLiteral("path"), in.path.isEmpty() ? QString() : base.relativeFilePath(in.path));
    o.insert(QStringLiteral("format"), in.format);
    o.insert(QStringLiteral("time_format"), in.timeFormat);
    o.insert(QStringLiteral("timezone"), in.timezone);
    if (in.date.isValid())
        o.insert(QStringLiteral("date"), in.date.toString(Qt::ISODate));
    if (in.maxBadRows != 0.05)
        o.insert(QStringLiteral("max_bad_rows"), in.maxBadRows);
    QJsonObject columns;
    for (auto it = in.columns.begin(); it != in.columns.end(); ++it)
        columns.insert(it.key(), it.value());
    o.insert(QStringLiteral("columns"), columns);
    return o;
}

int lineOfOffset(const QByteArray &data, int offset)
{
    return 1 + int(std::count(data.begin(), data.begin() + std::clamp(offset, 0, int(data.size())), '\n'));
}

} // namespace

Expected<Project> parseProject(const QByteArray &json, const QString &path)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return makeError(QStringLiteral("not valid JSON: %1").arg(parseError.errorString()), path,
            lineOfOffset(json, parseError.offset));
    if (!doc.isObject())
        return makeError(QStringLiteral("a project file must hold a JSON object"), path, 1);
    const QJsonObject root = doc.object();
    const QJsonValue version = root.value(QStringLiteral("skytrace"));
    if (version.isUndefined())
        return makeError(
            QStringLiteral("not a Skytrace project: the \"skytrace\" version key is missing"), path);
    if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toDouble() < 1)
        return makeError(QStringLiteral("\"skytrace\" must be the integer file version, e.g. 1"), path);
    // Compared as a double: toInt() of 1e10 is 0, which would have been accepted as an old version.
    if (version.toDouble() > Project::kVersion)
        return makeError(
            QStringLiteral("project file version %1 is newer than this Skytrace reads (version %2); "
                           "update Skytrace to open it")
                .arg(QString::number(version.toDouble(), 'g', 17))
                .arg(Project::kVersion),
            path);

    Reader r(path);
    const QDir base = QFileInfo(path).absoluteDir();
    Project p;
    p.filePath = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    p.truth = readInput(r, root, QStringLiteral("truth"), base, true);
    // Optional: a truth-only experiment (a flight without RF data yet) has no "estimates".
    p.estimates = readInput(r, root, QStringLiteral("estimates"), base, false);

    const QJsonValue sensors = root.value(QStringLiteral("sensors"));
    if (sensors.isArray()) {
        p.sensorsInline = true;
        const QJsonArray arr = sensors.toArray();
        for (int i = 0; i < arr.size(); ++i) {
            const QJsonObject s = arr.at(i).toObject();
            const QString where = QStringLiteral("sensors[%1]").arg(i);
            Sensor sensor;
            sensor.name = r.string(s, QStringLiteral("name"), where, QStringLiteral("S%1").arg(i + 1));
            sensor.lat = r.number(s, QStringLiteral("lat"), where, kNaN);
            sensor.lon = r.number(s, QStringLiteral("lon"), where, kNaN);
            sensor.alt = r.number(s, QStringLiteral("alt"), where, kNaN);
            if (!std::isnan(sensor.alt) && !(std::abs(sensor.alt) <= kMaxAltitudeM))
                r.fail(QStringLiteral("\"%1.alt\" must be a height within ±%2 m, got %3")
                           .arg(where, QString::number(kMaxAltitudeM), QString::number(sensor.alt)));
            if (!(std::abs(sensor.lat) <= 90.0) || !(std::abs(sensor.lon) <= 180.0))
                r.fail(QStringLiteral("\"%1\" needs \"lat\" in [-90, 90] and \"lon\" in [-180, 180]")
                           .arg(where));
            p.inlineSensors.push_back(sensor);
        }
    } else {
        p.sensorsFile = readInput(r, root, QStringLiteral("sensors"), base, false);
    }

    const QJsonObject frame = r.object(root, QStringLiteral("frame"), {});
    const QString type
        = r.string(frame, QStringLiteral("type"), QStringLiteral("frame"), QStringLiteral("enu")).toLower();
    if (type == QLatin1String("enu"))
        p.frame.spec.kind = FrameSpec::Kind::Enu;
    else if (type == QLatin1String("utm"))
        p.frame.spec.kind = FrameSpec::Kind::Utm;
    else if (type == QLatin1String("crs"))
        p.frame.spec.kind = FrameSpec::Kind::Crs;
    else
        r.fail(QStringLiteral("\"frame.type\" must be \"enu\", \"utm\" or \"crs\", got \"%1\"")
                   .arg(excerpt(type)));
    p.frame.spec.utmZone = r.integer(frame, QStringLiteral("zone"), QStringLiteral("frame"), 0, 0, 60);
    p.frame.spec.utmNorth
        = r.string(frame, QStringLiteral("hemisphere"), QStringLiteral("frame"), QStringLiteral("N"))
              .toUpper()
        != QLatin1String("S");
    p.frame.spec.crs = r.string(frame, QStringLiteral("crs"), QStringLiteral("frame"), {});
    if (p.frame.spec.kind == FrameSpec::Kind::Crs && p.frame.spec.crs.isEmpty())
        r.fail(QStringLiteral("\"frame.crs\" is needed when \"frame.type\" is \"crs\""));
    const QJsonValue origin = frame.value(QStringLiteral("origin"));
    if (origin.isObject()) {
        p.frame.origin = FrameOrigin::Explicit;
        p.frame.originLat
            = r.number(origin.toObject(), QStringLiteral("lat"), QStringLiteral("frame.origin"), kNaN);
        p.frame.originLon
            = r.number(origin.toObject(), QStringLiteral("lon"), QStringLiteral("frame.origin"), kNaN);
        if (!(std::abs(p.frame.originLat) <= 90.0) || !(std::abs(p.frame.originLon) <= 180.0))
            r.fail(QStringLiteral("\"frame.origin\" needs \"lat\" in [-90, 90] and \"lon\" in [-180, 180]"));
    } else if (origin.isString() && origin.toString() == QLatin1String("truth")) {
        p.frame.origin = FrameOrigin::Truth;
    } else if (!origin.isUndefined()
        && !(origin.isString() && origin.toString() == QLatin1String("sensors"))) {
        r.fail(QStringLiteral("\"frame.origin\" must be \"sensors\", \"truth\" or {\"lat\", \"lon\"}"));
    }
    p.frame.extra = withoutKeys(frame, { "type", "zone", "hemisphere", "crs", "origin" });

    const QJsonObject alignment = r.object(root, QStringLiteral("alignment"), {});
    const QString mode = r.string(
        alignment, QStringLiteral("mode"), QStringLiteral("alignment"), QStringLiteral("interpolate"));
    if (const auto m = parseAlignmentMode(mode))
        p.alignment.mode = *m;
    else
        r.fail(
            QStringLiteral("\"alignment.mode\" must be \"exact\", \"nearest\" or \"interpolate\", got \"%1\"")
                .arg(excerpt(mode)));
    // Bounded so that times plus the offset, and the tolerances in ns, stay within int64 (timestamp.h):
    // beyond about 31 years these are mistakes, and they used to wrap silently.
    const QString seconds = QStringLiteral("a number of seconds from %1 to %2 (about 31 years)");
    const QString maxS = QString::number(kMaxOffsetSeconds);
    p.alignment.toleranceS = r.bounded(alignment, QStringLiteral("tolerance_s"), QStringLiteral("alignment"),
        0.05, 0.0, kMaxOffsetSeconds, seconds.arg(QStringLiteral("0"), maxS));
    p.alignment.maxGapS = r.bounded(alignment, QStringLiteral("max_gap_s"), QStringLiteral("alignment"), 0.5,
        std::numeric_limits<double>::min(), kMaxOffsetSeconds, seconds.arg(QStringLiteral("above 0"), maxS));
    if (alignment.value(QStringLiteral("offset_s")).isString()) {
        const QString offset = alignment.value(QStringLiteral("offset_s")).toString();
        if (offset.trimmed().toLower() == QLatin1String("auto"))
            p.alignment.offsetAuto = true;
        else
            r.fail(
                QStringLiteral("\"alignment.offset_s\" must be a number of seconds or \"auto\", got \"%1\"")
                    .arg(excerpt(offset)));
    } else {
        p.alignment.offsetS = r.bounded(alignment, QStringLiteral("offset_s"), QStringLiteral("alignment"),
            0.0, -kMaxOffsetSeconds, kMaxOffsetSeconds, seconds.arg(QStringLiteral("-") + maxS, maxS));
    }
    p.alignment.searchS = r.bounded(alignment, QStringLiteral("search_s"), QStringLiteral("alignment"), 5.0,
        0.1, 3600.0, QStringLiteral("a number of seconds from 0.1 to 3600"));

    const QJsonObject cleaning = r.object(root, QStringLiteral("cleaning"), {});
    p.maxErrorM = r.number(cleaning, QStringLiteral("max_error_m"), QStringLiteral("cleaning"), 60.0);
    if (!(p.maxErrorM > 0))
        r.fail(QStringLiteral("\"cleaning.max_error_m\" must be a positive number of metres"));

    const QJsonObject filter = r.object(root, QStringLiteral("filter"), {});
    const QString noise
        = r.string(filter, QStringLiteral("noise"), QStringLiteral("filter"), QStringLiteral("continuous"));
    if (const auto n = parseNoiseConvention(noise))
        p.filter.noise = *n;
    else
        r.fail(QStringLiteral("\"filter.noise\" must be \"continuous\" or \"discrete\", got \"%1\"")
                   .arg(excerpt(noise)));
    const QJsonObject init = r.object(filter, QStringLiteral("init"), QStringLiteral("filter"));
    // Every initial σ is checked whatever the segments' models are (σ_a ≤ 0 used to pass and then
    // skip the CA segments); bounded because a σ of 1e308 squares to inf in the covariance.
    const QString sigma
        = QStringLiteral("a positive number of at most %1").arg(QString::number(kMaxInitSigma));
    const auto initSigma = [&](const char *key, double fallback) {
        const double v = r.bounded(
            init, QLatin1String(key), QStringLiteral("filter.init"), fallback, 0.0, kMaxInitSigma, sigma);
        if (v == 0.0)
            r.fail(QStringLiteral("\"filter.init.%1\" must be %2, got 0").arg(QLatin1String(key), sigma));
        return v;
    };
    p.filter.init.sigmaV = initSigma("sigma_v", 10.0);
    p.filter.init.sigmaA = initSigma("sigma_a", 3.0);
    p.filter.init.sigmaOmega = initSigma("sigma_omega", 0.3);
    const QJsonObject gating = r.object(filter, QStringLiteral("gating"), QStringLiteral("filter"));
    p.filter.gating.enabled
        = r.boolean(gating, QStringLiteral("enabled"), QStringLiteral("filter.gating"), false);
    p.filter.gating.probability
        = r.number(gating, QStringLiteral("probability"), QStringLiteral("filter.gating"), 0.99);
    p.filter.gating.maxConsecutive = r.integer(
        gating, QStringLiteral("max_consecutive"), QStringLiteral("filter.gating"), 3, 0, 1000000);
    p.filter.smoother = r.boolean(filter, QStringLiteral("smoother"), QStringLiteral("filter"), false);
    const QJsonObject adaptive = r.object(filter, QStringLiteral("adaptive_r"), QStringLiteral("filter"));
    p.filter.adaptiveR.enabled
        = r.boolean(adaptive, QStringLiteral("enabled"), QStringLiteral("filter.adaptive_r"), false);
    p.filter.adaptiveR.window = r.integer(adaptive, QStringLiteral("window"),
        QStringLiteral("filter.adaptive_r"), AdaptiveR {}.window, 4, kMaxAdaptiveWindow);
    p.filter.adaptiveR.floorM
        = r.bounded(adaptive, QStringLiteral("floor_m"), QStringLiteral("filter.adaptive_r"),
            AdaptiveR {}.floorM, 1e-3, 1e4, QStringLiteral("a number of metres from 0.001 to 10000"));
    const QJsonObject imm = r.object(filter, QStringLiteral("imm"), QStringLiteral("filter"));
    p.filter.imm.enabled = r.boolean(imm, QStringLiteral("enabled"), QStringLiteral("filter.imm"), false);
    p.filter.imm.pStay = r.number(imm, QStringLiteral("p_stay"), QStringLiteral("filter.imm"), 0.95);
    if (!(p.filter.imm.pStay > 0.0 && p.filter.imm.pStay < 1.0))
        r.fail(QStringLiteral("\"filter.imm.p_stay\" must be in (0, 1), got %1").arg(p.filter.imm.pStay));
    const QJsonObject bounds = r.object(filter, QStringLiteral("bounds"), QStringLiteral("filter"));
    p.filter.divergence.maxSpeedMps
        = r.number(bounds, QStringLiteral("max_speed_mps"), QStringLiteral("filter.bounds"), 40.0);
    p.filter.divergence.maxTurnRateRadps
        = r.number(bounds, QStringLiteral("max_turn_rate_radps"), QStringLiteral("filter.bounds"), 1.5);
    const QJsonObject divergence = r.object(filter, QStringLiteral("divergence"), QStringLiteral("filter"));
    const double nisWindow
        = r.number(divergence, QStringLiteral("nis_window"), QStringLiteral("filter.divergence"), 10);
    p.filter.divergence.nisWindow = nisWindow >= 1 && nisWindow <= kMaxNisWindow ? int(nisWindow) : -1;
    p.filter.divergence.nisProbability
        = r.number(divergence, QStringLiteral("nis_probability"), QStringLiteral("filter.divergence"), 0.999);
    p.filter.divergence.reinitialize
        = r.boolean(divergence, QStringLiteral("reinitialize"), QStringLiteral("filter.divergence"), false);
    if (const auto problem = validate(p.filter.divergence))
        r.fail(QStringLiteral("\"filter\": %1").arg(*problem));
    const QString rDefault = r.string(filter, QStringLiteral("r_default"), QStringLiteral("filter"),
        measurementNoisePresetName(MeasurementNoisePreset::MeanSquare));
    if (const auto preset = parseMeasurementNoisePreset(rDefault))
        p.filter.rDefault = *preset;
    else
        r.fail(QStringLiteral("\"filter.r_default\" must be \"mean-square\" or \"paper-literal\", got \"%1\"")
                   .arg(excerpt(rDefault)));
    p.filter.extra = withoutKeys(filter,
        { "noise", "init", "gating", "smoother", "adaptive_r", "imm", "bounds", "divergence", "r_default" });
    // Every model's checks, so that every init sigma a model uses is checked.
    for (const ModelInfo &m : motionModels()) {
        FilterSettings check;
        check.init = p.filter.init;
        check.gating = p.filter.gating;
        check.model = m.id;
        if (const auto message = validate(check)) {
            r.fail(QStringLiteral("\"filter\": %1").arg(*message));
            break;
        }
    }

    const QJsonValue segments = root.value(QStringLiteral("segments"));
    if (!segments.isUndefined() && !segments.isArray())
        r.fail(QStringLiteral("\"segments\" must be an array"));
    const QJsonArray segArray = segments.toArray();
    for (int i = 0; i < segArray.size(); ++i) {
        const QString where = QStringLiteral("segments[%1]").arg(i);
        if (!segArray.at(i).isObject()) {
            r.fail(QStringLiteral("\"%1\" must be an object").arg(where));
            continue;
        }
        const QJsonObject so = segArray.at(i).toObject();
        Segment s;
        s.name = r.string(so, QStringLiteral("name"), where, QStringLiteral("S%1").arg(i + 1));
        if (!so.contains(QStringLiteral("start_s")) || !so.contains(QStringLiteral("end_s")))
            r.fail(QStringLiteral("\"%1\" needs \"start_s\" and \"end_s\"").arg(where));
        s.startS = r.number(so, QStringLiteral("start_s"), where, 0);
        s.endS = r.number(so, QStringLiteral("end_s"), where, 0);
        const QString model = r.string(so, QStringLiteral("model"), where, QStringLiteral("CV"));
        if (const auto m = parseSegmentModel(model))
            s.model = *m;
        else
            r.fail(QStringLiteral("\"%1.model\" must be %2 or excluded, got \"%3\"")
                       .arg(where, motionModelNames(), excerpt(model)));
        if (so.contains(QStringLiteral("q"))) {
            const QJsonObject q = r.object(so, QStringLiteral("q"), where);
            ProcessNoise pn;
            pn.qx = r.number(q, QStringLiteral("x"), where + QStringLiteral(".q"), kNaN);
            pn.qy = r.number(q, QStringLiteral("y"), where + QStringLiteral(".q"), kNaN);
            if (const ModelParameter *third = thirdParameter(s.model))
                pn.third = r.number(
                    q, QLatin1String(third->key), where + QStringLiteral(".q"), third->defaultValue);
            s.q = pn;
        }
        if (so.contains(QStringLiteral("r"))) {
            const QJsonObject rr = r.object(so, QStringLiteral("r"), where);
            MeasurementNoise mn;
            mn.rx = r.number(rr, QStringLiteral("x"), where + QStringLiteral(".r"), kNaN);
            mn.ry = r.number(rr, QStringLiteral("y"), where + QStringLiteral(".r"), kNaN);
            s.r = mn;
        }
        s.extra = withoutKeys(so, { "name", "start_s", "end_s", "model", "q", "r" });
        p.segments.push_back(s);
    }
    if (!r.error()) {
        if (const auto message = p.validateSegments())
            r.fail(*message);
    }
    const QJsonObject segmentation = r.object(root, QStringLiteral("segmentation"), {});
    const QString segMode = r.string(
        segmentation, QStringLiteral("mode"), QStringLiteral("segmentation"), QStringLiteral("manual"));
    if (segMode == QLatin1String("auto"))
        p.segmentation.automatic = true;
    else if (segMode != QLatin1String("manual"))
        r.fail(QStringLiteral("\"segmentation.mode\" must be \"manual\" or \"auto\", got \"%1\"")
                   .arg(excerpt(segMode)));
    const QString segSource = r.string(
        segmentation, QStringLiteral("source"), QStringLiteral("segmentation"), QStringLiteral("truth"));
    if (segSource == QLatin1String("rf"))
        p.segmentation.source = SegmentationSource::Rf;
    else if (segSource != QLatin1String("truth"))
        r.fail(QStringLiteral("\"segmentation.source\" must be \"truth\" or \"rf\", got \"%1\"")
                   .arg(excerpt(segSource)));
    AutoSegmentSettings &autoSeg = p.segmentation.settings;
    RfSegmentSettings &rfSeg = p.segmentation.rf;
    autoSeg.penalty = r.bounded(segmentation, QStringLiteral("penalty"), QStringLiteral("segmentation"),
        autoSeg.penalty, 1e-3, 1e3, QStringLiteral("a number from 0.001 to 1000"));
    // min_duration_s belongs to the source in use (their defaults differ: 3 s at 10 Hz, 10 s at 1 Hz).
    double &minDuration
        = p.segmentation.source == SegmentationSource::Rf ? rfSeg.minDurationS : autoSeg.minDurationS;
    minDuration = r.bounded(segmentation, QStringLiteral("min_duration_s"), QStringLiteral("segmentation"),
        minDuration, 0.5, 3600.0, QStringLiteral("a number of seconds from 0.5 to 3600"));
    rfSeg.hysteresis = r.bounded(segmentation, QStringLiteral("hysteresis"), QStringLiteral("segmentation"),
        rfSeg.hysteresis, 0.0, 1.0, QStringLiteral("a probability from 0 to 1"));
    rfSeg.smoothingS = r.bounded(segmentation, QStringLiteral("smoothing_s"), QStringLiteral("segmentation"),
        rfSeg.smoothingS, 0.0, 600.0, QStringLiteral("a number of seconds from 0 to 600"));
    if (p.segmentation.automatic && !p.segments.empty())
        r.fail(QStringLiteral("\"segmentation.mode\" is \"auto\": \"segments\" must be empty (they are "
                              "computed from the data)"));
    p.segmentationExtra = withoutKeys(
        segmentation, { "mode", "source", "penalty", "min_duration_s", "hysteresis", "smoothing_s" });
    if (root.contains(QStringLiteral("tuning"))) {
        const QJsonObject tuning = r.object(root, QStringLiteral("tuning"), QString());
        TuningOptions t;
        const QString objective = r.string(
            tuning, QStringLiteral("objective"), QStringLiteral("tuning"), tuningObjectiveName(t.objective));
        if (const auto parsed = parseTuningObjective(objective))
            t.objective = *parsed;
        else
            r.fail(QStringLiteral("\"tuning.objective\" must be \"oracle\" or \"likelihood\", got \"%1\"")
                       .arg(excerpt(objective)));
        t.tuneR = r.boolean(tuning, QStringLiteral("r"), QStringLiteral("tuning"), t.tuneR);
        t.rangeDecades = r.bounded(tuning, QStringLiteral("range_decades"), QStringLiteral("tuning"),
            t.rangeDecades, 0.1, 6.0, QStringLiteral("a number from 0.1 to 6"));
        p.tuning = t;
        p.tuningExtra = withoutKeys(tuning, { "objective", "r", "range_decades" });
    }
    if (root.contains(QStringLiteral("basemap"))) {
        const QJsonObject bm = r.object(root, QStringLiteral("basemap"), QString());
        const QString rel = r.string(bm, QStringLiteral("path"), QStringLiteral("basemap"), QString());
        if (rel.isEmpty())
            r.fail(QStringLiteral("\"basemap.path\" is missing"));
        if (rel.contains(QChar(0)))
            r.fail(QStringLiteral("\"basemap.path\" contains a NUL character"));
        BasemapSpec spec;
        spec.path = resolve(base, rel);
        spec.opacity = r.number(bm, QStringLiteral("opacity"), QStringLiteral("basemap"), 0.8);
        if (!(spec.opacity >= 0.0 && spec.opacity <= 1.0))
            r.fail(QStringLiteral("\"basemap.opacity\" must be in [0, 1], got %1").arg(spec.opacity));
        p.basemap = spec;
    }
    p.extra = withoutKeys(root,
        { "skytrace", "truth", "estimates", "sensors", "frame", "alignment", "cleaning", "filter", "segments",
            "basemap", "segmentation", "tuning" });
    p.alignmentExtra = withoutKeys(alignment, { "mode", "tolerance_s", "max_gap_s", "offset_s", "search_s" });
    p.cleaningExtra = withoutKeys(cleaning, { "max_error_m" });

    if (r.error())
        return *r.error();
    return p;
}

Expected<Project> loadProject(const QString &path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return makeError(QStringLiteral("project file does not exist"), path);
    if (info.isDir())
        return makeError(QStringLiteral("is a folder, not a project file"), path);
    if (!info.isFile()) // a FIFO would block, /dev/zero never ends (and size() is 0 for both)
        return makeError(QStringLiteral("is not a regular file (a device, pipe or socket)"), path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot read: %1").arg(file.errorString()), path);
    // Bounded by what is read, not by size(): the file may grow while it is read.
    constexpr qint64 kMaxProjectBytes = 64 * 1024 * 1024;
    const QByteArray json = file.read(kMaxProjectBytes + 1);
    if (json.size() > kMaxProjectBytes)
        return makeError(
            QStringLiteral("too large for a project file (over %1 MiB)").arg(kMaxProjectBytes >> 20), path);
    if (file.error() != QFileDevice::NoError)
        return makeError(QStringLiteral("cannot read: %1").arg(file.errorString()), path);
    return parseProject(json, path);
}

QByteArray serializeProject(const Project &p, const QString &path)
{
    const QDir base = QFileInfo(path).absoluteDir();
    QJsonObject root = p.extra;
    root.insert(QStringLiteral("skytrace"), Project::kVersion);
    root.insert(QStringLiteral("truth"), writeInput(p.truth, base));
    if (p.hasEstimates())
        root.insert(QStringLiteral("estimates"), writeInput(p.estimates, base));
    if (p.sensorsInline) {
        QJsonArray arr;
        for (const Sensor &s : p.inlineSensors) {
            QJsonObject o { { QStringLiteral("name"), s.name }, { QStringLiteral("lat"), s.lat },
                { QStringLiteral("lon"), s.lon } };
            if (std::isfinite(s.alt))
                o.insert(QStringLiteral("alt"), s.alt);
            arr.append(o);
        }
        root.insert(QStringLiteral("sensors"), arr);
    } else if (!p.sensorsFile.path.isEmpty()) {
        root.insert(QStringLiteral("sensors"), writeInput(p.sensorsFile, base));
    }

    QJsonObject frame = p.frame.extra;
    switch (p.frame.spec.kind) {
    case FrameSpec::Kind::Enu:
        frame.insert(QStringLiteral("type"), QStringLiteral("enu"));
        break;
    case FrameSpec::Kind::Utm:
        frame.insert(QStringLiteral("type"), QStringLiteral("utm"));
        if (p.frame.spec.utmZone != 0) {
            frame.insert(QStringLiteral("zone"), p.frame.spec.utmZone);
            frame.insert(QStringLiteral("hemisphere"),
                p.frame.spec.utmNorth ? QStringLiteral("N") : QStringLiteral("S"));
        }
        break;
    case FrameSpec::Kind::Crs:
        frame.insert(QStringLiteral("type"), QStringLiteral("crs"));
        frame.insert(QStringLiteral("crs"), p.frame.spec.crs);
        break;
    }
    switch (p.frame.origin) {
    case FrameOrigin::Sensors:
        frame.insert(QStringLiteral("origin"), QStringLiteral("sensors"));
        break;
    case FrameOrigin::Truth:
        frame.insert(QStringLiteral("origin"), QStringLiteral("truth"));
        break;
    case FrameOrigin::Explicit:
        frame.insert(QStringLiteral("origin"),
            QJsonObject {
                { QStringLiteral("lat"), p.frame.originLat }, { QStringLiteral("lon"), p.frame.originLon } });
        break;
    }
    root.insert(QStringLiteral("frame"), frame);

    QJsonObject alignment = p.alignmentExtra;
    alignment.insert(QStringLiteral("mode"), alignmentModeName(p.alignment.mode));
    alignment.insert(QStringLiteral("tolerance_s"), p.alignment.toleranceS);
    alignment.insert(QStringLiteral("max_gap_s"), p.alignment.maxGapS);
    if (p.alignment.offsetAuto)
        alignment.insert(QStringLiteral("offset_s"), QStringLiteral("auto"));
    else
        alignment.insert(QStringLiteral("offset_s"), p.alignment.offsetS);
    if (p.alignment.offsetAuto || p.alignment.searchS != 5.0)
        alignment.insert(QStringLiteral("search_s"), p.alignment.searchS);
    root.insert(QStringLiteral("alignment"), alignment);
    QJsonObject cleaning = p.cleaningExtra;
    cleaning.insert(QStringLiteral("max_error_m"), p.maxErrorM);
    root.insert(QStringLiteral("cleaning"), cleaning);
    if (p.basemap)
        root.insert(QStringLiteral("basemap"),
            QJsonObject { { QStringLiteral("path"), base.relativeFilePath(p.basemap->path) },
                { QStringLiteral("opacity"), p.basemap->opacity } });

    QJsonObject filter = p.filter.extra;
    filter.insert(QStringLiteral("noise"), noiseConventionName(p.filter.noise));
    filter.insert(QStringLiteral("init"),
        QJsonObject { { QStringLiteral("sigma_v"), p.filter.init.sigmaV },
            { QStringLiteral("sigma_a"), p.filter.init.sigmaA },
            { QStringLiteral("sigma_omega"), p.filter.init.sigmaOmega } });
    filter.insert(QStringLiteral("gating"),
        QJsonObject { { QStringLiteral("enabled"), p.filter.gating.enabled },
            { QStringLiteral("probability"), p.filter.gating.probability },
            { QStringLiteral("max_consecutive"), p.filter.gating.maxConsecutive } });
    filter.insert(QStringLiteral("smoother"), p.filter.smoother);
    if (p.filter.adaptiveR != AdaptiveR {}) // written when used, so that older files stay as they were
        filter.insert(QStringLiteral("adaptive_r"),
            QJsonObject { { QStringLiteral("enabled"), p.filter.adaptiveR.enabled },
                { QStringLiteral("window"), p.filter.adaptiveR.window },
                { QStringLiteral("floor_m"), p.filter.adaptiveR.floorM } });
    filter.insert(QStringLiteral("imm"),
        QJsonObject { { QStringLiteral("enabled"), p.filter.imm.enabled },
            { QStringLiteral("p_stay"), p.filter.imm.pStay } });
    filter.insert(QStringLiteral("bounds"),
        QJsonObject { { QStringLiteral("max_speed_mps"), p.filter.divergence.maxSpeedMps },
            { QStringLiteral("max_turn_rate_radps"), p.filter.divergence.maxTurnRateRadps } });
    filter.insert(QStringLiteral("divergence"),
        QJsonObject { { QStringLiteral("nis_window"), p.filter.divergence.nisWindow },
            { QStringLiteral("nis_probability"), p.filter.divergence.nisProbability },
            { QStringLiteral("reinitialize"), p.filter.divergence.reinitialize } });
    filter.insert(QStringLiteral("r_default"), measurementNoisePresetName(p.filter.rDefault));
    root.insert(QStringLiteral("filter"), filter);

    QJsonArray segments;
    // Automatic segments are computed whenever the experiment is analysed: never written.
    for (const Segment &s : p.segmentation.automatic ? std::vector<Segment> {} : p.segments) {
        QJsonObject o = s.extra;
        o.insert(QStringLiteral("name"), s.name);
        o.insert(QStringLiteral("start_s"), s.startS);
        o.insert(QStringLiteral("end_s"), s.endS);
        o.insert(QStringLiteral("model"), segmentModelName(s.model));
        if (s.q) {
            QJsonObject q { { QStringLiteral("x"), s.q->qx }, { QStringLiteral("y"), s.q->qy } };
            if (const ModelParameter *third = thirdParameter(s.model))
                q.insert(QLatin1String(third->key), s.q->third);
            o.insert(QStringLiteral("q"), q);
        }
        if (s.r)
            o.insert(QStringLiteral("r"),
                QJsonObject { { QStringLiteral("x"), s.r->rx }, { QStringLiteral("y"), s.r->ry } });
        segments.append(o);
    }
    root.insert(QStringLiteral("segments"), segments);
    if (p.segmentation.automatic || !p.segmentationExtra.isEmpty()) {
        QJsonObject segmentation = p.segmentationExtra;
        segmentation.insert(QStringLiteral("mode"),
            p.segmentation.automatic ? QStringLiteral("auto") : QStringLiteral("manual"));
        if (p.segmentation.source == SegmentationSource::Rf) {
            segmentation.insert(QStringLiteral("source"), QStringLiteral("rf"));
            segmentation.insert(QStringLiteral("min_duration_s"), p.segmentation.rf.minDurationS);
            segmentation.insert(QStringLiteral("hysteresis"), p.segmentation.rf.hysteresis);
            segmentation.insert(QStringLiteral("smoothing_s"), p.segmentation.rf.smoothingS);
        } else {
            segmentation.insert(QStringLiteral("penalty"), p.segmentation.settings.penalty);
            segmentation.insert(QStringLiteral("min_duration_s"), p.segmentation.settings.minDurationS);
        }
        root.insert(QStringLiteral("segmentation"), segmentation);
    }
    if (p.tuning) {
        QJsonObject tuning = p.tuningExtra;
        tuning.insert(QStringLiteral("objective"), tuningObjectiveName(p.tuning->objective));
        tuning.insert(QStringLiteral("r"), p.tuning->tuneR);
        tuning.insert(QStringLiteral("range_decades"), p.tuning->rangeDecades);
        root.insert(QStringLiteral("tuning"), tuning);
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Status saveProject(const Project &project, const QString &path)
{
    return writeFileAtomically(path, serializeProject(project, path));
}

} // namespace skytrace
