#pragma once

// TuneJob: Tune this segment / Tune all off the GUI thread (issue #30: they ran synchronously behind
// a wait cursor, seconds on a long flight with the window frozen). The background idiom
// (backgroundwork.h): a QtConcurrent job on backgroundPool() over immutable inputs (the prepared
// data, a copy of the project), its QFutureWatcher owned here. The segments are fitted one after
// another (analysis/tuning.h, tuneSegment); after each, progress() is posted to the GUI thread and
// the cancel flag is checked. Exactly one of finished() or cancelled() follows, on the GUI thread.
// The fits are of the project as it was when the job was made: the caller applies them only if no
// edit came since (isStale: the document's stage generations moved). The destructor cancels and waits for the
// job.

#include "analysis/prepareddata.h"
#include "analysis/tuning.h"
#include "document/stagegenerations.h"
#include "project/project.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <vector>

namespace skytrace {

class TuneJob : public QObject
{
    Q_OBJECT

public:
    // Fits `segments` (indices into project.segments, in that order).
    // `stages`: the document's generations for this project and data (Document::stages()).
    TuneJob(std::shared_ptr<const PreparedData> data, Project project, StageGenerations stages,
        std::vector<int> segments, TuningOptions options, QObject *parent = nullptr);
    ~TuneJob() override;

    void start();
    void cancel();
    bool isRunning() const { return m_running; }
    const Project &project() const { return m_project; }
    const TuningOptions &options() const { return m_options; }
    int segmentCount() const { return int(m_segments.size()); }
    // Whether an edit came since the job was made (its fits no longer describe the project).
    bool isStale(const StageGenerations &now) const { return !(now == m_stages); }

signals:
    // After each segment: how many are done, of how many, and the one just fitted.
    void progress(int done, int total, const QString &segmentName);
    // The fits, in the order of the segments asked for.
    void finished(const std::vector<SegmentTuning> &fits);
    void cancelled();

private:
    std::shared_ptr<const PreparedData> m_data;
    Project m_project;
    StageGenerations m_stages;
    std::vector<int> m_segments;
    TuningOptions m_options;
    std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
    QFutureWatcher<std::vector<SegmentTuning>> m_watcher;
    bool m_running = false;
};

} // namespace skytrace
