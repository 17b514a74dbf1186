#include "analysis/campaign.h"

#include "util/oneline.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>

namespace skytrace {

namespace {

constexpr qint64 kMaxCampaignFileBytes = 16 << 20;
const QString kSuffix = QStringLiteral(".skytrace-campaign.json");

// The sections of a project file a campaign sets for all its flights (and overrides per flight).
const QStringList &settingsSections()
{
    static const QStringList sections { QStringLiteral("alignment"), QStringLiteral("cleaning"),
        QStringLiteral("filter"), QStringLiteral("frame"), QStringLiteral("segmentation"),
        QStringLiteral("tuning") };
    return sections;
}

// The names the campaign writes at the top of --out: no flight may be called so.
bool isCampaignOutputName(const QString &name)
{
    return name.startsWith(QLatin1String("campaign."), Qt::CaseInsensitive);
}

// `over` merged into `base`: objects key by key (recursively), anything else replaced.
QJsonObject merged(QJsonObject base, const QJsonObject &over)
{
    for (auto it = over.begin(); it != over.end(); ++it) {
        if (it->isObject() && base.value(it.key()).isObject())
            base.insert(it.key(), merged(base.value(it.key()).toObject(), it->toObject()));
        else
            base.insert(it.key(), *it);
    }
    return base;
}

// Names in a fixed order whatever the locale (QDir's Name sort may collate).
QStringList sortedEntries(const QString &folder, const QStringList &filters, QDir::Filters kinds)
{
    QStringList names = QDir(folder).entryList(filters, kinds | QDir::NoDotAndDotDot);
    std::sort(names.begin(), names.end());
    return names;
}

QStringList vehicleLogs(const QString &folder)
{
    return sortedEntries(folder, { QStringLiteral("*vehicleOut*.txt") }, QDir::Files);
}

// Of several files for one role, the first in name order that is not a "rerun" variant (else the
// first); a warning names them and the one taken.
QString pick(const QString &flight, const QString &folder, const QStringList &candidates, const QString &what,
    const char *key, QStringList *warnings)
{
    if (candidates.isEmpty())
        return {};
    QString chosen = candidates.front();
    for (const QString &c : candidates) {
        if (!c.contains(QLatin1String("rerun"), Qt::CaseInsensitive)) {
            chosen = c;
            break;
        }
    }
    if (candidates.size() > 1)
        *warnings << QStringLiteral("%1: %2 %3 (%4): using %5; choose another with \"%6\" in the flight's "
                                    "entry of a campaign file")
                         .arg(flight)
                         .arg(candidates.size())
                         .arg(what, candidates.join(QStringLiteral(", ")), chosen, QLatin1String(key));
    return QDir(folder).absoluteFilePath(chosen);
}

// Why a name cannot be a flight's output folder, or empty.
QString badName(const QString &name)
{
    if (name.isEmpty())
        return QStringLiteral("is empty");
    if (name.startsWith(QLatin1Char('.')))
        return QStringLiteral("starts with a dot (a hidden folder)");
    if (name.contains(QLatin1Char('/')) || name.contains(QLatin1Char('\\')))
        return QStringLiteral("contains a slash");
    if (name.startsWith(QLatin1Char('(')))
        return QStringLiteral("starts with \"(\" (the summary rows' names)");
    if (isCampaignOutputName(name))
        return QStringLiteral("is the name of a campaign output");
    for (const QChar c : name)
        if (c.category() == QChar::Other_Control)
            return QStringLiteral("contains a control character");
    return {};
}

QString projectName(const QString &path)
{
    QString name = QFileInfo(path).fileName();
    for (const auto suffix : { QLatin1String(".skytrace.json"), QLatin1String(".json") }) {
        if (name.endsWith(suffix, Qt::CaseInsensitive)) {
            name.chop(suffix.size());
            break;
        }
    }
    return name;
}

CampaignFlight folderFlight(
    const QString &folder, QString name, const QString &truth, const QString &estimates)
{
    CampaignFlight f;
    f.path = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
    f.name = name.isEmpty() ? QFileInfo(f.path).fileName() : std::move(name);
    f.isFolder = true;
    const QDir dir(f.path);
    if (!truth.isEmpty()) {
        f.truthPath = QDir::cleanPath(dir.absoluteFilePath(truth));
        if (!QFileInfo(f.truthPath).isFile())
            f.problem = makeError(
                QStringLiteral("the truth file given for the flight does not exist"), f.truthPath);
    } else {
        f.truthPath
            = pick(f.name, f.path, vehicleLogs(f.path), QStringLiteral("vehicle logs"), "truth", &f.warnings);
        if (f.truthPath.isEmpty())
            f.problem = makeError(
                QStringLiteral("no vehicle log (*vehicleOut*.txt) in the flight folder: nothing to use as "
                               "the truth"),
                f.path);
    }
    if (!estimates.isEmpty()) {
        f.estimatesPath = QDir::cleanPath(dir.absoluteFilePath(estimates));
        if (!f.problem && !QFileInfo(f.estimatesPath).isFile())
            f.problem = makeError(
                QStringLiteral("the estimates file given for the flight does not exist"), f.estimatesPath);
    } else {
        f.estimatesPath
            = pick(f.name, f.path, sortedEntries(f.path, { QStringLiteral("AADM*.csv") }, QDir::Files),
                QStringLiteral("Keysight estimate files"), "estimates", &f.warnings);
    }
    return f;
}

// A root's sub-folders that are flights (sorted by name); the others are named in `skipped`.
std::vector<CampaignFlight> rootFlights(const QString &root, QStringList *skipped)
{
    std::vector<CampaignFlight> flights;
    for (const QString &sub : sortedEntries(root, {}, QDir::Dirs)) {
        if (sub.startsWith(QLatin1Char('.')))
            continue;
        const QString path = QDir(root).absoluteFilePath(sub);
        if (isFlightFolder(path))
            flights.push_back(folderFlight(path, {}, {}, {}));
        else
            *skipped << sub;
    }
    return flights;
}

QString skippedWarning(const QString &root, const QStringList &skipped)
{
    QStringList shown = skipped.mid(0, 3);
    if (skipped.size() > 3)
        shown << QStringLiteral("…");
    return QStringLiteral("%1: %2 sub-folder(s) without a vehicle log (*vehicleOut*.txt) are no flights: %3")
        .arg(root)
        .arg(skipped.size())
        .arg(shown.join(QStringLiteral(", ")));
}

std::optional<TuningProtocol> protocolFromName(const QString &name)
{
    if (name == QLatin1String("in_sample"))
        return TuningProtocol::InSample;
    if (name == QLatin1String("leave_one_flight_out"))
        return TuningProtocol::LeaveOneFlightOut;
    return std::nullopt;
}

// A "settings" object (shared, or one flight's override): project sections only, each an object.
std::optional<QString> checkSettings(const QJsonValue &value, const QString &where)
{
    if (!value.isObject())
        return QStringLiteral("\"%1\" must be an object of project-file sections").arg(where);
    const QJsonObject o = value.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (!settingsSections().contains(it.key()))
            return QStringLiteral("\"%1.%2\" is not a setting a campaign shares (%3)")
                .arg(where, it.key(), settingsSections().join(QStringLiteral(", ")));
        if (!it->isObject())
            return QStringLiteral("\"%1.%2\" must be an object").arg(where, it.key());
    }
    const QJsonObject tuning = o.value(QStringLiteral("tuning")).toObject();
    if (tuning.contains(QStringLiteral("protocol"))) {
        if (where != QLatin1String("settings"))
            return QStringLiteral("\"%1.tuning.protocol\": the protocol is the campaign's, for all its "
                                  "flights: set it in \"settings.tuning\"")
                .arg(where);
        const QJsonValue protocol = tuning.value(QStringLiteral("protocol"));
        if (!protocolFromName(protocol.toString()))
            return QStringLiteral(
                "\"%1.tuning.protocol\" must be \"in_sample\" or \"leave_one_flight_out\", got %2")
                .arg(where,
                    protocol.isString() ? QStringLiteral("\"%1\"").arg(oneLine(protocol.toString(), 40))
                                        : QStringLiteral("no string"));
    }
    return std::nullopt;
}

Expected<Campaign> loadCampaignFile(const QString &path)
{
    QFile file(path);
    if (file.size() > kMaxCampaignFileBytes)
        return makeError(QStringLiteral("a campaign file of more than 16 MiB is not one"), path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot read the campaign file: %1").arg(file.errorString()), path);
    const QByteArray json = file.readAll();
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return makeError(QStringLiteral("not valid JSON: %1").arg(parseError.errorString()), path,
            int(json.left(parseError.offset).count('\n') + 1));
    if (!doc.isObject())
        return makeError(QStringLiteral("a campaign file must hold a JSON object"), path, 1);
    const QJsonObject root = doc.object();
    const QJsonValue version = root.value(QStringLiteral("skytrace_campaign"));
    if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toDouble() < 1)
        return makeError(
            QStringLiteral("not a Skytrace campaign: \"skytrace_campaign\" must be the file version, 1"),
            path);
    if (version.toDouble() > kCampaignVersion)
        return makeError(QStringLiteral("campaign file version %1 is newer than this Skytrace reads (%2)")
                             .arg(QString::number(version.toDouble(), 'g', 17))
                             .arg(kCampaignVersion),
            path);
    static const QStringList kKeys { QStringLiteral("skytrace_campaign"), QStringLiteral("name"),
        QStringLiteral("flights"), QStringLiteral("settings"), QStringLiteral("overrides") };
    for (auto it = root.begin(); it != root.end(); ++it)
        if (!kKeys.contains(it.key()))
            return makeError(QStringLiteral("unknown key \"%1\" (a campaign file has %2)")
                                 .arg(it.key(), kKeys.join(QStringLiteral(", "))),
                path);

    Campaign c;
    c.filePath = QFileInfo(path).absoluteFilePath();
    c.digest = QString::fromLatin1(QCryptographicHash::hash(json, QCryptographicHash::Sha256).toHex());
    c.name = QFileInfo(path).fileName();
    if (c.name.endsWith(kSuffix, Qt::CaseInsensitive))
        c.name.chop(kSuffix.size());
    if (root.contains(QStringLiteral("name"))) {
        if (!root.value(QStringLiteral("name")).isString())
            return makeError(QStringLiteral("\"name\" must be a string"), path);
        c.name = root.value(QStringLiteral("name")).toString();
    }
    QJsonObject shared;
    if (root.contains(QStringLiteral("settings"))) {
        if (const auto problem
            = checkSettings(root.value(QStringLiteral("settings")), QStringLiteral("settings")))
            return makeError(*problem, path);
        shared = root.value(QStringLiteral("settings")).toObject();
    }
    const QJsonValue flights = root.value(QStringLiteral("flights"));
    if (!flights.isArray() || flights.toArray().isEmpty())
        return makeError(QStringLiteral("\"flights\" must be a non-empty array of flight folders, roots or "
                                        "project files"),
            path);
    const QDir base = QFileInfo(path).absoluteDir();
    const QJsonArray entries = flights.toArray();
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const QString where = QStringLiteral("flights[%1]").arg(i);
        QString entryPath, name, truth, estimates;
        if (entries[i].isString()) {
            entryPath = entries[i].toString();
        } else if (entries[i].isObject()) {
            const QJsonObject o = entries[i].toObject();
            static const QStringList kFlightKeys { QStringLiteral("path"), QStringLiteral("name"),
                QStringLiteral("truth"), QStringLiteral("estimates") };
            for (auto it = o.begin(); it != o.end(); ++it) {
                if (!kFlightKeys.contains(it.key()))
                    return makeError(QStringLiteral("%1: unknown key \"%2\" (a flight has %3)")
                                         .arg(where, it.key(), kFlightKeys.join(QStringLiteral(", "))),
                        path);
                if (!it->isString())
                    return makeError(QStringLiteral("%1.%2 must be a string").arg(where, it.key()), path);
            }
            entryPath = o.value(QStringLiteral("path")).toString();
            name = o.value(QStringLiteral("name")).toString();
            truth = o.value(QStringLiteral("truth")).toString();
            estimates = o.value(QStringLiteral("estimates")).toString();
        } else {
            return makeError(QStringLiteral("%1 must be a path or an object {\"path\", …}").arg(where), path);
        }
        if (entryPath.isEmpty())
            return makeError(QStringLiteral("%1 has no \"path\"").arg(where), path);
        const QString full = QDir::cleanPath(base.absoluteFilePath(entryPath));
        const QFileInfo info(full);
        const bool single = !name.isEmpty() || !truth.isEmpty() || !estimates.isEmpty();
        if (info.isFile()) {
            if (!truth.isEmpty() || !estimates.isEmpty())
                return makeError(
                    QStringLiteral("%1: \"truth\" and \"estimates\" are for flight folders; a project file "
                                   "names its own inputs")
                        .arg(where),
                    path);
            CampaignFlight f;
            f.path = full;
            f.name = name.isEmpty() ? projectName(full) : name;
            c.flights.push_back(std::move(f));
        } else if (info.isDir() && !single && !isFlightFolder(full)) {
            QStringList skipped;
            std::vector<CampaignFlight> sub = rootFlights(full, &skipped);
            if (sub.empty())
                return makeError(QStringLiteral("%1: no flights: neither the folder nor a sub-folder holds a "
                                                "vehicle log (*vehicleOut*.txt)")
                                     .arg(where),
                    full);
            if (!skipped.isEmpty())
                c.warnings << skippedWarning(full, skipped);
            for (CampaignFlight &f : sub)
                c.flights.push_back(std::move(f));
        } else if (info.isDir()) {
            c.flights.push_back(folderFlight(full, name, truth, estimates));
        } else {
            // A flight that is not there fails alone: its row says so, the others are analysed.
            CampaignFlight f;
            f.path = full;
            f.name = name.isEmpty() ? projectName(full) : name;
            f.problem = makeError(QStringLiteral("the flight does not exist"), full);
            c.flights.push_back(std::move(f));
        }
    }
    // Names: unique (each is an output folder) and usable as a folder.
    std::set<QString> seen;
    for (const CampaignFlight &f : c.flights) {
        if (const QString bad = badName(f.name); !bad.isEmpty())
            return makeError(QStringLiteral("the flight name \"%1\" (%2) %3: give it a \"name\"")
                                 .arg(oneLine(f.name, 60), f.path, bad),
                path);
        if (!seen.insert(f.name).second)
            return makeError(
                QStringLiteral("two flights are named \"%1\" (their output folder): give one a \"name\"")
                    .arg(f.name),
                path);
    }
    QJsonObject overrides;
    if (root.contains(QStringLiteral("overrides"))) {
        if (!root.value(QStringLiteral("overrides")).isObject())
            return makeError(QStringLiteral("\"overrides\" must be an object of flight names"), path);
        overrides = root.value(QStringLiteral("overrides")).toObject();
        for (auto it = overrides.begin(); it != overrides.end(); ++it) {
            if (!seen.contains(it.key()))
                return makeError(
                    QStringLiteral("\"overrides\" names \"%1\", which is no flight of the campaign")
                        .arg(it.key()),
                    path);
            if (const auto problem = checkSettings(*it, QStringLiteral("overrides.") + it.key()))
                return makeError(*problem, path);
        }
    }
    c.protocol = protocolFromName(shared.value(QStringLiteral("tuning"))
                                      .toObject()
                                      .value(QStringLiteral("protocol"))
                                      .toString(QStringLiteral("in_sample")))
                     .value_or(TuningProtocol::InSample);
    if (c.protocol == TuningProtocol::LeaveOneFlightOut) {
        if (c.flights.size() < 2)
            return makeError(QStringLiteral("\"settings.tuning.protocol\": leave_one_flight_out fits each "
                                            "flight on the others: it needs at least two flights"),
                path);
        for (auto it = overrides.begin(); it != overrides.end(); ++it)
            if (it->toObject().contains(QStringLiteral("tuning")))
                return makeError(QStringLiteral("\"overrides.%1.tuning\": leave_one_flight_out fits one q "
                                                "per model over all the flights, with the same tuning "
                                                "settings: set them in \"settings.tuning\" only")
                                     .arg(it.key()),
                    path);
    }
    for (CampaignFlight &f : c.flights) {
        f.settings = shared;
        for (const QString &section : settingsSections()) {
            const QJsonObject over = overrides.value(f.name).toObject().value(section).toObject();
            if (!over.isEmpty())
                f.settings.insert(section, merged(f.settings.value(section).toObject(), over));
        }
    }
    return c;
}

} // namespace

