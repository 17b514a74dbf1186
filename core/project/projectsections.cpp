#include "project/projectsections.h"

#include "data/timeparser.h"
#include "io/columnmatcher.h"
#include "io/readersetup.h"
#include "tracking/modelregistry.h"
#include "util/oneline.h"

#include <QJsonArray>

#include <cmath>
#include <limits>

namespace skytrace::projectfile {

namespace {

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

// A "path" key: relative to the project file in the file, absolute in memory.
QString readPath(const KeyReader &in, bool required)
{
    const QString rel = in.string({});
    if (rel.isEmpty() && required)
        in.fail(QStringLiteral("\"%1\" is missing").arg(in.where()));
    if (rel.contains(QChar(0))) // no file system path has one; Qt would warn on stderr about it
        in.fail(QStringLiteral("\"%1\" contains a NUL character").arg(in.where()));
    return resolve(in.base(), rel);
}

// A key whose value is one of an enumeration's names (`name` writes them, `parse` reads them back).
template<typename E>
E readName(const KeyReader &in, E current, QString (*name)(E), std::optional<E> (*parse)(const QString &),
    const QString &expected)
{
    const QString text = in.string(name(current));
    if (const auto value = parse(text))
        return *value;
    in.fail(QStringLiteral("\"%1\" must be %2, got \"%3\"").arg(in.where(), expected, excerpt(text)));
    return current;
}

// ---- inputs: "truth", "estimates", "sensors" (a file) -----------------------------------------------

// The largest column index "columns" accepts: far beyond any file's, small enough for an int.
constexpr int kMaxColumnIndex = 1'000'000;

// An input while it is read: whether the project needs it (its path) is not a setting.
struct InputSection
{
    InputSpec spec;
    bool required = false;
};

const Key<InputSection> kInputKeys[] = {
    { "path", [](const auto &in, auto &s) { s.spec.path = readPath(in, s.required); },
        [](auto &out, const auto &s) {
            out.put(s.spec.path.isEmpty() ? QString() : out.base().relativeFilePath(s.spec.path));
        } },
    { "format", [](const auto &in, auto &s) { s.spec.format = in.string(s.spec.format); },
        [](auto &out, const auto &s) { out.put(s.spec.format); } },
    { "time_format", [](const auto &in, auto &s) { s.spec.timeFormat = in.string(s.spec.timeFormat); },
        [](auto &out, const auto &s) { out.put(s.spec.timeFormat); } },
    { "timezone", [](const auto &in, auto &s) { s.spec.timezone = in.string(s.spec.timezone); },
        [](auto &out, const auto &s) { out.put(s.spec.timezone); } },
    { "date",
        [](const auto &in, auto &s) {
            const QString date = in.string({});
            if (!date.isEmpty()) {
                s.spec.date = QDate::fromString(date, Qt::ISODate);
                if (!s.spec.date.isValid())
                    in.fail(QStringLiteral("\"%1\" must be a date YYYY-MM-DD, got \"%2\"")
                                .arg(in.where(), excerpt(date)));
            }
        },
        [](auto &out, const auto &s) {
            if (s.spec.date.isValid())
                out.put(s.spec.date.toString(Qt::ISODate));
        } },
    { "max_bad_rows",
        [](const auto &in, auto &s) {
            s.spec.maxBadRows = in.number(s.spec.maxBadRows);
            if (!(s.spec.maxBadRows >= 0.0 && s.spec.maxBadRows <= 1.0))
                in.fail(QStringLiteral("\"%1\" must be a fraction between 0 and 1").arg(in.where()));
        },
        [](auto &out, const auto &s) {
            if (s.spec.maxBadRows != InputSpec {}.maxBadRows)
                out.put(s.spec.maxBadRows);
        } },
    // The time settings are project values: an unknown zone or format is the project's error, named
    // by its key (the readers used to report it against the data file).
    check<InputSection>([](const auto &in, auto &s) {
        const QString &key = in.path();
        const auto timeFormat = TimeParser::formatFromName(s.spec.timeFormat);
        if (!timeFormat)
            in.fail(QStringLiteral("\"%1.time_format\" must be one of %2, got \"%3\"")
                        .arg(key, TimeParser::formatNames(), excerpt(s.spec.timeFormat)));
        ReadOptions zone; // "auto" is a zone a reader decides on: checked as UTC (its fallback)
        zone.timezone = s.spec.timezone;
        TimeParser::Settings zoneOnly;
        zoneOnly.timezone = effectiveTimezone(zone);
        if (const auto parser = TimeParser::create(zoneOnly); !parser)
            in.fail(QStringLiteral("\"%1.timezone\": %2").arg(key, parser.error().message));
        if (timeFormat == TimeFormat::Hms && !s.spec.date.isValid())
            in.fail(QStringLiteral("\"%1.date\" is needed when \"%1.time_format\" is \"hms\"").arg(key));
    }),
    // Role → a column name, or its index (0 = the first column; a file without a header has no names).
    { "columns",
        [](const auto &in, auto &s) {
            const QJsonObject columns = in.object();
            for (auto it = columns.begin(); it != columns.end(); ++it) {
                const QJsonValue v = it.value();
                if (v.isString())
                    s.spec.columns.insert(it.key(), v.toString());
                else if (v.isDouble() && v.toDouble() >= 0 && v.toDouble() <= kMaxColumnIndex
                    && v.toDouble() == std::floor(v.toDouble()))
                    s.spec.columnIndices.insert(it.key(), int(v.toDouble()));
                else
                    in.fail(QStringLiteral("\"%1.%2\" must be a column name or a column index from 0 (the "
                                           "first column) to %3")
                                .arg(in.where(), excerpt(it.key()))
                                .arg(kMaxColumnIndex));
            }
            // Refused here, naming the project: the reader would refuse it against the data file.
            if (const auto problem = ColumnMatcher::mappingProblem(s.spec.columns, s.spec.columnIndices))
                in.fail(QStringLiteral("\"%1\": %2").arg(in.where(), *problem));
        },
        [](auto &out, const auto &s) {
            QJsonObject columns;
            for (auto it = s.spec.columns.begin(); it != s.spec.columns.end(); ++it)
                columns.insert(it.key(), it.value());
            for (auto it = s.spec.columnIndices.begin(); it != s.spec.columnIndices.end(); ++it)
                columns.insert(it.key(), it.value());
            out.put(columns);
        } },
    { "header",
        [](const auto &in, auto &s) {
            if (in.present() && !in.value().isNull())
                s.spec.header = in.boolean(true);
        },
        [](auto &out, const auto &s) {
            if (s.spec.header)
                out.put(*s.spec.header);
        } },
};

// An input is an object, or its path alone as a string.
InputSpec readInput(const KeyReader &in, bool required)
{
    InputSection input;
    input.required = required;
    const QJsonValue v = in.value();
    if (v.isUndefined() || v.isNull()) {
        if (required)
            in.fail(QStringLiteral("the project has no \"%1\" input").arg(in.key()));
        return input.spec;
    }
    QJsonObject o;
    if (v.isString())
        o.insert(QLatin1String(kInputKeys[0].name), v);
    else if (v.isObject())
        o = v.toObject();
    else {
        in.fail(QStringLiteral("\"%1\" must be an object with a \"path\"").arg(in.key()));
        return input.spec;
    }
    input.spec.extra = readKeys<InputSection>(in.reader(), o, in.where(), in.base(), kInputKeys, input);
    return input.spec;
}

void writeInput(KeyWriter &out, const InputSpec &spec)
{
    writeObject<InputSection>(out, kInputKeys, InputSection { spec, false }, spec.extra);
}

// ---- "sensors" inline: [ {name, lat, lon, alt}, … ] ------------------------------------------------

const Key<Sensor> kSensorKeys[] = {
    plain<&Sensor::name>("name"),
    plain<&Sensor::lat>("lat"),
    plain<&Sensor::lon>("lon"),
    { "alt",
        [](const auto &in, auto &s) {
            s.alt = in.number(s.alt);
            if (!std::isnan(s.alt) && !(std::abs(s.alt) <= kMaxAltitudeM))
                in.fail(QStringLiteral("\"%1\" must be a height within ±%2 m, got %3")
                            .arg(in.where(), QString::number(kMaxAltitudeM), QString::number(s.alt)));
        },
        [](auto &out, const auto &s) {
            if (std::isfinite(s.alt))
                out.put(s.alt);
        } },
    check<Sensor>([](const auto &in, auto &s) {
        if (!(std::abs(s.lat) <= 90.0) || !(std::abs(s.lon) <= 180.0))
            in.fail(QStringLiteral("\"%1\" needs \"lat\" in [-90, 90] and \"lon\" in [-180, 180]")
                        .arg(in.path()));
    }),
};

// A sensors file, or the sensors themselves.
void readSensors(const KeyReader &in, Project &p)
{
    const QJsonValue sensors = in.value();
    if (!sensors.isArray()) {
        p.sensorsFile = readInput(in, false);
        return;
    }
    p.sensorsInline = true;
    const QJsonArray arr = sensors.toArray();
    for (int i = 0; i < arr.size(); ++i) {
        Sensor sensor;
        sensor.name = QStringLiteral("S%1").arg(i + 1);
        p.inlineSensorsExtra.push_back(readKeys<Sensor>(in.reader(), arr.at(i).toObject(),
            QStringLiteral("%1[%2]").arg(in.where()).arg(i), in.base(), kSensorKeys, sensor));
        p.inlineSensors.push_back(sensor);
    }
}

void writeSensors(KeyWriter &out, const Project &p)
{
    if (p.sensorsInline) {
        QJsonArray arr;
        for (std::size_t i = 0; i < p.inlineSensors.size(); ++i)
            arr.append(writeKeys<Sensor>(kSensorKeys, p.inlineSensors[i],
                i < p.inlineSensorsExtra.size() ? p.inlineSensorsExtra[i] : QJsonObject {}, out.base()));
        out.put(arr);
    } else if (!p.sensorsFile.path.isEmpty()) {
        writeInput(out, p.sensorsFile);
    }
}

// ---- "frame" -----------------------------------------------------------------------------------------

QString frameKindName(FrameSpec::Kind kind)
{
    switch (kind) {
    case FrameSpec::Kind::Enu:
        return QStringLiteral("enu");
    case FrameSpec::Kind::Utm:
        return QStringLiteral("utm");
    case FrameSpec::Kind::Crs:
        return QStringLiteral("crs");
    }
    return {};
}

std::optional<FrameSpec::Kind> parseFrameKind(const QString &name)
{
    for (const auto kind : { FrameSpec::Kind::Enu, FrameSpec::Kind::Utm, FrameSpec::Kind::Crs })
        if (name == frameKindName(kind))
            return kind;
    return std::nullopt;
}

QString hemisphereName(bool north) { return north ? QStringLiteral("N") : QStringLiteral("S"); }

bool writesUtmZone(const FrameSpec &spec) { return spec.kind == FrameSpec::Kind::Utm && spec.utmZone != 0; }

// "origin": {"lat", "lon"} (both required: a missing one is NaN, refused).
const Key<FrameSettings> kOriginKeys[] = {
    { "lat", [](const auto &in, auto &f) { f.originLat = in.number(kNaN); },
        [](auto &out, const auto &f) { out.put(f.originLat); } },
    { "lon", [](const auto &in, auto &f) { f.originLon = in.number(kNaN); },
        [](auto &out, const auto &f) { out.put(f.originLon); } },
};

const Key<FrameSettings> kFrameKeys[] = {
    { "type",
        [](const auto &in, auto &f) {
            const QString type = in.string(frameKindName(f.spec.kind)).toLower();
            if (const auto kind = parseFrameKind(type))
                f.spec.kind = *kind;
            else
                in.fail(QStringLiteral("\"frame.type\" must be \"enu\", \"utm\" or \"crs\", got \"%1\"")
                            .arg(excerpt(type)));
        },
        [](auto &out, const auto &f) { out.put(frameKindName(f.spec.kind)); } },
    { "zone", [](const auto &in, auto &f) { f.spec.utmZone = in.integer(f.spec.utmZone, 0, 60); },
        [](auto &out, const auto &f) {
            if (writesUtmZone(f.spec))
                out.put(f.spec.utmZone);
        } },
    { "hemisphere",
        [](const auto &in, auto &f) {
            f.spec.utmNorth = in.string(hemisphereName(f.spec.utmNorth)).toUpper() != hemisphereName(false);
        },
        [](auto &out, const auto &f) {
            if (writesUtmZone(f.spec))
                out.put(hemisphereName(f.spec.utmNorth));
        } },
    { "crs",
        [](const auto &in, auto &f) {
            f.spec.crs = in.string(f.spec.crs);
            if (f.spec.kind == FrameSpec::Kind::Crs && f.spec.crs.isEmpty())
                in.fail(QStringLiteral("\"frame.crs\" is needed when \"frame.type\" is \"crs\""));
        },
        [](auto &out, const auto &f) {
            if (f.spec.kind == FrameSpec::Kind::Crs)
                out.put(f.spec.crs);
        } },
    { "origin",
        [](const auto &in, auto &f) {
            const QJsonValue origin = in.value();
            if (origin.isObject()) {
                f.origin = FrameOrigin::Explicit;
                f.originExtra = readKeys<FrameSettings>(
                    in.reader(), origin.toObject(), in.where(), in.base(), kOriginKeys, f);
                if (!(std::abs(f.originLat) <= 90.0) || !(std::abs(f.originLon) <= 180.0))
                    in.fail(QStringLiteral(
                        "\"frame.origin\" needs \"lat\" in [-90, 90] and \"lon\" in [-180, 180]"));
            } else if (origin.isString() && origin.toString() == QLatin1String("truth")) {
                f.origin = FrameOrigin::Truth;
            } else if (!origin.isUndefined()
                && !(origin.isString() && origin.toString() == QLatin1String("sensors"))) {
                in.fail(
                    QStringLiteral("\"frame.origin\" must be \"sensors\", \"truth\" or {\"lat\", \"lon\"}"));
            }
        },
        [](auto &out, const auto &f) {
            switch (f.origin) {
            case FrameOrigin::Sensors:
                out.put(QStringLiteral("sensors"));
                break;
            case FrameOrigin::Truth:
                out.put(QStringLiteral("truth"));
                break;
            case FrameOrigin::Explicit:
                writeObject<FrameSettings>(out, kOriginKeys, f, f.originExtra);
                break;
            }
        } },
};

// ---- "alignment" -------------------------------------------------------------------------------------

// Bounded so that times plus the offset, and the tolerances in ns, stay within int64 (timestamp.h):
// beyond about 31 years these are mistakes, and they used to wrap silently.
QString secondsWithin(const QString &from)
{
    return QStringLiteral("a number of seconds from %1 to %2 (about 31 years)")
        .arg(from, QString::number(kMaxOffsetSeconds));
}

const Key<AlignmentSettings> kAlignmentKeys[] = {
    { "mode",
        [](const auto &in, auto &a) {
            a.mode = readName(in, a.mode, alignmentModeName, parseAlignmentMode,
                QStringLiteral("\"exact\", \"nearest\" or \"interpolate\""));
        },
        [](auto &out, const auto &a) { out.put(alignmentModeName(a.mode)); } },
    { "tolerance_s",
        [](const auto &in, auto &a) {
            a.toleranceS
                = in.bounded(a.toleranceS, 0.0, kMaxOffsetSeconds, secondsWithin(QStringLiteral("0")));
        },
        [](auto &out, const auto &a) { out.put(a.toleranceS); } },
    { "max_gap_s",
        [](const auto &in, auto &a) {
            a.maxGapS = in.bounded(a.maxGapS, std::numeric_limits<double>::min(), kMaxOffsetSeconds,
                secondsWithin(QStringLiteral("above 0")));
        },
        [](auto &out, const auto &a) { out.put(a.maxGapS); } },
    { "offset_s",
        [](const auto &in, auto &a) {
            if (in.value().isString()) {
                const QString offset = in.value().toString();
                if (offset.trimmed().toLower() == QLatin1String("auto"))
                    a.offsetAuto = true;
                else
                    in.fail(QStringLiteral(
                        "\"alignment.offset_s\" must be a number of seconds or \"auto\", got \"%1\"")
                                .arg(excerpt(offset)));
            } else {
                a.offsetS = in.bounded(a.offsetS, -kMaxOffsetSeconds, kMaxOffsetSeconds,
                    secondsWithin(QStringLiteral("-") + QString::number(kMaxOffsetSeconds)));
            }
        },
        [](auto &out, const auto &a) {
            if (a.offsetAuto)
                out.put(QStringLiteral("auto"));
            else
                out.put(a.offsetS);
        } },
    { "search_s",
        [](const auto &in, auto &a) {
            a.searchS
                = in.bounded(a.searchS, 0.1, 3600.0, QStringLiteral("a number of seconds from 0.1 to 3600"));
        },
        [](auto &out, const auto &a) {
            if (a.offsetAuto || a.searchS != AlignmentSettings {}.searchS)
                out.put(a.searchS);
        } },
};

// ---- "cleaning" --------------------------------------------------------------------------------------

const Key<Project> kCleaningKeys[] = {
    { "max_error_m",
        [](const auto &in, auto &p) {
            p.maxErrorM = in.number(p.maxErrorM);
            // Bounded: 1.5 × it is the CDF's axis, and it bounds the default r (a mean square error).
            if (!(p.maxErrorM > 0 && p.maxErrorM <= kMaxErrorM))
                in.fail(
                    QStringLiteral("\"cleaning.max_error_m\" must be a positive number of metres of at most "
                                   "%1, got %2")
                        .arg(QString::number(kMaxErrorM), QString::number(p.maxErrorM)));
        },
        [](auto &out, const auto &p) { out.put(p.maxErrorM); } },
    // Issue #27's geometry rule: both keys optional, written back only when set (a project without
    // them reads and writes as before).
    { "max_predicted_sigma_m",
        [](const auto &in, auto &p) {
            if (in.present())
                p.maxPredictedSigmaM = in.bounded(0.0, std::numeric_limits<double>::min(), kMaxErrorM,
                    QStringLiteral("a positive number of metres of at most %1")
                        .arg(QString::number(kMaxErrorM)));
        },
        [](auto &out, const auto &p) {
            if (p.maxPredictedSigmaM)
                out.put(*p.maxPredictedSigmaM);
        } },
    { "timing_sigma_ns",
        [](const auto &in, auto &p) {
            if (in.present())
                p.timingSigmaNs = in.bounded(kDefaultTimingSigmaNs, std::numeric_limits<double>::min(),
                    kMaxCleaningTimingSigmaNs,
                    QStringLiteral("a positive number of nanoseconds of at most %1")
                        .arg(QString::number(kMaxCleaningTimingSigmaNs)));
        },
        [](auto &out, const auto &p) {
            if (p.timingSigmaNs)
                out.put(*p.timingSigmaNs);
        } },
};

// ---- "filter" and its sub-sections (their unknown keys kept in FilterConfig::sectionExtra) -----------

// Every initial σ is checked whatever the segments' models are (σ_a ≤ 0 used to pass and then skip
// the CA segments); bounded because a σ of 1e308 squares to inf in the covariance, and one of 1e-300
// to 0 (a singular prior: that component "known" exactly).
double readInitSigma(const KeyReader &in, double current)
{
    return in.bounded(current, kMinInitSigma, kMaxInitSigma,
        QStringLiteral("a positive number from %1 to %2")
            .arg(QString::number(kMinInitSigma), QString::number(kMaxInitSigma)));
}

const Key<FilterInit> kInitKeys[] = {
    { "sigma_v", [](const auto &in, auto &i) { i.sigmaV = readInitSigma(in, i.sigmaV); },
        [](auto &out, const auto &i) { out.put(i.sigmaV); } },
    { "sigma_a", [](const auto &in, auto &i) { i.sigmaA = readInitSigma(in, i.sigmaA); },
        [](auto &out, const auto &i) { out.put(i.sigmaA); } },
    { "sigma_omega", [](const auto &in, auto &i) { i.sigmaOmega = readInitSigma(in, i.sigmaOmega); },
        [](auto &out, const auto &i) { out.put(i.sigmaOmega); } },
};

const Key<GatingOptions> kGatingKeys[] = {
    plain<&GatingOptions::enabled>("enabled"),
    { "probability", // checked here, not only when the gate is on: the GUI may turn it on
        [](const auto &in, auto &g) {
            g.probability = in.number(g.probability);
            if (!(g.probability > 0.0 && g.probability < 1.0))
                in.fail(QStringLiteral("\"%1\" must lie strictly between 0 and 1, got %2")
                            .arg(in.where(), QString::number(g.probability)));
        },
        [](auto &out, const auto &g) { out.put(g.probability); } },
    { "max_consecutive",
        [](const auto &in, auto &g) { g.maxConsecutive = in.integer(g.maxConsecutive, 0, 1000000); },
        [](auto &out, const auto &g) { out.put(g.maxConsecutive); } },
};

const Key<AdaptiveR> kAdaptiveRKeys[] = {
    plain<&AdaptiveR::enabled>("enabled"),
    { "window", [](const auto &in, auto &a) { a.window = in.integer(a.window, 4, kMaxAdaptiveWindow); },
        [](auto &out, const auto &a) { out.put(a.window); } },
    { "floor_m",
        [](const auto &in, auto &a) {
            a.floorM
                = in.bounded(a.floorM, 1e-3, 1e4, QStringLiteral("a number of metres from 0.001 to 10000"));
        },
        [](auto &out, const auto &a) { out.put(a.floorM); } },
};

const Key<ImmOptions> kImmKeys[] = {
    plain<&ImmOptions::enabled>("enabled"),
    { "p_stay",
        [](const auto &in, auto &m) {
            m.pStay = in.number(m.pStay);
            if (!(m.pStay > 0.0 && m.pStay < 1.0))
                in.fail(QStringLiteral("\"filter.imm.p_stay\" must be in (0, 1), got %1").arg(m.pStay));
        },
        [](auto &out, const auto &m) { out.put(m.pStay); } },
};

const Key<DivergenceCriteria> kBoundsKeys[] = {
    plain<&DivergenceCriteria::maxSpeedMps>("max_speed_mps"),
    plain<&DivergenceCriteria::maxTurnRateRadps>("max_turn_rate_radps"),
};

const Key<DivergenceCriteria> kDivergenceKeys[] = {
    { "nis_window",
        [](const auto &in, auto &d) {
            const double window = in.number(d.nisWindow);
            d.nisWindow
                = window >= 1 && window <= kMaxNisWindow ? int(window) : -1; // -1: refused by validate()
        },
        [](auto &out, const auto &d) { out.put(d.nisWindow); } },
    plain<&DivergenceCriteria::nisProbability>("nis_probability"),
    plain<&DivergenceCriteria::falseAlarm>("false_alarm"),
    plain<&DivergenceCriteria::reinitialize>("reinitialize"),
};

// A filter sub-section's unknown keys, by the sub-section's key.
void keepUnknown(FilterConfig &f, const KeyReader &in, QJsonObject unknown)
{
    if (!unknown.isEmpty())
        f.sectionExtra.insert(in.key(), std::move(unknown));
}

QJsonObject unknownOf(const FilterConfig &f, const char *section)
{
    return f.sectionExtra.value(QLatin1String(section));
}

const Key<FilterConfig> kFilterKeys[] = {
    { "noise",
        [](const auto &in, auto &f) {
            f.noise = readName(in, f.noise, noiseConventionName, parseNoiseConvention,
                QStringLiteral("\"continuous\" or \"discrete\""));
        },
        [](auto &out, const auto &f) { out.put(noiseConventionName(f.noise)); } },
    { "init",
        [](const auto &in, auto &f) { keepUnknown(f, in, readObject<FilterInit>(in, kInitKeys, f.init)); },
        [](auto &out, const auto &f) {
            writeObject<FilterInit>(out, kInitKeys, f.init, unknownOf(f, "init"));
        } },
    { "gating",
        [](const auto &in, auto &f) {
            keepUnknown(f, in, readObject<GatingOptions>(in, kGatingKeys, f.gating));
        },
        [](auto &out, const auto &f) {
            writeObject<GatingOptions>(out, kGatingKeys, f.gating, unknownOf(f, "gating"));
        } },
    plain<&FilterConfig::smoother>("smoother"),
    { "adaptive_r",
        [](const auto &in, auto &f) {
            keepUnknown(f, in, readObject<AdaptiveR>(in, kAdaptiveRKeys, f.adaptiveR));
        },
        [](auto &out, const auto &f) {
            // Written when used (or when the file had keys of its own there), so that older files
            // stay as they were.
            if (f.adaptiveR != AdaptiveR {} || f.sectionExtra.contains(QStringLiteral("adaptive_r")))
                writeObject<AdaptiveR>(out, kAdaptiveRKeys, f.adaptiveR, unknownOf(f, "adaptive_r"));
        } },
    { "imm", [](const auto &in, auto &f) { keepUnknown(f, in, readObject<ImmOptions>(in, kImmKeys, f.imm)); },
        [](auto &out, const auto &f) {
            writeObject<ImmOptions>(out, kImmKeys, f.imm, unknownOf(f, "imm"));
        } },
    { "bounds",
        [](const auto &in, auto &f) {
            keepUnknown(f, in, readObject<DivergenceCriteria>(in, kBoundsKeys, f.divergence));
        },
        [](auto &out, const auto &f) {
            writeObject<DivergenceCriteria>(out, kBoundsKeys, f.divergence, unknownOf(f, "bounds"));
        } },
    { "divergence",
        [](const auto &in, auto &f) {
            keepUnknown(f, in, readObject<DivergenceCriteria>(in, kDivergenceKeys, f.divergence));
        },
        [](auto &out, const auto &f) {
            writeObject<DivergenceCriteria>(out, kDivergenceKeys, f.divergence, unknownOf(f, "divergence"));
        } },
    check<FilterConfig>([](const auto &in, auto &f) {
        if (const auto problem = validate(f.divergence))
            in.fail(QStringLiteral("\"filter\": %1").arg(*problem));
    }),
    { "r_default",
        [](const auto &in, auto &f) {
            f.rDefault = readName(in, f.rDefault, measurementNoisePresetName, parseMeasurementNoisePreset,
                QStringLiteral("\"mean-square\" or \"paper-literal\""));
        },
        [](auto &out, const auto &f) { out.put(measurementNoisePresetName(f.rDefault)); } },
    // Every model's checks, so that every init sigma a model uses is checked.
    check<FilterConfig>([](const auto &in, auto &f) {
        for (const ModelInfo &m : motionModels()) {
            FilterSettings check;
            check.init = f.init;
            check.gating = f.gating;
            check.model = m.id;
            if (const auto message = validate(check)) {
                in.fail(QStringLiteral("\"filter\": %1").arg(*message));
                break;
            }
        }
    }),
};

// ---- "segments": [ {name, start_s, end_s, model, q, r}, … ] ----------------------------------------

// q and r of a segment: every value required (a missing one is NaN, refused by validateSegments).
// q's third value has the key of the segment's model (its registry entry), read by the "q" row.
const Key<ProcessNoise> kProcessNoiseKeys[] = {
    plain<&ProcessNoise::qx>("x"),
    plain<&ProcessNoise::qy>("y"),
};

const Key<MeasurementNoise> kMeasurementNoiseKeys[] = {
    plain<&MeasurementNoise::rx>("x"),
    plain<&MeasurementNoise::ry>("y"),
};

const Key<Segment> kSegmentKeys[] = {
    plain<&Segment::name>("name"),
    { "start_s",
        [](const auto &in, auto &s) {
            if (!in.present() || !in.section().contains(QLatin1String("end_s")))
                in.fail(QStringLiteral("\"%1\" needs \"start_s\" and \"end_s\"").arg(in.path()));
            s.startS = in.number(s.startS);
        },
        [](auto &out, const auto &s) { out.put(s.startS); } },
    plain<&Segment::endS>("end_s"),
    { "model",
        [](const auto &in, auto &s) {
            s.model = readName(in, s.model, segmentModelName, parseSegmentModel,
                motionModelNames() + QStringLiteral(" or excluded"));
        },
        [](auto &out, const auto &s) { out.put(segmentModelName(s.model)); } },
    { "q",
        [](const auto &in, auto &s) {
            if (!in.present())
                return;
            const QJsonObject q = in.object();
            ProcessNoise pn;
            pn.qx = pn.qy = kNaN;
            s.qExtra = readKeys<ProcessNoise>(in.reader(), q, in.where(), in.base(), kProcessNoiseKeys, pn);
            if (const ModelParameter *third = thirdParameter(s.model)) {
                pn.third = in.reader().number(q, QLatin1String(third->key), in.where(), third->defaultValue);
                s.qExtra.remove(QLatin1String(third->key));
            }
            s.q = pn;
        },
        [](auto &out, const auto &s) {
            if (!s.q)
                return;
            QJsonObject q = writeKeys<ProcessNoise>(kProcessNoiseKeys, *s.q, s.qExtra, out.base());
            if (const ModelParameter *third = thirdParameter(s.model))
                q.insert(QLatin1String(third->key), s.q->third);
            out.put(q);
        } },
    { "r",
        [](const auto &in, auto &s) {
            if (!in.present())
                return;
            MeasurementNoise mn { kNaN, kNaN };
            s.rExtra = readObject<MeasurementNoise>(in, kMeasurementNoiseKeys, mn);
            s.r = mn;
        },
        [](auto &out, const auto &s) {
            if (s.r)
                writeObject<MeasurementNoise>(out, kMeasurementNoiseKeys, *s.r, s.rExtra);
        } },
};

void readSegments(const KeyReader &in, Project &p)
{
    const QJsonValue segments = in.value();
    if (!segments.isUndefined() && !segments.isArray())
        in.fail(QStringLiteral("\"segments\" must be an array"));
    const QJsonArray segArray = segments.toArray();
    for (int i = 0; i < segArray.size(); ++i) {
        const QString where = QStringLiteral("%1[%2]").arg(in.where()).arg(i);
        if (!segArray.at(i).isObject()) {
            in.fail(QStringLiteral("\"%1\" must be an object").arg(where));
            continue;
        }
        Segment s;
        s.name = QStringLiteral("S%1").arg(i + 1);
        s.extra
            = readKeys<Segment>(in.reader(), segArray.at(i).toObject(), where, in.base(), kSegmentKeys, s);
        p.segments.push_back(s);
    }
    if (!in.reader().error()) {
        if (const auto message = p.validateSegments())
            in.fail(*message);
    }
}

void writeSegments(KeyWriter &out, const Project &p)
{
    QJsonArray segments;
    // Automatic segments are computed whenever the experiment is analysed: never written.
    if (!p.segmentation.automatic) {
        for (const Segment &s : p.segments)
            segments.append(writeKeys<Segment>(kSegmentKeys, s, s.extra, out.base()));
    }
    out.put(segments);
}

// ---- "segmentation" ----------------------------------------------------------------------------------

QString segmentationModeName(bool automatic)
{
    return automatic ? QStringLiteral("auto") : QStringLiteral("manual");
}

QString segmentationSourceName(SegmentationSource source)
{
    return source == SegmentationSource::Rf ? QStringLiteral("rf") : QStringLiteral("truth");
}

bool fromRf(const SegmentationSettings &s) { return s.source == SegmentationSource::Rf; }

// min_duration_s belongs to the source in use (their defaults differ: 3 s at 10 Hz, 10 s at 1 Hz).
double &minDuration(SegmentationSettings &s)
{
    return fromRf(s) ? s.rf.minDurationS : s.settings.minDurationS;
}
double minDuration(const SegmentationSettings &s)
{
    return fromRf(s) ? s.rf.minDurationS : s.settings.minDurationS;
}

// Written: the mode, and the settings of the source in use ("source" only when it is not the truth).
const Key<SegmentationSettings> kSegmentationKeys[] = {
    { "mode",
        [](const auto &in, auto &s) {
            const QString mode = in.string(segmentationModeName(s.automatic));
            if (mode == segmentationModeName(true))
                s.automatic = true;
            else if (mode != segmentationModeName(false))
                in.fail(QStringLiteral("\"segmentation.mode\" must be \"manual\" or \"auto\", got \"%1\"")
                            .arg(excerpt(mode)));
        },
        [](auto &out, const auto &s) { out.put(segmentationModeName(s.automatic)); } },
    { "source",
        [](const auto &in, auto &s) {
            const QString source = in.string(segmentationSourceName(s.source));
            if (source == segmentationSourceName(SegmentationSource::Rf))
                s.source = SegmentationSource::Rf;
            else if (source != segmentationSourceName(SegmentationSource::Truth))
                in.fail(QStringLiteral("\"segmentation.source\" must be \"truth\" or \"rf\", got \"%1\"")
                            .arg(excerpt(source)));
        },
        [](auto &out, const auto &s) {
            if (fromRf(s))
                out.put(segmentationSourceName(s.source));
        } },
    { "penalty",
        [](const auto &in, auto &s) {
            s.settings.penalty
                = in.bounded(s.settings.penalty, 1e-3, 1e3, QStringLiteral("a number from 0.001 to 1000"));
        },
        [](auto &out, const auto &s) {
            if (!fromRf(s))
                out.put(s.settings.penalty);
        } },
    { "min_duration_s",
        [](const auto &in, auto &s) {
            double &value = minDuration(s);
            value = in.bounded(value, 0.5, 3600.0, QStringLiteral("a number of seconds from 0.5 to 3600"));
        },
        [](auto &out, const auto &s) { out.put(minDuration(s)); } },
    // The truth segmentation's gap limit; absent: it follows the truth's sampling (segmentationsettings.h).
    { "max_gap_s",
        [](const auto &in, auto &s) {
            if (in.present())
                s.settings.maxGapS = in.bounded(kDefaultMaxGapS, 1e-3, kMaxSegmentationGapS,
                    QStringLiteral("a number of seconds from 0.001 to %1").arg(kMaxSegmentationGapS));
        },
        [](auto &out, const auto &s) {
            if (!fromRf(s) && s.settings.maxGapS)
                out.put(*s.settings.maxGapS);
        } },
    { "hysteresis",
        [](const auto &in, auto &s) {
            s.rf.hysteresis
                = in.bounded(s.rf.hysteresis, 0.0, 1.0, QStringLiteral("a probability from 0 to 1"));
        },
        [](auto &out, const auto &s) {
            if (fromRf(s))
                out.put(s.rf.hysteresis);
        } },
    { "smoothing_s",
        [](const auto &in, auto &s) {
            s.rf.smoothingS = in.bounded(
                s.rf.smoothingS, 0.0, 600.0, QStringLiteral("a number of seconds from 0 to 600"));
        },
        [](auto &out, const auto &s) {
            if (fromRf(s))
                out.put(s.rf.smoothingS);
        } },
};

void readSegmentation(const KeyReader &in, Project &p)
{
    p.segmentationExtra = readObject<SegmentationSettings>(in, kSegmentationKeys, p.segmentation);
    if (p.segmentation.automatic && !p.segments.empty())
        in.fail(QStringLiteral("\"segmentation.mode\" is \"auto\": \"segments\" must be empty (they are "
                               "computed from the data)"));
}

void writeSegmentation(KeyWriter &out, const Project &p)
{
    if (p.segmentation.automatic || !p.segmentationExtra.isEmpty())
        writeObject<SegmentationSettings>(out, kSegmentationKeys, p.segmentation, p.segmentationExtra);
}

// ---- "tuning" (absent: no tuning) ------------------------------------------------------------------

const Key<TuningOptions> kTuningKeys[] = {
    { "objective",
        [](const auto &in, auto &t) {
            t.objective = readName(in, t.objective, tuningObjectiveName, parseTuningObjective,
                QStringLiteral("\"oracle\" or \"likelihood\""));
        },
        [](auto &out, const auto &t) { out.put(tuningObjectiveName(t.objective)); } },
    plain<&TuningOptions::tuneR>("r"),
    { "range_decades",
        [](const auto &in, auto &t) {
            t.rangeDecades = in.bounded(t.rangeDecades, 0.1, 6.0, QStringLiteral("a number from 0.1 to 6"));
        },
        [](auto &out, const auto &t) { out.put(t.rangeDecades); } },
};

void readTuning(const KeyReader &in, Project &p)
{
    if (!in.present())
        return;
    TuningOptions t;
    p.tuningExtra = readObject<TuningOptions>(in, kTuningKeys, t);
    p.tuning = t;
}

void writeTuning(KeyWriter &out, const Project &p)
{
    if (p.tuning)
        writeObject<TuningOptions>(out, kTuningKeys, *p.tuning, p.tuningExtra);
}

// ---- "basemap" (absent: none) ------------------------------------------------------------------------

const Key<BasemapSpec> kBasemapKeys[] = {
    { "path", [](const auto &in, auto &b) { b.path = readPath(in, true); },
        [](auto &out, const auto &b) { out.put(out.base().relativeFilePath(b.path)); } },
    { "opacity",
        [](const auto &in, auto &b) {
            b.opacity = in.number(b.opacity);
            if (!(b.opacity >= 0.0 && b.opacity <= 1.0))
                in.fail(QStringLiteral("\"basemap.opacity\" must be in [0, 1], got %1").arg(b.opacity));
        },
        [](auto &out, const auto &b) { out.put(b.opacity); } },
};

void readBasemap(const KeyReader &in, Project &p)
{
    if (!in.present())
        return;
    BasemapSpec spec;
    spec.extra = readObject<BasemapSpec>(in, kBasemapKeys, spec);
    p.basemap = spec;
}

void writeBasemap(KeyWriter &out, const Project &p)
{
    if (p.basemap)
        writeObject<BasemapSpec>(out, kBasemapKeys, *p.basemap, p.basemap->extra);
}

// ---- "export" (absent: the defaults) -----------------------------------------------------------------

const Key<ExportSettings> kExportKeys[] = {
    { "track_tolerance_m",
        [](const auto &in, auto &e) {
            if (in.present())
                e.trackToleranceM = in.bounded(kDefaultTrackToleranceM, 0.0, kMaxTrackToleranceM,
                    QStringLiteral("a number of metres from 0 (every truth sample) to %1")
                        .arg(QString::number(kMaxTrackToleranceM)));
        },
        [](auto &out, const auto &e) {
            if (e.trackToleranceM)
                out.put(*e.trackToleranceM);
        } },
    { "segment_colours",
        [](const auto &in, auto &e) {
            if (!in.present())
                return;
            const QString name = in.string(QString());
            if (name != QLatin1String("okabe-ito") && name != QLatin1String("paper"))
                in.fail(QStringLiteral(
                    "\"export.segment_colours\" must be \"okabe-ito\" or \"paper\", got \"%1\"")
                            .arg(name));
            e.segmentColours = name;
        },
        [](auto &out, const auto &e) {
            if (e.segmentColours)
                out.put(*e.segmentColours);
        } },
};

void readExport(const KeyReader &in, Project &p)
{
    if (!in.present())
        return;
    ExportSettings settings;
    settings.extra = readObject<ExportSettings>(in, kExportKeys, settings);
    p.exportSettings = settings;
}

void writeExport(KeyWriter &out, const Project &p)
{
    if (p.exportSettings)
        writeObject<ExportSettings>(out, kExportKeys, *p.exportSettings, p.exportSettings->extra);
}

// ---- the top level -----------------------------------------------------------------------------------

const Key<Project> kProjectKeys[] = {
    { "skytrace", [](const auto &, auto &) {}, // checked before anything else, by parseProject
        [](auto &out, const auto &) { out.put(Project::kVersion); } },
    { "truth", [](const auto &in, auto &p) { p.truth = readInput(in, true); },
        [](auto &out, const auto &p) { writeInput(out, p.truth); } },
    // Optional: a truth-only experiment (a flight without RF data yet) has no "estimates".
    { "estimates", [](const auto &in, auto &p) { p.estimates = readInput(in, false); },
        [](auto &out, const auto &p) {
            if (p.hasEstimates())
                writeInput(out, p.estimates);
        } },
    { "sensors", readSensors, writeSensors },
    { "frame",
        [](const auto &in, auto &p) { p.frame.extra = readObject<FrameSettings>(in, kFrameKeys, p.frame); },
        [](auto &out, const auto &p) {
            writeObject<FrameSettings>(out, kFrameKeys, p.frame, p.frame.extra);
        } },
    { "alignment",
        [](const auto &in, auto &p) {
            p.alignmentExtra = readObject<AlignmentSettings>(in, kAlignmentKeys, p.alignment);
        },
        [](auto &out, const auto &p) {
            writeObject<AlignmentSettings>(out, kAlignmentKeys, p.alignment, p.alignmentExtra);
        } },
    { "cleaning",
        [](const auto &in, auto &p) { p.cleaningExtra = readObject<Project>(in, kCleaningKeys, p); },
        [](auto &out, const auto &p) { writeObject<Project>(out, kCleaningKeys, p, p.cleaningExtra); } },
    { "filter",
        [](const auto &in, auto &p) { p.filter.extra = readObject<FilterConfig>(in, kFilterKeys, p.filter); },
        [](auto &out, const auto &p) {
            writeObject<FilterConfig>(out, kFilterKeys, p.filter, p.filter.extra);
        } },
    { "segments", readSegments, writeSegments },
    { "segmentation", readSegmentation, writeSegmentation }, // after "segments": auto needs them empty
    { "tuning", readTuning, writeTuning },
    { "basemap", readBasemap, writeBasemap },
    { "export", readExport, writeExport },
};

} // namespace

void readProject(Reader &r, const QJsonObject &root, const QDir &base, Project &project)
{
    project.extra = readKeys<Project>(r, root, QString(), base, kProjectKeys, project);
}

QJsonObject writeProject(const Project &project, const QDir &base)
{
    return writeKeys<Project>(kProjectKeys, project, project.extra, base);
}

} // namespace skytrace::projectfile
