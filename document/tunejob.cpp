#include "document/tunejob.h"

#include "document/backgroundwork.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

namespace skytrace {

TuneJob::TuneJob(std::shared_ptr<const PreparedData> data, Project project, StageGenerations stages,
    std::vector<int> segments, TuningOptions options, QObject *parent)
    : QObject(parent)
    , m_data(std::move(data))
    , m_project(std::move(project))
    , m_stages(stages)
    , m_segments(std::move(segments))
    , m_options(options)
{
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        m_running = false;
        if (*m_cancel) {
            emit cancelled();
            return;
        }
        emit finished(m_watcher.result());
    });
}

TuneJob::~TuneJob()
{
    *m_cancel = true;
    m_watcher.disconnect(this);
    if (m_running)
        m_watcher.waitForFinished();
}

void TuneJob::start()
{
    if (m_running || !m_data)
        return;
    m_running = true;
    QPointer<TuneJob> self(this);
    m_watcher.setFuture(QtConcurrent::run(backgroundPool(),
        [self, data = m_data, project = m_project, segments = m_segments, options = m_options,
            cancel = m_cancel]() {
            std::vector<SegmentTuning> fits;
            fits.reserve(segments.size());
            for (const int index : segments) {
                if (*cancel)
                    break;
                fits.push_back(tuneSegment(*data, project, index, options));
                const QString name = project.segments[std::size_t(index)].name;
                const int done = int(fits.size()), total = int(segments.size());
                // Posted to the GUI thread; dropped there if the job is gone by then.
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, done, total, name] {
                        if (self)
                            emit self->progress(done, total, name);
                    },
                    Qt::QueuedConnection);
            }
            return fits;
        }));
}

void TuneJob::cancel() { *m_cancel = true; }

} // namespace skytrace
