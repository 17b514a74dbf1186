#include "document/document.h"

#include "document/backgroundwork.h"
#include "document/replacesegmentscommand.h"
#include "document/rerunworker.h"
#include "document/valuecommands.h"
#include "sim/truthrfsimulation.h"
#include "util/folders.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QStringList>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

#include <utility>

namespace skytrace {

Document::Document(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this))
    , m_selection(new LinkedSelection(&m_project.segments, this))
    , m_worker(new RerunWorker(this))
    , m_basemapWatcher(new QFutureWatcher<std::shared_ptr<const RunBasemap>>(this))
{
    connect(m_basemapWatcher, &QFutureWatcherBase::finished, this, &Document::basemapLoaded);
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this] { emit modifiedChanged(isModified()); });
    connect(m_worker, &RerunWorker::finished, this,
        [this](std::shared_ptr<const AnalysisRun> run, quint64 generation, double ms) {
            // A result that a newer edit has overtaken is dropped; the newer one is on its way.
            if (generation != m_requested)
                return;
            m_published = generation;
            publish(std::move(run), ms);
        });
}

Document::~Document() = default;

bool Document::isModified() const { return m_forcedModified || !m_undoStack->isClean(); }

Status Document::open(const QString &path)
{
    Expected<Project> project = loadProject(path);
    if (!project)
        return project.error();
    return load(std::move(*project));
}

Status Document::load(Project project, bool markModified)
{
    ProgressReporter noProgress;
    Expected<LoadTask::Result> result = LoadTask::run({}, std::move(project), markModified, noProgress);
    if (!result)
        return result.error();
    cancelLoad(); // this is newer than a background load still running
    install(std::move(*result));
    return Ok {};
}

LoadTask *Document::openAsync(const QString &path)
{
    return startLoad(new LoadTask(
        path, [this](LoadTask::Result &&result) { install(std::move(result)); }, this));
}

LoadTask *Document::loadAsync(Project project, bool markModified)
{
    return startLoad(new LoadTask(
        std::move(project), markModified, [this](LoadTask::Result &&result) { install(std::move(result)); },
        this));
}

LoadTask *Document::importAsync(Project project)
{
    return startLoad(new LoadTask(
        std::move(project), true,
        [this](LoadTask::Result &&result) {
            install(std::move(result));
            addWholeFlightSegment();
        },
        this));
}

bool Document::addWholeFlightSegment()
{
    if (!m_project.segments.empty() || !m_data || m_data->truthT.empty())
        return false;
    Segment whole;
    whole.name = QStringLiteral("S1");
    whole.startS = 0.0;
    whole.endS = m_data->truthT.back();
    m_undoStack->push(new ReplaceSegmentsCommand(this, { whole }, tr("Whole flight as S1")));
    return true;
}

LoadTask *Document::startLoad(LoadTask *task)
{
    cancelLoad();
    m_loading = task;
    const auto finished = [this, task] {
        if (m_loading == task)
            m_loading = nullptr;
    };
    connect(task, &LoadTask::progress, this, &Document::loadProgress);
    connect(task, &LoadTask::succeeded, this, [this, finished] {
        finished();
        emit loadSucceeded();
    });
    connect(task, &LoadTask::failed, this, [this, finished](const Error &error) {
        finished();
        emit loadFailed(error);
    });
    connect(task, &LoadTask::cancelled, this, [this, finished] {
        finished();
        emit loadCancelled();
    });
    emit loadStarted(task->name());
    task->start();
    return task;
}

void Document::cancelLoad()
{
    if (m_loading)
        m_loading->cancel();
}

void Document::install(LoadTask::Result &&result)
{
    m_loading = nullptr; // a background load that installs is over; any other was cancelled before
    m_project = std::move(result.project);
    for (Segment &segment : m_project.segments)
        segment.id = newSegmentId();
    m_experiment = std::move(result.experiment);
    m_data = std::move(result.data);
    const bool hadProblem = m_preparationProblem.has_value();
    m_preparationProblem.reset();
    m_requested = m_published = m_requested + 1;
    m_forcedModified = result.markModified;
    m_undoStack->clear();
    m_selection->clear();
    m_run = std::move(result.run);
    m_basemap = m_run->basemap; // a background load still running for the old project is dropped
    m_stages = m_runStages = StageGenerations::fresh();
    m_lastRerunMs = result.analysisMs;
    emit projectReplaced();
    emit filePathChanged();
    emit projectChanged();
    emit segmentsChanged();
    emit analysisUpdated();
    emit modifiedChanged(isModified());
    emit rerunFinished(m_lastRerunMs);
    if (hadProblem)
        emit preparationProblemChanged();
}

Status Document::save()
{
    if (m_project.filePath.isEmpty())
        return makeError(tr("the project has no file name yet; use Save As"));
    return saveAs(m_project.filePath);
}

