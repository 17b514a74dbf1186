#pragma once

// RerunWorker: runs analyze() off the GUI thread when a rerun would not fit in one frame. At most
// one job runs and at most one waits: a new request replaces a waiting one that has not started
// (the newest edit wins; stale runs are never queued). The running job is a QtConcurrent job on
// backgroundPool() watched by a QFutureWatcher (backgroundwork.h); results come back on the GUI
// thread through finished(), tagged with the request's generation so the document can drop a result
// that an edit has overtaken. GUI thread only. The destructor drops the waiting job and waits for the
// running one; nothing is emitted after it.

#include "analysis/analysisrun.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <optional>

namespace skytrace {

class RerunWorker : public QObject
{
    Q_OBJECT

public:
    struct Job
    {
        std::shared_ptr<const Experiment> experiment;
        std::shared_ptr<const PreparedData> data;
        std::shared_ptr<const RunBasemap> basemap;
        Project project;
        quint64 generation = 0;
    };

    explicit RerunWorker(QObject *parent = nullptr);
    ~RerunWorker() override;

    void request(Job job);
    // A job runs or waits (its finished() has not been emitted yet).
    bool isBusy() const { return m_running || m_pending.has_value(); }

signals:
    // On the GUI thread. ms = time spent in analyze() and building the run.
    void finished(std::shared_ptr<const AnalysisRun> run, quint64 generation, double ms);

private:
    struct Outcome
    {
        std::shared_ptr<const AnalysisRun> run;
        quint64 generation = 0;
        double ms = 0.0;
    };

    void startJob(Job job);
    void jobFinished();

    QFutureWatcher<Outcome> m_watcher;
    std::optional<Job> m_pending;
    bool m_running = false;
};

} // namespace skytrace