bool isFlightFolder(const QString &folder) { return !vehicleLogs(folder).isEmpty(); }

Expected<Campaign> loadCampaign(const QString &fileOrFolder)
{
    const QFileInfo info(fileOrFolder);
    if (!info.exists())
        return makeError(QStringLiteral("the campaign does not exist"), fileOrFolder);
    if (info.isFile())
        return loadCampaignFile(fileOrFolder);
    Campaign c;
    const QString root = QDir::cleanPath(info.absoluteFilePath());
    c.name = QFileInfo(root).fileName();
    if (isFlightFolder(root)) {
        c.flights.push_back(folderFlight(root, {}, {}, {}));
    } else {
        QStringList skipped;
        c.flights = rootFlights(root, &skipped);
        if (c.flights.empty())
            return makeError(QStringLiteral("no flights: neither the folder nor a sub-folder holds a vehicle "
                                            "log (*vehicleOut*.txt), and it is no campaign file"),
                root);
        if (!skipped.isEmpty())
            c.warnings << skippedWarning(root, skipped);
    }
    for (const CampaignFlight &f : c.flights)
        if (const QString bad = badName(f.name); !bad.isEmpty())
            return makeError(
                QStringLiteral("the flight folder's name %1: rename it or list it in a campaign file "
                               "with a \"name\"")
                    .arg(bad),
                f.path);
    // A folder's identity: where it is and which flights it holds.
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(root.toUtf8());
    for (const CampaignFlight &f : c.flights)
        hash.addData(QByteArray(1, '\0') + f.path.toUtf8());
    c.digest = QString::fromLatin1(hash.result().toHex());
    return c;
}

