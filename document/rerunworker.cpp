#include "document/rerunworker.h"

#include "document/backgroundwork.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace skytrace {

RerunWorker::RerunWorker(QObject *parent)
    : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcherBase::finished, this, &RerunWorker::jobFinished);
}

RerunWorker::~RerunWorker()
{
    m_pending.reset();
    m_watcher.disconnect(this);
    if (m_running) // never wait on a future whose result was taken: takeResult() resets it
        m_watcher.waitForFinished();
}

void RerunWorker::request(Job job)
{
    if (m_running)
        m_pending = std::move(job); // replaces a job that has not started yet
    else
        startJob(std::move(job));
}

void RerunWorker::startJob(Job job)
{
    m_running = true;
    // The job owns its inputs (shared, immutable) and touches nothing of the worker.
    m_watcher.setFuture(QtConcurrent::run(backgroundPool(), [job = std::move(job)] {
        QElapsedTimer timer;
        timer.start();
        Outcome outcome;
        outcome.run = std::make_shared<const AnalysisRun>(
            makeAnalysisRun(job.experiment, job.data, job.basemap, job.project));
        outcome.ms = double(timer.nsecsElapsed()) / 1e6;
        outcome.generation = job.generation;
        return outcome;
    }));
}

void RerunWorker::jobFinished()
{
    Outcome outcome = m_watcher.result();
    m_running = false;
    if (m_pending) { // the next one starts before the result is handed on
        Job next = std::move(*m_pending);
        m_pending.reset();
        startJob(std::move(next));
    }
    emit finished(std::move(outcome.run), outcome.generation, outcome.ms);
}

} // namespace skytrace
