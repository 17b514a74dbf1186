#include "document/document.h"

#include "document/rerunworker.h"

#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QUndoStack>

namespace skytrace {

Document::Document(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this))
    , m_selection(new LinkedSelection(this))
    , m_worker(new RerunWorker(this))
{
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
    if (auto problem = project.validateSegments())
        return makeError(*problem, project.filePath);
    Expected<Experiment> experiment = loadExperiment(project);
    if (!experiment)
        return experiment.error();
    Expected<PreparedData> data = prepareData(*experiment, project);
    if (!data)
        return data.error();

    QElapsedTimer timer;
    timer.start();
    m_project = std::move(project);
    m_experiment = std::make_shared<const Experiment>(std::move(*experiment));
    m_data = std::make_shared<const PreparedData>(std::move(*data));
    auto run = makeAnalysisRun(*m_experiment, *m_data, m_project);
    m_requested = m_published = m_requested + 1;
    m_forcedModified = markModified;
    m_undoStack->clear();
    m_selection->clear();
    m_run = std::move(run);
    m_lastRerunMs = double(timer.nsecsElapsed()) / 1e6;
    emit projectReplaced();
    emit filePathChanged();
    emit projectChanged();
    emit segmentsChanged();
    emit analysisUpdated();
    emit modifiedChanged(isModified());
    emit rerunFinished(m_lastRerunMs);
    return Ok {};
}

Status Document::save()
{
    if (m_project.filePath.isEmpty())
        return makeError(tr("the project has no file name yet; use Save As"));
    return saveAs(m_project.filePath);
}

Status Document::saveAs(const QString &path)
{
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

void Document::setSegment(int index, const Segment &segment)
{
    m_project.segments.at(std::size_t(index)) = segment;
    emit segmentsChanged();
    edited();
}

void Document::setSegments(const std::vector<std::pair<int, Segment>> &changes)
{
    for (const auto &[index, segment] : changes)
        m_project.segments.at(std::size_t(index)) = segment;
    emit segmentsChanged();
    edited();
}

void Document::insertSegment(int index, const Segment &segment)
{
    m_project.segments.insert(m_project.segments.begin() + index, segment);
    emit segmentsChanged();
    edited();
}

void Document::spliceSegments(int first, int count, const std::vector<Segment> &replacement)
{
    auto &segments = m_project.segments;
    segments.erase(segments.begin() + first, segments.begin() + first + count);
    segments.insert(segments.begin() + first, replacement.begin(), replacement.end());
    emit segmentsChanged();
    edited();
}

void Document::removeSegment(int index)
{
    m_project.segments.erase(m_project.segments.begin() + index);
    emit segmentsChanged();
    edited();
}

void Document::setMaxError(double maxErrorM)
{
    m_project.maxErrorM = maxErrorM;
    edited();
}

void Document::setAlignment(const AlignmentSettings &alignment)
{
    m_project.alignment = alignment;
    edited(true);
}

void Document::setFilterConfig(const FilterConfig &filter)
{
    m_project.filter = filter;
    edited();
}

void Document::edited(bool reprepare)
{
    emit projectChanged();
    if (!m_experiment)
        return;
    if (reprepare) {
        Expected<PreparedData> data = prepareData(*m_experiment, m_project);
        // An alignment that pairs nothing keeps the previous pairing; the warning shows why.
        if (data)
            m_data = std::make_shared<const PreparedData>(std::move(*data));
    }
    const quint64 generation = ++m_requested;
    if (m_lastRerunMs <= m_syncBudgetMs && m_published + 1 == generation) {
        QElapsedTimer timer;
        timer.start();
        auto run = makeAnalysisRun(*m_experiment, *m_data, m_project);
        m_published = generation;
        publish(std::move(run), double(timer.nsecsElapsed()) / 1e6);
        return;
    }
    m_worker->request({ m_experiment, m_data, m_project, generation });
}

void Document::publish(std::shared_ptr<const AnalysisRun> run, double ms)
{
    m_run = std::move(run);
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
