#include "util/progress.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

// The smallest step worth a callback: a progress bar has no more than a thousand positions.
constexpr double kMinStep = 1e-3;

double clamp01(double f) { return std::isnan(f) ? 0.0 : std::clamp(f, 0.0, 1.0); }

} // namespace

ProgressReporter::ProgressReporter(Callback callback)
    : m_callback(std::move(callback))
{ }

void ProgressReporter::report(double fraction)
{
    emitProgress(m_begin + clamp01(fraction) * (m_end - m_begin));
}

void ProgressReporter::emitProgress(double overall)
{
    overall = std::max(clamp01(overall), m_last);
    const bool stageChanged = m_stage != m_lastStage;
    const bool done = overall == 1.0 && m_last < 1.0;
    if (m_last >= 0.0 && !stageChanged && !done && overall < m_last + kMinStep)
        return;
    m_last = overall;
    m_lastStage = m_stage;
    if (m_callback)
        m_callback(overall, m_stage);
}

ProgressReporter::Range::Range(ProgressReporter *progress, double begin, double end, const QString &stage)
    : m_progress(progress)
{
    if (!m_progress)
        return;
    m_outerBegin = m_progress->m_begin;
    m_outerEnd = m_progress->m_end;
    m_outerStage = m_progress->m_rangeStage;
    const double span = m_outerEnd - m_outerBegin;
    begin = clamp01(begin);
    end = std::max(begin, clamp01(end));
    m_progress->m_begin = m_outerBegin + begin * span;
    m_progress->m_end = m_outerBegin + end * span;
    if (stage.isEmpty())
        return;
    m_progress->m_rangeStage = stage;
    if (stage != m_progress->m_stage) {
        m_progress->m_stage = stage;
        m_progress->emitProgress(m_progress->m_begin);
    }
}

ProgressReporter::Range::~Range()
{
    if (!m_progress)
        return;
    m_progress->m_begin = m_outerBegin;
    m_progress->m_end = m_outerEnd;
    m_progress->m_rangeStage = m_outerStage;
    if (!m_outerStage.isEmpty()) // without a stage of its own, the enclosing range shows the last one
        m_progress->m_stage = m_outerStage;
}

} // namespace skytrace