Expected<Project> flightProject(const CampaignFlight &flight)
{
    if (flight.problem)
        return *flight.problem;
    QJsonObject settings = flight.settings;
    // "tuning.protocol" is the campaign's, not the project's.
    if (settings.contains(QStringLiteral("tuning"))) {
        QJsonObject tuning = settings.value(QStringLiteral("tuning")).toObject();
        tuning.remove(QStringLiteral("protocol"));
        settings.insert(QStringLiteral("tuning"), tuning);
    }
    QJsonObject root;
    if (flight.isFolder) {
        // A flight folder: the vehicle log is the truth, the Keysight CSV the estimates, no sensors,
        // and no hand-made segments: they come from the truth.
        root.insert(QStringLiteral("skytrace"), Project::kVersion);
        root.insert(QStringLiteral("truth"), QJsonObject { { QStringLiteral("path"), flight.truthPath } });
        if (!flight.estimatesPath.isEmpty())
            root.insert(QStringLiteral("estimates"),
                QJsonObject { { QStringLiteral("path"), flight.estimatesPath } });
        root.insert(QStringLiteral("segmentation"),
            QJsonObject { { QStringLiteral("mode"), QStringLiteral("auto") } });
        root.insert(QStringLiteral("segments"), QJsonArray {});
        root = merged(root, settings);
        if (root.value(QStringLiteral("segmentation")).toObject().value(QStringLiteral("mode")).toString()
            != QLatin1String("auto"))
            return makeError(
                QStringLiteral("a flight folder has no segments: \"segmentation.mode\" must be \"auto\""),
                flight.path);
    } else {
        QFile file(flight.path);
        if (!file.open(QIODevice::ReadOnly))
            return loadProject(flight.path); // its own message
        const QByteArray json = file.readAll();
        const QJsonDocument doc = QJsonDocument::fromJson(json);
        if (!doc.isObject())
            return parseProject(json, flight.path); // its own message
        root = doc.object();
        // A project with its own segments keeps them (and its segmentation): the campaign's automatic
        // segmentation is for flights without.
        const bool ownSegments = !root.value(QStringLiteral("segments")).toArray().isEmpty();
        const QJsonValue ownSegmentation = root.value(QStringLiteral("segmentation"));
        root = merged(root, settings);
        if (ownSegments) {
            if (ownSegmentation.isUndefined())
                root.remove(QStringLiteral("segmentation"));
            else
                root.insert(QStringLiteral("segmentation"), ownSegmentation);
        }
    }
    // The project file's own reader: every key read, checked and named as in a project file. A
    // folder's project is "at" the folder (its name is the flight's).
    return parseProject(QJsonDocument(root).toJson(QJsonDocument::Compact), flight.path);
}

