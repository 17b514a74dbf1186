#pragma once

// DistanceMeasure: the distance gesture of the trajectory view (issue #11 item 10). Shift+drag with
// the left button draws a line from the press to the pointer and labels it with its length in metres
// in the local frame (east/north, the plot's axes); the line stays after the release until Escape or
// a plain click clears it. It survives rebuilds of the plot (restore() after each one). An event
// filter on the plot, installed after the view's own and PlotNavigation's so that it sees the Shift
// press first (a plain drag still pans, Ctrl+drag still zooms). Owned by the plot.

#include <QObject>
#include <QPointF>

#include <optional>

class QCustomPlot;

namespace skytrace {

class DistanceMeasure : public QObject
{
    Q_OBJECT

public:
    explicit DistanceMeasure(QCustomPlot *plot);

    // The measured segment in plot coordinates (metres), if one is shown.
    std::optional<std::pair<QPointF, QPointF>> measurement() const;
    double lengthM() const; // 0 without a measurement
    QString labelText() const;
    void clear();
    // Draws the measurement again after the plot was cleared and rebuilt (no replot).
    void restore();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void show(bool replot = true);
    QPointF coordsAt(const QPointF &pixel) const;

    QCustomPlot *m_plot;
    std::optional<QPointF> m_from;
    std::optional<QPointF> m_to;
    bool m_dragging = false;
    QPointF m_pressPixel;
};

} // namespace skytrace
