#pragma once

// TrajectoryView: the trajectory plot of the current analysis (truth, RF estimates with glitches
// marked, EKF tracks, sensors, start/end), drawn by buildTrajectoryPlot() so that it looks like the
// exported figure, plus the interactive layer: zoom/pan with equal scale kept on resize, the truth
// coloured by segment, a click picks the nearest point, and the linked selection (point, time span)
// is highlighted; hovering a point shows its errors, a click on a legend entry hides its layer. Owns its
// QCustomPlot and its actions (toggles shown in the view's context menu); the toggles go back to their
// defaults when another experiment is opened. The long paths are decimated to the view's pixels
// (issue #13) and decimated again, for the visible ranges, after each zoom, pan or resize. Zoom gestures as
// in the other views (PlotNavigation): Home or a double-click away from the points fits the trajectory.
// Shift+drag measures a distance in metres (DistanceMeasure); Escape or a click clears it.

#include "document/stagegenerations.h"
#include "plots/trajectoryplot.h"

#include <QPointer>
#include <QWidget>

#include <memory>
#include <optional>

class QCustomPlot;
class QAction;
class QCPGraph;
class QCPItemLine;
class QCPItemText;

namespace skytrace {

class DistanceMeasure;
class Document;
class LegendToggle;
class MessageBar;
class PlotNavigation;
class PlotRedecimation;
struct AnalysisRun;
struct TrajectoryPlotOptions;

class TrajectoryView : public QWidget
{
    Q_OBJECT

public:
    explicit TrajectoryView(Document *document, QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }
    QList<QAction *> viewActions() const;
    PlotNavigation *navigation() const { return m_navigation; }
    // Re-decimates the truth, EKF and RF curves for the visible ranges after each zoom or resize.
    PlotRedecimation *redecimation() const { return m_redecimation; }

    // Rebuilds from the document's current run and replots now (the live rerun path).
    void refresh();
    void fitAll();
    // Sets the project's basemap to a raster file (one undo step); empty removes it. "Basemap…" in
    // the view's menu asks for the file.
    void setBasemapFile(const QString &path);
    // The hover read-out at a pixel: the nearest RF estimate's errors (empty if none within reach).
    QString toolTipAt(const QPoint &pos) const;
    LegendToggle *legendToggle() const { return m_legendToggle; }
    // The inline message strip above the plot (a basemap that cannot be read).
    MessageBar *messageBar() const { return m_messageBar; }
    DistanceMeasure *distanceMeasure() const { return m_measure; }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void rebuild(bool rescale);
    TrajectoryPlotOptions plotOptions() const;
    void redecimate();
    bool sameStaticContent() const;
    void addSegmentColouring(const AnalysisRun &run);
    void showBasemapProblem(const AnalysisRun &run);
    void addHighlights(const AnalysisRun &run);
    void updateHighlights(bool replot = true);
    int nearestPoint(const QPoint &pixel) const;
    void centreOn(int pointIndex);

    Document *m_document;
    QCustomPlot *m_plot;
    PlotNavigation *m_navigation = nullptr;
    PlotRedecimation *m_redecimation = nullptr;
    LegendToggle *m_legendToggle = nullptr;
    MessageBar *m_messageBar;
    DistanceMeasure *m_measure = nullptr;
    QAction *m_showEkfRaw;
    QAction *m_showEkfClean;
    QAction *m_colourBySegment;
    QAction *m_fit;
    QAction *m_chooseBasemap;
    QAction *m_removeBasemap;
    bool m_firstBuild = true;
    // The stages of the run the static series (truth, RF points, segment colours, sensors, markers,
    // basemap) were drawn from: a rerun that leaves those stages alone redraws only the buffered
    // layer of the EKF curves.
    std::optional<StageGenerations> m_shownStages;
    // What the last build made: the curves a rerun refills, and the selection's highlights
    // (the span's truth, the point's RF and truth markers, its error vector and length).
    TrajectoryCurves m_curves;
    QPointer<QCPCurve> m_spanCurve;
    QPointer<QCPGraph> m_pointMarkers;
    QPointer<QCPItemLine> m_errorVector;
    QPointer<QCPItemText> m_errorLabel;
    QPoint m_pressPos;
};

} // namespace skytrace