double improvementPercent(const ErrorStatistics &rf, const ErrorStatistics &estimator)
{
    if (rf.n == 0 || estimator.n == 0 || !(rf.mean > 0))
        return std::numeric_limits<double>::quiet_NaN();
    return 100.0 * (rf.mean - estimator.mean) / rf.mean;
}

FlightSummary summarizeFlight(const QString &name, const AnalysisResult &result)
{
    FlightSummary s;
    s.name = name;
    s.k = result.paired;
    s.hasEstimates = result.estimates > 0;
    for (const PointResult &p : result.points) {
        if (const double e = p.error(Estimator::EkfRaw); std::isfinite(e)) {
            s.rfRawErrors.push_back(p.rfError);
            s.ekfRawErrors.push_back(e);
        }
        if (const double e = p.error(Estimator::EkfClean); std::isfinite(e)) {
            s.rfCleanErrors.push_back(p.rfError);
            s.ekfCleanErrors.push_back(e);
        }
    }
    // The flight's own numbers are its report's (overall.compared.raw / .clean).
    if (const Comparison *raw = result.comparison(Estimator::EkfRaw)) {
        s.rfRaw = raw->rf;
        s.ekfRaw = raw->estimator;
    } else {
        s.rfRaw = s.ekfRaw = computeErrorStatistics({});
    }
    if (const Comparison *clean = result.comparison(Estimator::EkfClean)) {
        s.rfClean = clean->rf;
        s.ekfClean = clean->estimator;
    } else {
        s.rfClean = s.ekfClean = computeErrorStatistics({});
    }
    return s;
}

