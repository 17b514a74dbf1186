#include "views/plotredecimation.h"

#include "plots/qcpinclude.h"

namespace skytrace {

PlotRedecimation::PlotRedecimation(QCustomPlot *plot, std::function<void()> redecimate)
    : QObject(plot)
    , m_plot(plot)
    , m_redecimate(std::move(redecimate))
{
    m_timer.setSingleShot(true);
    m_timer.setInterval(kIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &PlotRedecimation::flush);
    // A resize changes the pixels per metre (second) as much as a zoom does.
    connect(m_plot, &QCustomPlot::afterLayout, this, &PlotRedecimation::schedule);
}

void PlotRedecimation::attach()
{
    for (const QMetaObject::Connection &c : std::as_const(m_connections))
        disconnect(c);
    m_connections.clear();
    for (QCPAxis *axis : { m_plot->xAxis, m_plot->yAxis })
        if (axis)
            m_connections << connect(
                axis, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this, &PlotRedecimation::schedule);
    markDecimated();
}

void PlotRedecimation::markDecimated()
{
    m_decimated = shown();
    m_timer.stop();
}

PlotRedecimation::Shown PlotRedecimation::shown() const
{
    Shown s;
    if (m_plot->xAxis) {
        s.xLower = m_plot->xAxis->range().lower;
        s.xUpper = m_plot->xAxis->range().upper;
    }
    if (m_plot->yAxis) {
        s.yLower = m_plot->yAxis->range().lower;
        s.yUpper = m_plot->yAxis->range().upper;
    }
    if (QCPAxisRect *rect = m_plot->axisRect())
        s.rect = rect->rect();
    return s;
}

void PlotRedecimation::schedule()
{
    if (!m_timer.isActive() && !(shown() == m_decimated))
        m_timer.start();
}

void PlotRedecimation::flush()
{
    m_timer.stop();
    const Shown now = shown();
    if (now == m_decimated)
        return;
    m_decimated = now;
    ++m_count;
    if (m_redecimate)
        m_redecimate();
}

} // namespace skytrace
