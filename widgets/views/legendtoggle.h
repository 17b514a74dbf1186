#pragma once

// Clicking a legend entry hides or shows its curve (issue #11 item 10), as in MATLAB figure windows
// and PlotJuggler. The hidden curves are remembered by objectName, so that they stay hidden when the
// view rebuilds its plot (apply() after each build); clear() when another experiment is opened.
// Entries of plottables without an objectName (swatches, helpers) are left alone.

#include <QObject>
#include <QSet>
#include <QString>

class QCustomPlot;

namespace skytrace {

class LegendToggle : public QObject
{
    Q_OBJECT
public:
    explicit LegendToggle(QCustomPlot *plot);

    void apply(); // hides the remembered curves of the freshly built plot and greys their entries
    void clear();
    void toggle(const QString &objectName);
    bool isHidden(const QString &objectName) const { return m_hidden.contains(objectName); }

signals:
    void toggled(const QString &objectName, bool hidden);

private:
    QCustomPlot *m_plot;
    QSet<QString> m_hidden;
};

} // namespace skytrace