namespace {

// `path` in `folder`, or "<stem>-2<suffix>", "-3", … when that name is taken.
QString freeName(const QDir &folder, const QString &path)
{
    const QFileInfo file(path);
    QString candidate = folder.absoluteFilePath(file.fileName());
    const QString suffix = file.suffix().isEmpty() ? QString() : QLatin1Char('.') + file.suffix();
    for (int i = 2; QFileInfo::exists(candidate); ++i)
        candidate = folder.absoluteFilePath(
            QStringLiteral("%1-%2%3").arg(file.completeBaseName()).arg(i).arg(suffix));
    return candidate;
}

} // namespace

Status Document::keepSimulatedInputs(const QString &projectPath)
{
    const QString simulated = sim::temporarySimulationFolder();
    const InputPaths before = inputPaths();
    InputPaths after = before;
    Project named;
    named.filePath = QFileInfo(projectPath).absoluteFilePath();
    const QDir folder(QFileInfo(projectPath)
                          .absoluteDir()
                          .absoluteFilePath(named.displayName() + QStringLiteral("-simulated")));
    QStringList copies; // removed again if a later copy fails
    for (QString *path : { &after.truth, &after.estimates, &after.sensors }) {
        if (!isInsideFolder(*path, simulated))
            continue;
        Status copied = [&]() -> Status {
            if (!folder.exists() && !QDir().mkpath(folder.absolutePath()))
                return makeError(
                    tr("cannot create the folder for the simulated inputs"), folder.absolutePath());
            const QString copy = freeName(folder, *path);
            if (!QFile::copy(*path, copy))
                return makeError(
                    tr("cannot copy %1 beside the project").arg(QFileInfo(*path).fileName()), copy);
            copies << copy;
            *path = copy;
            return Ok {};
        }();
        if (!copied) {
            for (const QString &copy : copies)
                QFile::remove(copy);
            return copied;
        }
    }
    if (after != before)
        m_undoStack->push(new SetInputPathsCommand(this, after));
    return Ok {};
}

Status Document::saveAs(const QString &path)
{
    if (Status kept = keepSimulatedInputs(path); !kept)
        return kept;
    Status status = saveProject(m_project, path);
    if (!status)
        return status;
    const bool renamed
        = QFileInfo(path).absoluteFilePath() != QFileInfo(m_project.filePath).absoluteFilePath();
    m_project.filePath = QFileInfo(path).absoluteFilePath();
    m_forcedModified = false;
    m_undoStack->setClean();
    if (renamed)
        emit filePathChanged();
    emit modifiedChanged(isModified());
    return status;
}

Stage Document::stageOf(const Segment &before, const Segment &after)
{
    const bool sameSpan = before.name == after.name && before.startS == after.startS
        && before.endS == after.endS && before.model == after.model && before.id == after.id;
    return sameSpan ? Stage::SegmentNoise : Stage::Segments;
}

void Document::setSegment(int index, const Segment &segment)
{
    Segment &target = m_project.segments.at(std::size_t(index));
    const Stage stage = stageOf(target, segment);
    target = segment;
    segmentsEdited();
    edited(stage);
}

void Document::setSegments(const std::vector<std::pair<int, Segment>> &changes)
{
    Stage stage = Stage::SegmentNoise;
    for (const auto &[index, segment] : changes) {
        Segment &target = m_project.segments.at(std::size_t(index));
        if (stageOf(target, segment) == Stage::Segments)
            stage = Stage::Segments;
        target = segment;
    }
    segmentsEdited();
    edited(stage);
}

void Document::insertSegment(int index, const Segment &segment)
{
    m_project.segments.insert(m_project.segments.begin() + index, segment);
    segmentsEdited();
    edited(Stage::Segments);
}

void Document::spliceSegments(int first, int count, const std::vector<Segment> &replacement)
{
    auto &segments = m_project.segments;
    segments.erase(segments.begin() + first, segments.begin() + first + count);
    segments.insert(segments.begin() + first, replacement.begin(), replacement.end());
    segmentsEdited();
    edited(Stage::Segments);
}

void Document::removeSegment(int index)
{
    m_project.segments.erase(m_project.segments.begin() + index);
    segmentsEdited();
    edited(Stage::Segments);
}

void Document::setMaxError(double maxErrorM)
{
    m_project.maxErrorM = maxErrorM;
    edited(Stage::MaxError);
}

void Document::setAlignment(const AlignmentSettings &alignment)
{
    m_project.alignment = alignment;
    edited(Stage::Data);
}

void Document::setFilterConfig(const FilterConfig &filter)
{
    m_project.filter = filter;
    edited(Stage::Filter);
}

void Document::setBasemap(const std::optional<BasemapSpec> &basemap)
{
    m_project.basemap = basemap;
    edited(Stage::Basemap);
}

RfInputs Document::rfInputs() const
{
    RfInputs inputs;
    inputs.estimates = m_project.estimates;
    inputs.sensorsFile = m_project.sensorsFile;
    inputs.inlineSensors = m_project.inlineSensors;
    inputs.inlineSensorsExtra = m_project.inlineSensorsExtra;
    inputs.sensorsInline = m_project.sensorsInline;
    if (m_experiment) {
        inputs.estimatesTrack = m_experiment->estimates;
        inputs.sensors = m_experiment->sensors;
        inputs.estimatesReport = m_experiment->estimatesReport;
        inputs.sensorsReport = m_experiment->sensorsReport;
    }
    return inputs;
}

