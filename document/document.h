#pragma once

// Document: one open experiment — the Project being edited, the latest AnalysisRun of it and the
// QUndoStack of every edit (CONVENTIONS: one document, one undo stack). Views and panels read
// project() and run() and listen to analysisUpdated(); they never change the project directly but
// push undo commands, whose redo()/undo() call the mutators below. Every mutation reruns the cheap
// analysis stage (analyze()) — synchronously when the last run fitted in a frame, otherwise in a
// RerunWorker where the newest edit wins. Changes of the alignment also redo prepareData(); only
// open()/load() and their background versions read files. A failed open()/load() leaves the document
// exactly as it was. The basemap (AnalysisRun::basemap) is read off the GUI thread: by the load, and
// after a basemap or data edit by a background job, whose result is published with a rerun (until
// then the runs have none). openAsync()/loadAsync() do the reading, preparing and first analysis in a
// LoadTask on a worker thread while the open project stays usable; a successful one installs its
// result exactly as load() does (same signals), a failed or cancelled one changes nothing. One
// background load at a time: a new one — or a successful open()/load() — cancels the running one.

#include "analysis/analysisrun.h"
#include "document/linkedselection.h"
#include "document/loadtask.h"
#include "document/stagegenerations.h"
#include "util/expected.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>

#include <memory>

class QUndoStack;

namespace skytrace {

class RerunWorker;

// The RF side of an experiment — the estimates and sensors inputs of the project and what was read
// from them — so that it can be swapped as one edit (simulated estimates, and undoing them).
struct RfInputs
{
    InputSpec estimates; // path empty: none (truth only)
    InputSpec sensorsFile;
    std::vector<Sensor> inlineSensors;
    std::vector<QJsonObject> inlineSensorsExtra; // their unknown keys (Project::inlineSensorsExtra)
    bool sensorsInline = false;
    Track estimatesTrack;
    std::vector<Sensor> sensors;
    ReadReport estimatesReport;
    ReadReport sensorsReport;
};

// Where the project's input files are (empty: none, or inline sensors): what Save changes when it
// copies simulated inputs out of the temporary folder.
struct InputPaths
{
    QString truth;
    QString estimates;
    QString sensors;
    friend bool operator==(const InputPaths &, const InputPaths &) = default;
};

class Document : public QObject
{
    Q_OBJECT

public:
    explicit Document(QObject *parent = nullptr);
    ~Document() override;

    // Reads the project file and its inputs and analyses them; on error nothing changes.
    Status open(const QString &path);
    // Replaces the project (import dialog, crash recovery): reads its inputs; on error nothing changes.
    // markModified: the document starts dirty (it has not been saved as it is).
    Status load(Project project, bool markModified = false);
    // The same in the background (see the class comment). The returned task (owned by the document,
    // gone after its outcome) emits the outcome of this load only; connect to it right away.
    LoadTask *openAsync(const QString &path);
    LoadTask *loadAsync(Project project, bool markModified = false);
    // A new experiment from the import dialog: loadAsync(project, true), then, once installed,
    // addWholeFlightSegment() (a new experiment starts as one CV segment over the whole flight).
    LoadTask *importAsync(Project project);
    // With no segment yet and a truth: one CV segment "S1" over the whole flight, as one undo step
    // ("Whole flight as S1"). Returns whether it added it.
    bool addWholeFlightSegment();
    // Stops the running background load (loadCancelled() at once); nothing changes.
    void cancelLoad();
    bool isLoading() const { return m_loading != nullptr; }
    // Writes the project file. Inputs that "Simulate RF estimates…" wrote into its temporary folder
    // (sim::temporarySimulationFolder(), used while the project had no file) are first copied into
    // "<project name>-simulated" beside the project file and the project pointed at the copies — one
    // undo step (SetInputPathsCommand) — so that the saved project never depends on the temporary
    // folder. On a failed copy nothing is saved or changed.
    Status save();
    Status saveAs(const QString &path);

    bool hasProject() const { return m_run != nullptr; }
    const Project &project() const { return m_project; }
    // The latest finished analysis; lags project() while a background rerun is pending.
    std::shared_ptr<const AnalysisRun> run() const { return m_run; }
    // The generations of the stages run() was computed from (stagegenerations.h): what a view
    // compares with those of the run it drew to know what to redraw.
    const StageGenerations &runStages() const { return m_runStages; }
    // The generations of the project and data as they are now (every edit bumps one).
    const StageGenerations &stages() const { return m_stages; }
    QUndoStack *undoStack() const { return m_undoStack; }
    LinkedSelection *selection() const { return m_selection; }
    QString filePath() const { return m_project.filePath; }
    QString displayName() const { return m_project.displayName(); }
    bool isModified() const;

    // A fresh Segment::id for a segment an undo command creates (install() numbers the loaded ones;
    // a segment handed to a mutator with id 0 gets one there).
    quint64 newSegmentId() { return ++m_lastSegmentId; }

