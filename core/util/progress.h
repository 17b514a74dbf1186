#pragma once

// ProgressReporter: how far a long read has got, and whether the user wants it stopped. The worker
// that reads (loadExperiment, the readers) calls report() with the fraction done of what it is doing
// and polls isCancelled() at the same places; any thread may call cancel(). Ranges nest: a caller
// that does several things maps each into a part of its own range with a Range (truth file 0–0.6,
// estimates 0.6–0.9, ...), so a reader only ever reports 0..1 of its own file.
// The callback runs on the reporting thread, only when the overall fraction has grown by at least
// 1/1000 or the stage text has changed, so reporting per block or per few thousand features costs
// nothing measurable. Overall fractions passed to it never decrease and stay in [0, 1].
// Not copyable; the caller owns it and keeps it alive while the work runs. Readers never keep it.
// report(), Range and the callback belong to one (the working) thread; only cancel() and
// isCancelled() may be used from others.

#include <QString>

#include <atomic>
#include <functional>

namespace skytrace {

class ProgressReporter
{
public:
    using Callback = std::function<void(double fraction, const QString &stage)>;

    explicit ProgressReporter(Callback callback = {});
    ProgressReporter(const ProgressReporter &) = delete;
    ProgressReporter &operator=(const ProgressReporter &) = delete;

    // `fraction` (clamped to [0, 1]) of the current range is done.
    void report(double fraction);
    // The current range is done (report(1.0)).
    void finish() { report(1.0); }

    // Any thread. Readers notice it at their next report and end with cancelledError().
    void cancel() noexcept { m_cancelled.store(true, std::memory_order_relaxed); }
    bool isCancelled() const noexcept { return m_cancelled.load(std::memory_order_relaxed); }

    double fraction() const noexcept { return m_last < 0.0 ? 0.0 : m_last; } // the last reported
    const QString &stage() const noexcept { return m_stage; }

    // For code that may run without a reporter.
    static bool isCancelled(const ProgressReporter *progress) noexcept
    {
        return progress && progress->isCancelled();
    }

    // While it lives, fractions reported map into [begin, end] of the enclosing range, under `stage`
    // (empty = keep the enclosing stage). Reports its start at once when the stage changes. The
    // destructor restores the enclosing range, and the enclosing stage unless that is empty (then
    // the last stage stays). A null reporter makes it a no-op.
    class Range
    {
    public:
        Range(ProgressReporter *progress, double begin, double end, const QString &stage = {});
        ~Range();
        Range(const Range &) = delete;
        Range &operator=(const Range &) = delete;

    private:
        ProgressReporter *m_progress;
        double m_outerBegin = 0.0;
        double m_outerEnd = 1.0;
        QString m_outerStage;
    };

private:
    void emitProgress(double overall);

    Callback m_callback;
    std::atomic<bool> m_cancelled { false };
    double m_begin = 0.0; // the current range, in overall fractions
    double m_end = 1.0;
    QString m_stage; // shown: the innermost range's stage, or the last one shown
    QString m_rangeStage; // the stage the enclosing ranges declared (empty: none)
    double m_last = -1.0; // the last overall fraction passed to the callback
    QString m_lastStage;
};

} // namespace skytrace