void Document::setRfInputs(const RfInputs &inputs)
{
    m_project.estimates = inputs.estimates;
    m_project.sensorsFile = inputs.sensorsFile;
    m_project.inlineSensors = inputs.inlineSensors;
    m_project.inlineSensorsExtra = inputs.inlineSensorsExtra;
    m_project.sensorsInline = inputs.sensorsInline;
    if (m_experiment) {
        auto experiment = std::make_shared<Experiment>(*m_experiment);
        experiment->estimates = inputs.estimatesTrack;
        experiment->sensors = inputs.sensors;
        experiment->estimatesReport = inputs.estimatesReport;
        experiment->sensorsReport = inputs.sensorsReport;
        m_experiment = std::move(experiment);
    }
    m_selection->clear();
    emit projectReplaced();
    edited(Stage::Data);
}

InputPaths Document::inputPaths() const
{
    return { m_project.truth.path, m_project.estimates.path,
        m_project.sensorsInline ? QString() : m_project.sensorsFile.path };
}

void Document::setInputPaths(const InputPaths &paths)
{
    m_project.truth.path = paths.truth;
    m_project.estimates.path = paths.estimates;
    if (!m_project.sensorsInline)
        m_project.sensorsFile.path = paths.sensors;
    // No stage: the files hold what was read. The rerun gives run().project the new paths (the
    // report's inputs, the input warnings).
    emit projectChanged();
    if (m_experiment)
        rerun();
}

void Document::segmentsEdited()
{
    for (Segment &segment : m_project.segments)
        if (segment.id == 0)
            segment.id = newSegmentId();
    m_selection->segmentsEdited(); // before the panels rebuild their rows
    emit segmentsChanged();
}

void Document::edited(Stage stage)
{
    m_stages.bump(stage);
    emit projectChanged();
    if (!m_experiment)
        return;
    if (stage == Stage::Data) {
        Expected<PreparedData> data = prepareData(*m_experiment, m_project);
        // An alignment that pairs nothing keeps the previous pairing, and says so
        // (preparationProblem(), shown by the status bar) instead of showing it as the new one.
        const std::optional<Error> before = std::exchange(m_preparationProblem, std::nullopt);
        if (data)
            m_data = std::make_shared<const PreparedData>(std::move(*data));
        else
            m_preparationProblem = data.error();
        if (before.has_value() != m_preparationProblem.has_value()
            || (before && before->toString() != m_preparationProblem->toString()))
            emit preparationProblemChanged();
    }
    if (stage == Stage::Data || stage == Stage::Basemap) // the frame or the basemap may be another
        refreshBasemap();
    rerun();
}

void Document::rerun()
{
    const quint64 generation = ++m_requested;
    if (m_lastRerunMs <= m_syncBudgetMs && m_published + 1 == generation) {
        QElapsedTimer timer;
        timer.start();
        auto run = std::make_shared<const AnalysisRun>(
            makeAnalysisRun(m_experiment, m_data, m_basemap, m_project));
        m_published = generation;
        publish(std::move(run), double(timer.nsecsElapsed()) / 1e6);
        return;
    }
    m_worker->request({ m_experiment, m_data, m_basemap, m_project, generation });
}

void Document::refreshBasemap()
{
    const QString wanted = m_data ? runBasemapKey(m_project, *m_data) : QString();
    if (wanted == (m_basemap ? m_basemap->key : QString()))
        return;
    m_basemap.reset(); // another file, frame or opacity: none until the new one is there
    if (wanted.isEmpty() || !m_basemapLoading.isEmpty()) // a running load is checked when it ends
        return;
    m_basemapLoading = wanted;
    m_basemapLoadingPath = m_project.basemap->path;
    m_basemapWatcher->setFuture(QtConcurrent::run(
        backgroundPool(), [project = m_project, data = m_data] { return loadRunBasemap(project, *data); }));
}

void Document::basemapLoaded()
{
    std::shared_ptr<const RunBasemap> loaded = m_basemapWatcher->result();
    m_basemapLoading.clear();
    m_basemapLoadingPath.clear();
    const QString wanted = m_data ? runBasemapKey(m_project, *m_data) : QString();
    if (!loaded || loaded->key != wanted || (m_basemap && m_basemap->key == wanted)) {
        refreshBasemap(); // an edit made while it loaded wants another one (or none)
        return;
    }
    m_basemap = std::move(loaded);
    m_stages.bump(Stage::Basemap);
    rerun();
}

void Document::publish(std::shared_ptr<const AnalysisRun> run, double ms)
{
    m_run = std::move(run);
    // A published run is the newest request's (older results are dropped), so it was computed from
    // the project and data as they are now.
    m_runStages = m_stages;
    m_lastRerunMs = ms;
    emit analysisUpdated();
    emit rerunFinished(ms);
}

bool Document::waitForRerun(int timeoutMs)
{
    QDeadlineTimer deadline(timeoutMs);
    while (isRerunPending() && !deadline.hasExpired())
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    return !isRerunPending();
}

} // namespace skytrace
