#pragma once

// RerunWorker: runs analyze() off the GUI thread when a rerun would not fit in one frame. It holds
// at most one pending job: a new request replaces a pending one that has not started (the newest edit
// wins; stale runs are never queued). Results come back on the GUI thread through finished(), tagged
// with the request's generation so the document can drop a result that an edit has overtaken.
// The worker thread is joined in the destructor.

#include "analysis/analysisrun.h"

#include <QObject>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace skytrace {

class RerunWorker : public QObject
{
    Q_OBJECT

public:
    struct Job
    {
        std::shared_ptr<const Experiment> experiment;
        std::shared_ptr<const PreparedData> data;
        Project project;
        quint64 generation = 0;
    };

    explicit RerunWorker(QObject *parent = nullptr);
    ~RerunWorker() override;

    void request(Job job);
    bool isBusy() const;

signals:
    // On the GUI thread. ms = time spent in analyze() and building the run.
    void finished(std::shared_ptr<const AnalysisRun> run, quint64 generation, double ms);

private:
    void loop();

    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<Job> m_pending;
    bool m_running = false;
    bool m_stop = false;
    std::thread m_thread;
};

// The one place that assembles a run from its parts (shared by the worker and the synchronous path).
// The inputs are shared with the new run, never copied.
std::shared_ptr<const AnalysisRun> makeAnalysisRun(std::shared_ptr<const Experiment> experiment,
    std::shared_ptr<const PreparedData> data, const Project &project);

} // namespace skytrace
