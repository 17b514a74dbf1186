#pragma once

// PlotRedecimation: keeps a view's decimated polylines (plots/plotdecimation.h, issue #13) matched to
// what it shows. When the axis ranges or the axis rect's size change (zoom, pan, resize), it calls the
// view's re-decimation once the changes settle (coalesced by a short timer, so a drag re-decimates
// at most every kIntervalMs and the wheel's steps only once), and only if ranges or size differ from
// those the curves were last decimated for. A child of the plot; the view calls attach() after each
// build (the builders may replace the axes) and markDecimated() when a build decimated itself.

#include <QObject>
#include <QRect>
#include <QTimer>

#include <functional>

class QCustomPlot;
class QCPRange;

namespace skytrace {

class PlotRedecimation : public QObject
{
    Q_OBJECT

public:
    static constexpr int kIntervalMs = 40;

    PlotRedecimation(QCustomPlot *plot, std::function<void()> redecimate);

    // Follows the plot's current xAxis and yAxis (after a build) and notes the curves as decimated
    // for what the plot shows now.
    void attach();
    void markDecimated();
    // Re-decimates now if what the plot shows changed (tests, and before a replot that must be exact).
    void flush();
    bool pending() const { return m_timer.isActive(); }
    // How often the view's re-decimation ran (tests).
    int count() const { return m_count; }

private:
    struct Shown
    {
        double xLower = 0, xUpper = 0, yLower = 0, yUpper = 0;
        QRect rect;
        bool operator==(const Shown &) const = default;
    };
    Shown shown() const;
    void schedule();

    QCustomPlot *m_plot;
    std::function<void()> m_redecimate;
    QTimer m_timer;
    Shown m_decimated;
    QList<QMetaObject::Connection> m_connections;
    int m_count = 0;
};

} // namespace skytrace
