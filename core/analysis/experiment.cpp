#include "analysis/experiment.h"

#include "analysis/plausibility.h"
#include "io/trackreader.h"
#include "util/folders.h"
#include "util/oneline.h"
#include "util/progress.h"

#include <QFileInfo>

#include <algorithm>
#include <array>

namespace skytrace {

ReadOptions readOptionsFor(const InputSpec &input)
{
    ReadOptions o;
    o.format = input.format;
    o.columns = input.columns;
    o.columnIndices = input.columnIndices;
    o.header = input.header;
    o.timeFormat = input.timeFormat;
    o.timezone = input.timezone;
    o.date = input.date;
    o.maxBadRowFraction = input.maxBadRows;
    return o;
}

EstimateAttributes estimateAttributes(const Experiment &experiment, int index)
{
    EstimateAttributes out;
    const std::vector<GeoFix> &fixes = experiment.estimates.fixes;
    if (index < 0 || std::size_t(index) >= fixes.size())
        return out;
    const GeoFix &fix = fixes[std::size_t(index)];
    out.sigmaM = fix.sigma;
    if (const FixDetail *detail = experiment.estimates.detailFor(fix)) {
        out.validSensors = detail->validSensors;
        out.sensorNames = detail->sensorNames;
    }
    return out;
}

namespace {

// The part of the overall progress each input gets: its share of the bytes to read.
struct ProgressPlan
{
    std::array<double, 4> bounds { 0.0, 0.0, 0.0, 1.0 }; // truth [0]–[1], estimates [1]–[2], sensors [2]–[3]

    explicit ProgressPlan(const Project &project)
    {
        const bool sensorsFile = !project.sensorsInline && !project.sensorsFile.path.isEmpty();
        // At least one byte each, so that an empty or missing file still has a range.
        const std::array<double, 3> sizes = { double(
                                                  std::max<qint64>(QFileInfo(project.truth.path).size(), 1)),
            project.hasEstimates() ? double(std::max<qint64>(QFileInfo(project.estimates.path).size(), 1))
                                   : 0.0,
            sensorsFile ? double(std::max<qint64>(QFileInfo(project.sensorsFile.path).size(), 1)) : 0.0 };
        const double total = sizes[0] + sizes[1] + sizes[2];
        bounds[1] = sizes[0] / total;
        bounds[2] = (sizes[0] + sizes[1]) / total;
    }
};

QString readingStage(const QString &path)
{
    return QStringLiteral("Reading %1").arg(QFileInfo(path).fileName());
}

} // namespace

Expected<Experiment> loadExperiment(const Project &project, ProgressReporter *progress)
{
    const ProgressPlan plan(project);
    Experiment e;
    {
        ProgressReporter::Range range(
            progress, plan.bounds[0], plan.bounds[1], readingStage(project.truth.path));
        ReadOptions options = readOptionsFor(project.truth);
        options.progress = progress;
        auto truth = readTrack(project.truth.path, InputRole::Truth, options, &e.truthReport);
        if (!truth)
            return truth.error();
        e.truth = std::move(truth).value();
    }
    if (ProgressReporter::isCancelled(progress))
        return cancelledError(project.truth.path);
    if (project.hasEstimates()) {
        if (const std::optional<QString> problem
            = estimatesAreTruthFileProblem(project.truth.path, project.estimates.path))
            return makeError(*problem, project.estimates.path);
        ProgressReporter::Range range(
            progress, plan.bounds[1], plan.bounds[2], readingStage(project.estimates.path));
        ReadOptions options = readOptionsFor(project.estimates);
        options.progress = progress;
        auto estimates = readTrack(project.estimates.path, InputRole::Estimates, options, &e.estimatesReport);
        if (!estimates)
            return estimates.error();
        e.estimates = std::move(estimates).value();
        if (const std::optional<QString> warning = gpsLikeEstimatesWarning(e.estimates))
            e.estimatesReport.warnings << *warning;
    }
    if (ProgressReporter::isCancelled(progress))
        return cancelledError(project.estimates.path);
    if (project.sensorsInline) {
        e.sensors = project.inlineSensors;
    } else if (!project.sensorsFile.path.isEmpty()) {
        ProgressReporter::Range range(
            progress, plan.bounds[2], plan.bounds[3], readingStage(project.sensorsFile.path));
        ReadOptions options = readOptionsFor(project.sensorsFile);
        options.progress = progress;
        auto sensors = readSensors(project.sensorsFile.path, options, &e.sensorsReport);
        if (!sensors)
            return sensors.error();
        e.sensors = std::move(sensors).value();
    }
    // A sensor at 0, 0 or on another continent would move the frame origin by thousands of km.
    dropImplausibleSensors(e.sensors, e.truth,
        project.sensorsInline ? (project.filePath.isEmpty() ? QStringLiteral("project") : project.filePath)
                              : project.sensorsFile.path,
        e.sensorsReport);
    if (progress)
        progress->finish();
    return e;
}

namespace {

void addReadWarnings(const ReadReport &report, const QString &path, QStringList &out)
{
    if (report.rowsSkipped > 0) {
        QStringList reasons;
        for (auto it = report.skippedByReason.begin(); it != report.skippedByReason.end(); ++it)
            reasons << QStringLiteral("%1: %2").arg(it.key()).arg(it.value());
        out << makeError(QStringLiteral("%1 of %2 rows skipped (%3); the first: %4")
                             .arg(report.rowsSkipped)
                             .arg(report.rowsRead)
                             .arg(reasons.join(QStringLiteral(", ")), report.messages.value(0)),
            path)
                   .toString();
    }
    for (const QString &w : report.warnings)
        out << oneLine(w);
}

} // namespace

QStringList inputWarnings(const Experiment &experiment, const Project &project)
{
    QStringList out;
    addReadWarnings(experiment.truthReport, project.truth.path, out);
    addReadWarnings(experiment.estimatesReport, project.estimates.path, out);
    addReadWarnings(
        experiment.sensorsReport, project.sensorsInline ? project.filePath : project.sensorsFile.path, out);
    // A file in a temporary folder may be gone at the next start (the system empties it), and the
    // project with it (issue #28: simulated estimates saved as ../../skytrace-simulated/…). Not when
    // the project file is in that folder too: then all of it is temporary, and nothing saved
    // elsewhere depends on it.
    const std::optional<QString> projectFolder
        = project.filePath.isEmpty() ? std::nullopt : temporaryFolderHolding(project.filePath);
    const std::pair<const char *, QString> files[]
        = { { "truth", project.truth.path }, { "estimates", project.estimates.path },
              { "sensors", project.sensorsInline ? QString() : project.sensorsFile.path },
              { "basemap", project.basemap ? project.basemap->path : QString() } };
    for (const auto &[what, path] : files)
        if (const std::optional<QString> folder = temporaryFolderHolding(path);
            folder && folder != projectFolder)
            out << oneLine(QStringLiteral("%1: the %2 file is in the temporary folder %3, which the system "
                                          "may empty; keep it elsewhere (saving copies simulated estimates "
                                          "beside the project)")
                               .arg(QFileInfo(path).fileName(), QLatin1String(what), *folder));
    return out;
}

} // namespace skytrace
