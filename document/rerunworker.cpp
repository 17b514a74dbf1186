#include "document/rerunworker.h"

#include <QElapsedTimer>
#include <QMetaObject>

namespace skytrace {

std::shared_ptr<const AnalysisRun> makeAnalysisRun(std::shared_ptr<const Experiment> experiment,
    std::shared_ptr<const PreparedData> data, const Project &project)
{
    auto run = std::make_shared<AnalysisRun>();
    run->result = analyze(*data, project);
    run->project = project;
    run->experiment = std::move(experiment);
    run->data = std::move(data);
    return run;
}

RerunWorker::RerunWorker(QObject *parent)
    : QObject(parent)
    , m_thread([this] { loop(); })
{ }

RerunWorker::~RerunWorker()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
        m_pending.reset();
    }
    m_wake.notify_all();
    m_thread.join();
}

void RerunWorker::request(Job job)
{
    {
        std::lock_guard lock(m_mutex);
        m_pending = std::move(job); // replaces a job that has not started yet
    }
    m_wake.notify_all();
}

bool RerunWorker::isBusy() const
{
    std::lock_guard lock(m_mutex);
    return m_running || m_pending.has_value();
}

void RerunWorker::loop()
{
    for (;;) {
        Job job;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stop || m_pending.has_value(); });
            if (m_stop)
                return;
            job = std::move(*m_pending);
            m_pending.reset();
            m_running = true;
        }
        QElapsedTimer timer;
        timer.start();
        std::shared_ptr<const AnalysisRun> run = makeAnalysisRun(job.experiment, job.data, job.project);
        const double ms = double(timer.nsecsElapsed()) / 1e6;
        {
            std::lock_guard lock(m_mutex);
            m_running = false;
            if (m_stop)
                return;
        }
        const quint64 generation = job.generation;
        QMetaObject::invokeMethod(
            this, [this, run, generation, ms] { emit finished(run, generation, ms); }, Qt::QueuedConnection);
    }
}

} // namespace skytrace