FlightSummary failedFlight(const QString &name, const QString &reason)
{
    FlightSummary s;
    s.name = name;
    s.error = oneLine(reason);
    s.rfRaw = s.ekfRaw = s.rfClean = s.ekfClean = computeErrorStatistics({});
    return s;
}

namespace {

// campaignColumns(true): the in-sample EKF's columns after every campaign's.
const std::vector<CampaignColumn> &leaveOneFlightOutColumns()
{
    // The in-sample EKF of a leave-one-flight-out campaign (over the same points as the held-out one).
    static const auto inSample = [](const FlightSummary &s) -> const FlightSummary & {
        static const FlightSummary none = failedFlight(QStringLiteral("(none)"), QStringLiteral("none"));
        return s.inSample ? *s.inSample : none;
    };
    static const std::vector<CampaignColumn> withInSample = [] {
        std::vector<CampaignColumn> columns = campaignColumns(false);
        const CampaignColumn more[] = {
            { "ekf_insample_raw_mean_m", "EKF in-sample raw mean (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfRaw.mean; } },
            { "ekf_insample_raw_p90_m", "EKF in-sample raw p90 (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfRaw.p90; } },
            { "ekf_insample_raw_max_m", "EKF in-sample raw max (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfRaw.max; } },
            { "improvement_insample_raw_pct", "raw improvement in-sample (%)", false,
                [](const FlightSummary &s) {
                    return improvementPercent(inSample(s).rfRaw, inSample(s).ekfRaw);
                } },
            { "ekf_insample_clean_mean_m", "EKF in-sample clean mean (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfClean.mean; } },
            { "ekf_insample_clean_p90_m", "EKF in-sample clean p90 (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfClean.p90; } },
            { "ekf_insample_clean_max_m", "EKF in-sample clean max (m)", false,
                [](const FlightSummary &s) { return inSample(s).ekfClean.max; } },
            { "improvement_insample_clean_pct", "clean improvement in-sample (%)", false,
                [](const FlightSummary &s) {
                    return improvementPercent(inSample(s).rfClean, inSample(s).ekfClean);
                } },
        };
        columns.insert(columns.end(), std::begin(more), std::end(more));
        return columns;
    }();
    return withInSample;
}

} // namespace

const std::vector<CampaignColumn> &campaignColumns(bool leaveOneFlightOut)
{
    if (leaveOneFlightOut)
        return leaveOneFlightOutColumns();
    static const std::vector<CampaignColumn> columns = {
        { "k", "k", true, [](const FlightSummary &s) { return s.ok() ? double(s.k) : std::nan(""); } },
        { "n_raw", "n raw", true,
            [](const FlightSummary &s) { return s.ok() ? double(s.ekfRaw.n) : std::nan(""); } },
        { "rf_raw_mean_m", "RF raw mean (m)", false, [](const FlightSummary &s) { return s.rfRaw.mean; } },
        { "rf_raw_p90_m", "RF raw p90 (m)", false, [](const FlightSummary &s) { return s.rfRaw.p90; } },
        { "rf_raw_max_m", "RF raw max (m)", false, [](const FlightSummary &s) { return s.rfRaw.max; } },
        { "ekf_raw_mean_m", "EKF raw mean (m)", false, [](const FlightSummary &s) { return s.ekfRaw.mean; } },
        { "ekf_raw_p90_m", "EKF raw p90 (m)", false, [](const FlightSummary &s) { return s.ekfRaw.p90; } },
        { "ekf_raw_max_m", "EKF raw max (m)", false, [](const FlightSummary &s) { return s.ekfRaw.max; } },
        { "improvement_raw_pct", "raw improvement (%)", false,
            [](const FlightSummary &s) { return improvementPercent(s.rfRaw, s.ekfRaw); } },
        { "n_clean", "n clean", true,
            [](const FlightSummary &s) { return s.ok() ? double(s.ekfClean.n) : std::nan(""); } },
        { "rf_clean_mean_m", "RF clean mean (m)", false,
            [](const FlightSummary &s) { return s.rfClean.mean; } },
        { "rf_clean_p90_m", "RF clean p90 (m)", false, [](const FlightSummary &s) { return s.rfClean.p90; } },
        { "rf_clean_max_m", "RF clean max (m)", false, [](const FlightSummary &s) { return s.rfClean.max; } },
        { "ekf_clean_mean_m", "EKF clean mean (m)", false,
            [](const FlightSummary &s) { return s.ekfClean.mean; } },
        { "ekf_clean_p90_m", "EKF clean p90 (m)", false,
            [](const FlightSummary &s) { return s.ekfClean.p90; } },
        { "ekf_clean_max_m", "EKF clean max (m)", false,
            [](const FlightSummary &s) { return s.ekfClean.max; } },
        { "improvement_clean_pct", "clean improvement (%)", false,
            [](const FlightSummary &s) { return improvementPercent(s.rfClean, s.ekfClean); } },
    };
    return columns;
}

AcrossFlights acrossFlights(std::vector<double> values)
{
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
        values.end());
    AcrossFlights a;
    a.n = int(values.size());
    if (values.empty()) {
        a.mean = a.low = a.high = std::numeric_limits<double>::quiet_NaN();
        return a;
    }
    double sum = 0;
    for (double v : values)
        sum += v;
    a.mean = sum / double(values.size());
    // Percentile bootstrap over flights. mt19937_64's sequence is fixed by the standard (unlike the
    // distributions'), and the index is its draw modulo n (a bias below 1e-17 for any campaign).
    std::mt19937_64 rng(kBootstrapSeed);
    std::vector<double> means(kBootstrapResamples);
    const auto n = std::uint64_t(values.size());
    for (double &m : means) {
        double s = 0;
        for (std::uint64_t i = 0; i < n; ++i)
            s += values[std::size_t(rng() % n)];
        m = s / double(n);
    }
    std::sort(means.begin(), means.end());
    a.low = sortedQuantile(means, 0.025);
    a.high = sortedQuantile(means, 0.975);
    return a;
}

namespace {

// Every point of every flight that did not fail, as one flight (`of` picks the summary: the flight's
// own, or its in-sample one).
FlightSummary pooledFlights(
    const std::vector<FlightSummary> &flights, const FlightSummary *(*of)(const FlightSummary &))
{
    FlightSummary pooled;
    pooled.name = QStringLiteral("(pooled)");
    const auto append = [](std::vector<double> &to, const std::vector<double> &from) {
        to.insert(to.end(), from.begin(), from.end());
    };
    for (const FlightSummary &flight : flights) {
        const FlightSummary *f = flight.ok() ? of(flight) : nullptr;
        if (!f)
            continue;
        pooled.k += f->k;
        append(pooled.rfRawErrors, f->rfRawErrors);
        append(pooled.ekfRawErrors, f->ekfRawErrors);
        append(pooled.rfCleanErrors, f->rfCleanErrors);
        append(pooled.ekfCleanErrors, f->ekfCleanErrors);
    }
    pooled.rfRaw = computeErrorStatistics(pooled.rfRawErrors);
    pooled.ekfRaw = computeErrorStatistics(pooled.ekfRawErrors);
    pooled.rfClean = computeErrorStatistics(pooled.rfCleanErrors);
    pooled.ekfClean = computeErrorStatistics(pooled.ekfCleanErrors);
    return pooled;
}

} // namespace

CampaignSummary summarizeCampaign(
    QString name, std::vector<FlightSummary> flights, TuningProtocol protocol, const TuningOptions &tuning)
{
    CampaignSummary c;
    c.name = std::move(name);
    c.protocol = protocol;
    c.tuning = tuning;
    c.flights = std::move(flights);
    for (const FlightSummary &f : c.flights)
        c.failed += f.ok() ? 0 : 1;
    c.pooled = pooledFlights(c.flights, [](const FlightSummary &f) { return &f; });
    if (c.leaveOneFlightOut())
        c.pooled.inSample = std::make_shared<const FlightSummary>(
            pooledFlights(c.flights, [](const FlightSummary &f) { return f.inSample.get(); }));
    for (const CampaignColumn &column : c.columns()) {
        if (column.count) {
            c.across.push_back({ 0, std::nan(""), std::nan(""), std::nan("") });
            continue;
        }
        std::vector<double> values;
        for (const FlightSummary &f : c.flights)
            if (f.ok())
                values.push_back(column.value(f));
        c.across.push_back(acrossFlights(std::move(values)));
    }
    return c;
}

} // namespace skytrace