    // Mutators for the undo commands (each reruns the analysis).
    void setSegment(int index, const Segment &segment);
    // Several segments at once, with one rerun (a boundary between two segments moves both).
    void setSegments(const std::vector<std::pair<int, Segment>> &changes);
    void insertSegment(int index, const Segment &segment);
    // Replaces segments [first, first + count) by `replacement` (split, merge), with one rerun.
    void spliceSegments(int first, int count, const std::vector<Segment> &replacement);
    void removeSegment(int index);
    void setMaxError(double maxErrorM);
    void setAlignment(const AlignmentSettings &alignment);
    void setFilterConfig(const FilterConfig &filter);
    void setBasemap(const std::optional<BasemapSpec> &basemap);
    // The estimates and sensors now, and replacing them (re-prepares: the frame origin follows the
    // sensors; views refit and the selection is cleared as for a new experiment).
    RfInputs rfInputs() const;
    void setRfInputs(const RfInputs &inputs);
    // The input files' paths now, and pointing the project at other files of the same content
    // (copies): no stage changes, nothing is read again; the rerun carries the new paths.
    InputPaths inputPaths() const;
    void setInputPaths(const InputPaths &paths);

    // Reruns above this many milliseconds go to the worker (default: half a 60 Hz frame).
    void setSyncBudgetMs(double ms) { m_syncBudgetMs = ms; }
    double lastRerunMs() const { return m_lastRerunMs; }
    // Why the last alignment edit could not re-pair the data (prepareData() failed, e.g. it pairs
    // nothing), when it could not: the run then still shows the previous pairing, and the status bar
    // says so (preparationProblemChanged()). A failing prepareData() during a load is the load's
    // Error instead (loadFailed(), LoadTask::failed(), open()/load()'s Status).
    const std::optional<Error> &preparationProblem() const { return m_preparationProblem; }
    // The path of the basemap a background job is reading (its run follows), empty when none is.
    QString basemapLoading() const { return m_basemapLoadingPath; }
    // A rerun is on its way: an edit's, or the one that will follow a basemap being loaded.
    bool isRerunPending() const { return m_requested != m_published || !m_basemapLoading.isEmpty(); }
    // Blocks (spinning the event loop) until no rerun is pending; for tests and the benchmark.
    bool waitForRerun(int timeoutMs = 10000);
    // The data of the current inputs (for "estimate from truth").
    std::shared_ptr<const PreparedData> preparedData() const { return m_data; }

signals:
    void projectChanged(); // any edit of the project (before its rerun finishes)
    void segmentsChanged(); // segments inserted, removed or edited
    void analysisUpdated(); // run() is new
    void projectReplaced(); // open()/load(): a different experiment (views rescale, selection cleared)
    void filePathChanged();
    void modifiedChanged(bool modified);
    void rerunFinished(double ms);
    // preparationProblem() appeared, changed or went away (before the rerun of that edit).
    void preparationProblemChanged();
    // Background loads: started (name = the file asked for), progress (overall fraction in [0, 1],
    // never decreasing; the stage, e.g. "Reading truth.csv"), then exactly one of the outcomes.
    void loadStarted(const QString &name);
    void loadProgress(double fraction, const QString &stage);
    void loadSucceeded(); // after the signals of the installation (those of load())
    void loadFailed(const skytrace::Error &error);
    void loadCancelled();

private:
    LoadTask *startLoad(LoadTask *task);
    void install(LoadTask::Result &&result);
    void segmentsEdited();
    // Save's first step (see save()): the simulated inputs copied beside `projectPath`, one undo step.
    Status keepSimulatedInputs(const QString &projectPath);
    // A mutation of `stage` (Stage::Data re-prepares the data): its generation bumped, then a rerun.
    void edited(Stage stage);
    // A segment edit touches the segmentation, or only a segment's q or r.
    static Stage stageOf(const Segment &before, const Segment &after);
    // analyze() of the project as it is now, synchronously or on the worker (class comment).
    void rerun();
    void publish(std::shared_ptr<const AnalysisRun> run, double ms);
    // Brings m_basemap in line with the project and data: kept while its key still holds, else dropped
    // and loaded again in a background job whose arrival is a Stage::Basemap change and a rerun.
    void refreshBasemap();
    void basemapLoaded();

    Project m_project;
    std::shared_ptr<const Experiment> m_experiment;
    std::shared_ptr<const PreparedData> m_data;
    std::shared_ptr<const AnalysisRun> m_run;
    QUndoStack *m_undoStack = nullptr;
    LinkedSelection *m_selection = nullptr;
    RerunWorker *m_worker = nullptr;
    std::shared_ptr<const RunBasemap> m_basemap; // of m_project and m_data, or null (none, or loading)
    QFutureWatcher<std::shared_ptr<const RunBasemap>> *m_basemapWatcher = nullptr;
    QString m_basemapLoading; // the key of the basemap being loaded, empty if none
    QString m_basemapLoadingPath; // and its file
    QPointer<LoadTask> m_loading; // the running background load, if any
    bool m_forcedModified = false;
    double m_syncBudgetMs = 8.0;
    double m_lastRerunMs = 0.0;
    std::optional<Error> m_preparationProblem;
    StageGenerations m_stages; // of m_project and m_data
    StageGenerations m_runStages; // of m_run
    quint64 m_requested = 0;
    quint64 m_published = 0;
    quint64 m_lastSegmentId = 0;
};

} // namespace skytrace
