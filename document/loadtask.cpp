#include "document/loadtask.h"

#include "analysis/analysisrun.h"

#include "document/backgroundwork.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <new>
#include <stdexcept>

namespace skytrace {

namespace {

// Shares of the overall progress. Reading dominates; prepareData() and the first analysis report
// no progress of their own, the cancel flag is checked after each.
constexpr double kProjectEnd = 0.01;
constexpr double kReadEnd = 0.85;
constexpr double kPrepareEnd = 0.93;
constexpr double kBasemapEnd = 0.95;

} // namespace

namespace {

Expected<LoadTask::Result> loadUnguarded(
    const QString &path, std::optional<Project> given, bool markModified, ProgressReporter &progress)
{
    Project project;
    if (given) {
        project = std::move(*given);
    } else {
        ProgressReporter::Range range(
            &progress, 0.0, kProjectEnd, QStringLiteral("Reading %1").arg(QFileInfo(path).fileName()));
        Expected<Project> loaded = loadProject(path);
        if (!loaded)
            return loaded.error();
        project = std::move(*loaded);
    }
    if (auto problem = project.validateSegments())
        return makeError(*problem, project.filePath);
    Expected<Experiment> experiment = [&] {
        ProgressReporter::Range range(&progress, kProjectEnd, kReadEnd);
        return loadExperiment(project, &progress);
    }();
    if (!experiment)
        return experiment.error();
    if (progress.isCancelled())
        return cancelledError(project.filePath);
    Expected<PreparedData> data = [&] {
        ProgressReporter::Range range(
            &progress, kReadEnd, kPrepareEnd, QStringLiteral("Pairing the estimates with the truth"));
        return prepareData(*experiment, project);
    }();
    if (!data)
        return data.error();
    if (progress.isCancelled())
        return cancelledError(project.filePath);
    // Automatic segments and tuned q / r become the document's own, editable values (saved as manual
    // segments with explicit noise from then on).
    completeProject(project, *data);
    project.segmentation.automatic = false;
    project.tuning.reset();

    LoadTask::Result result;
    result.experiment = std::make_shared<const Experiment>(std::move(*experiment));
    result.data = std::make_shared<const PreparedData>(std::move(*data));
    // A basemap that cannot be read does not fail the load: the trajectory view says why.
    std::shared_ptr<const RunBasemap> basemap;
    if (project.basemap) {
        ProgressReporter::Range range(
            &progress, kPrepareEnd, kBasemapEnd, QStringLiteral("Reading the basemap"));
        basemap = loadRunBasemap(project, *result.data);
    }
    if (progress.isCancelled())
        return cancelledError(project.filePath);

    ProgressReporter::Range range(&progress, kBasemapEnd, 1.0, QStringLiteral("Running the filter"));
    QElapsedTimer timer;
    timer.start();
    result.run = std::make_shared<const AnalysisRun>(
        makeAnalysisRun(result.experiment, result.data, std::move(basemap), project));
    result.analysisMs = double(timer.nsecsElapsed()) / 1e6;
    result.project = std::move(project);
    result.markModified = markModified;
    if (progress.isCancelled())
        return cancelledError(result.project.filePath);
    progress.finish();
    return result;
}

} // namespace

Expected<LoadTask::Result> LoadTask::run(
    const QString &path, std::optional<Project> given, bool markModified, ProgressReporter &progress)
{
    // The load's edge (it runs as a background job, where an exception would terminate the app): a file
    // too large for this machine's memory is reported like any other unreadable input.
    const QString name = given ? given->filePath : path;
    try {
        return loadUnguarded(path, std::move(given), markModified, progress);
    } catch (const std::bad_alloc &) {
    } catch (const std::length_error &) { }
    return makeError(QStringLiteral("not enough memory to load this experiment (are the input files far "
                                    "larger than expected?)"),
        name);
}

LoadTask::LoadTask(const QString &path, Installer install, QObject *parent)
    : QObject(parent)
    , m_path(path)
    , m_install(std::move(install))
    , m_name(QFileInfo(path).fileName())
    , m_progress([this](double fraction, const QString &stage) { post(fraction, stage); })
{ }

LoadTask::LoadTask(Project project, bool markModified, Installer install, QObject *parent)
    : QObject(parent)
    , m_markModified(markModified)
    , m_install(std::move(install))
    , m_name(QFileInfo(project.filePath.isEmpty() ? project.truth.path : project.filePath).fileName())
    , m_progress([this](double fraction, const QString &stage) { post(fraction, stage); })
{
    m_project = std::move(project);
}

LoadTask::~LoadTask()
{
    m_progress.cancel();
    m_watcher.disconnect(this);
    if (m_started)
        m_watcher.waitForFinished();
}

namespace {
LoadTask::StageHook &stageHook()
{
    static LoadTask::StageHook hook;
    return hook;
}
} // namespace

void LoadTask::setStageHookForTesting(StageHook hook) { stageHook() = std::move(hook); }

void LoadTask::post(double fraction, const QString &stage)
{
    // On the worker: hand the report to the task's thread. Nothing goes out after the outcome.
    QMetaObject::invokeMethod(
        this,
        [this, fraction, stage] {
            if (!m_done)
                emit progress(fraction, stage);
        },
        Qt::QueuedConnection);
    if (stageHook()) // after the report is on its way: the dialog shows the stage it is held at
        stageHook()(stage);
}

void LoadTask::start()
{
    if (m_started || m_done)
        return;
    m_started = true;
    connect(&m_watcher, &QFutureWatcherBase::finished, this, &LoadTask::workerDone);
    // The job reads the task's inputs and its reporter; the destructor waits for it.
    m_watcher.setFuture(QtConcurrent::run(backgroundPool(), [this, project = std::move(m_project)]() mutable {
        return run(m_path, std::move(project), m_markModified, m_progress);
    }));
}

void LoadTask::cancel()
{
    m_progress.cancel();
    if (m_done)
        return;
    m_done = true;
    emit cancelled();
    if (!m_started) // never started: nothing will call workerDone()
        deleteLater();
}

void LoadTask::workerDone()
{
    if (!m_done) {
        m_done = true;
        // A copy (shared inputs, the project): takeResult() would reset the future, and waiting for
        // it in the destructor would then never end.
        Expected<Result> result = m_watcher.result();
        if (result) {
            m_install(std::move(result).value());
            emit succeeded();
        } else if (result.error().cancelled) {
            emit cancelled();
        } else {
            emit failed(result.error());
        }
    }
    deleteLater();
}

} // namespace skytrace
