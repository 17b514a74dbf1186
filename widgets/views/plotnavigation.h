#pragma once

// PlotNavigation: the zoom gestures the three views share, on top of QCustomPlot's wheel zoom and
// drag pan: both restricted to the view's axes (the timeline zooms time only, the CDF error only,
// the trajectory both), Ctrl+drag zooms to a box along the same axes, and Home or a double-click on
// empty plot area shows everything again. The view says what "everything" is (the reset callback)
// and where the plot is not empty (a double-click there is the view's, e.g. the timeline's split).
// A child of the plot; it filters the plot's events before the view's own filter sees them.

#include <QObject>
#include <QPoint>

#include <functional>

class QCustomPlot;
class QMouseEvent;
class QRect;

namespace skytrace {

class PlotNavigation : public QObject
{
    Q_OBJECT

public:
    PlotNavigation(QCustomPlot *plot, Qt::Orientations zoom, std::function<void()> reset);

    // Where a double-click belongs to the view rather than resetting the zoom (default: nowhere).
    void setOccupiedAt(std::function<bool(const QPoint &)> occupied) { m_occupied = std::move(occupied); }
    // Applies the zoom and drag orientations to the plot's axis rect again: call it after a builder
    // replaced the axis rect (the first build, another layout).
    void apply();
    void resetView();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void zoomToBox(const QRect &rect);

    QCustomPlot *m_plot;
    Qt::Orientations m_zoom;
    std::function<void()> m_reset;
    std::function<bool(const QPoint &)> m_occupied;
};

} // namespace skytrace
