#include "project/project.h"

#include "project/projectsections.h"
#include "tracking/modelregistry.h"
#include "util/atomicwrite.h"
#include "util/oneline.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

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

QString Project::suggestedName() const
{
    if (filePath.isEmpty() && !truth.path.isEmpty())
        if (const QString flight = QFileInfo(truth.path).completeBaseName(); !flight.isEmpty())
            return flight;
    return displayName();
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
        // filter's output to NaN (the ranges: tracking/filtersettings.h).
        const auto positive = [](double v) { return v > 0.0 && v <= kMaxNoiseValue; };
        const ModelParameter *third = thirdParameter(s.model);
        if (s.q && (!positive(s.q->qx) || !positive(s.q->qy) || (third && !positive(s.q->third))))
            return QStringLiteral("%1: q values must be positive numbers of at most %2")
                .arg(who, QString::number(kMaxNoiseValue));
        if (s.r && (!positive(s.r->rx) || !positive(s.r->ry)))
            return QStringLiteral("%1: r values must be positive numbers of at most %2")
                .arg(who, QString::number(kMaxNoiseValue));
        // Within the ranges where the filter stays finite and the value means something: the
        // third parameter's is its model's (Singer's τ, singermodel.h).
        const auto outOfRange = [&](const char *key, double v, double lowest, double highest) {
            return v >= lowest && v <= highest ? std::optional<QString>()
                                               : QStringLiteral("%1: %2 must be from %3 to %4, got %5")
                                                     .arg(who, QLatin1String(key), QString::number(lowest),
                                                         QString::number(highest), QString::number(v));
        };
        std::optional<QString> problem;
        if (s.q) {
            if (!problem)
                problem = outOfRange("q.x", s.q->qx, kMinProcessNoise, kMaxProcessNoise);
            if (!problem)
                problem = outOfRange("q.y", s.q->qy, kMinProcessNoise, kMaxProcessNoise);
            if (!problem && third)
                problem = outOfRange(QByteArray("q.").append(third->key).constData(), s.q->third,
                    third->lowest, third->highest);
        }
        if (s.r) {
            if (!problem)
                problem = outOfRange("r.x", s.r->rx, kMinMeasurementNoise, kMaxMeasurementNoise);
            if (!problem)
                problem = outOfRange("r.y", s.r->ry, kMinMeasurementNoise, kMaxMeasurementNoise);
        }
        if (problem)
            return problem;
    }
    return std::nullopt;
}

namespace {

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

    projectfile::Reader r(path);
    Project p;
    p.filePath = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    projectfile::readProject(r, root, QFileInfo(path).absoluteDir(), p);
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
    const QJsonObject root = projectfile::writeProject(p, QFileInfo(path).absoluteDir());
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Status saveProject(const Project &project, const QString &path)
{
    return writeFileAtomically(path, serializeProject(project, path));
}

} // namespace skytrace
