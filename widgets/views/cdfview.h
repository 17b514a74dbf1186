#pragma once

// CdfView: the empirical error CDFs (raw RF, clean RF, EKF on raw, EKF on clean, plus the smoother
// curves when the project enables the smoother), drawn by buildCdfPlot() like the exported figure,
// with a legend (a click on an entry hides or shows its curve), an optional logarithmic error axis,
// a hover read-out of every curve's F at the pointer and a marker at the selected point's errors.
// Without paired estimates (a truth-only experiment) it says so in the plot instead.
// Zoom along the error axis only (PlotNavigation); reruns keep it, a new experiment starts unzoomed
// and linear. Unzoomed (the range the view last set itself: the first build, Home, the log axis), a
// rerun shows the new run's automatic range, so that the range follows the data (a filter option
// ticked, the max error moved) and never stays behind it.

#include "document/stagegenerations.h"

#include <QPointer>
#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

class QAction;
class QCustomPlot;
class QCPGraph;
class QCPItemStraightLine;

namespace skytrace {

class Document;
class LegendToggle;
class PlotNavigation;
class PlotRedecimation;
struct AnalysisRun;
struct CdfPlotOptions;

class CdfView : public QWidget
{
    Q_OBJECT

public:
    explicit CdfView(Document *document, QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }
    QAction *logScaleAction() const { return m_logScale; }
    PlotNavigation *navigation() const { return m_navigation; }
    // Re-decimates the curves for the visible error range after each zoom or resize (issue #13).
    PlotRedecimation *redecimation() const { return m_redecimation; }
    void refresh();
    // The message shown instead of the curves when there is nothing to compare (no paired
    // estimates), empty while curves are drawn.
    QString emptyText() const { return m_emptyText; }
    // The hover read-out at a pixel of the plot: the error there and each shown curve's F (empty
    // outside the axis rect).
    QString toolTipAt(const QPoint &pos) const;
    LegendToggle *legendToggle() const { return m_legendToggle; }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void rebuild(bool rescale);
    // A filter edit: the estimator curves refilled and only their layer redrawn. False when the
    // run needs a rebuild (other RF errors, max error, curves or labels). `follow`: the range
    // becomes the run's automatic one.
    bool refillEstimates(const AnalysisRun &run, bool follow);
    CdfPlotOptions plotOptions(const AnalysisRun &run, bool rescale) const;
    // The error range a rescale shows for the run (linear or logarithmic, as the axis is).
    std::pair<double, double> automaticRange(const AnalysisRun &run) const;
    // Whether the error range is other than the one the view last set itself (the user zoomed).
    bool zoomed() const;
    void updateHighlights(bool replot = true);

    Document *m_document;
    QCustomPlot *m_plot;
    QAction *m_logScale;
    QString m_emptyText;
    PlotNavigation *m_navigation;
    PlotRedecimation *m_redecimation;
    LegendToggle *m_legendToggle;
    bool m_firstBuild = true;
    std::pair<double, double> m_automaticRange { 0, 0 }; // the x range the view last set itself
    std::shared_ptr<const AnalysisRun> m_shownRun; // the run the curves were built or refilled for
    StageGenerations m_shownStages; // of m_shownRun
    QPointer<QCPItemStraightLine> m_pointLine;
    std::vector<QPointer<QCPGraph>>
        m_graphs; // what buildCdfPlot made (CdfGraphs) // the selected point's error, made by rebuild()
};

} // namespace skytrace
