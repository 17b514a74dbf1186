#pragma once

// LoadTask: one background load of an experiment (DESIGN §10: progress and cancel for long imports).
// As a background job (backgroundwork.h: QtConcurrent on backgroundPool(), a QFutureWatcher
// delivering the result) it reads the project file (when given a path), the inputs
// (loadExperiment), prepares them (prepareData) and runs the first analysis, reporting progress
// through a ProgressReporter. The Document creates and starts it (Document::openAsync / loadAsync)
// with the function that installs a result; callers connect to the outcome signals for their part
// (recent files, an error message). Exactly one of succeeded(), failed() or cancelled() is
// emitted, on the GUI thread: succeeded() after the result has been installed, cancelled() at once
// when cancel() is called — the worker then stops at its next block and its result is dropped.
// A failure of any stage (an unreadable file, a prepareData() that pairs nothing) is failed() with
// the Error, which names the file. The task deletes itself once its outcome is out and its job has
// ended; the destructor cancels and waits for the job (quick: readers check the cancel flag per
// block).

#include "analysis/analysisrun.h"
#include "util/expected.h"
#include "util/progress.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace skytrace {

class LoadTask : public QObject
{
    Q_OBJECT

public:
    // What a successful load made, ready to install (the same parts Document::load() builds).
    struct Result
    {
        Project project;
        std::shared_ptr<const Experiment> experiment;
        std::shared_ptr<const PreparedData> data;
        std::shared_ptr<const AnalysisRun> run;
        double analysisMs = 0.0; // time of the first analysis (the document's rerun budget)
        bool markModified = false;
    };
    using Installer = std::function<void(Result &&result)>;

    // The load itself, on the calling thread: the project file at `path` unless `project` is given,
    // its inputs, prepareData and the first analysis. Document::load() uses it synchronously.
    static Expected<Result> run(
        const QString &path, std::optional<Project> project, bool markModified, ProgressReporter &progress);

    // Reads the project file at `path`, then its inputs.
    LoadTask(const QString &path, Installer install, QObject *parent = nullptr);
    // Reads the inputs of `project`; markModified: the installed document starts dirty.
    LoadTask(Project project, bool markModified, Installer install, QObject *parent = nullptr);
    ~LoadTask() override;

    // The file the user asked for (project file, else the truth file), for "Loading <name>…".
    QString name() const { return m_name; }

    void start();
    // Stops the load: emits cancelled() now (unless an outcome is out already).
    void cancel();
    bool isFinished() const { return m_done; } // the outcome has been emitted

    // Tests only: called on the worker thread after each progress report (it may block there to
    // stand in for a slow read; a FIFO no longer can, since readers refuse non-regular files).
    // Set it before a load starts and clear it after the load ended.
    using StageHook = std::function<void(const QString &stage)>;
    static void setStageHookForTesting(StageHook hook);

signals:
    void progress(double fraction, const QString &stage);
    void succeeded();
    void failed(const skytrace::Error &error);
    void cancelled();

private:
    void post(double fraction, const QString &stage); // the reporter's callback, on the worker
    void workerDone();

    QString m_path; // empty when loading m_project
    std::optional<Project> m_project;
    bool m_markModified = false;
    Installer m_install;
    QString m_name;
    ProgressReporter m_progress;
    QFutureWatcher<Expected<Result>> m_watcher; // the job, once started
    bool m_started = false;
    bool m_done = false; // GUI thread: the outcome has been emitted
};

} // namespace skytrace
