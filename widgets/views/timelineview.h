#pragma once

// TimelineView: truth speed over time with the coloured segment bands (drawn by buildSpeedPlot(),
// as in the exported figure) and the segmentation tools on top of it:
//   - drag a segment boundary (cursor turns into ↔ within a few pixels) to move it; each move is a
//     MoveBoundaryCommand that merges for the whole drag, and the analysis reruns while dragging;
//     a click near a boundary does not move it (it selects, like any click);
//   - a click selects the segment under the pointer and the nearest point in time (linked
//     selection); it never edits;
//   - a double-click, the S key (at the pointer, else at the selected point) or "Split here" in the
//     context menu splits the segment there; message() says what happened and how to undo it;
//   - context menu: model CV/CA/CT, exclude, split, merge with next, delete, renumber;
//   - a drag away from the boundaries selects a time span (linked); a right-click inside it offers
//     the span actions: zoom to the span, split at both ends, set a model for the span (split at both
//     ends, then every segment inside takes the model) — each one undo step (an undo macro);
//   - zoom along time only (PlotNavigation): wheel, Ctrl+drag box, Shift+drag pans, Home or a
//     double-click outside the segments shows the whole flight; the zoom survives reruns; the speed
//     curve is decimated (M4) to the visible range again after each zoom (issue #13).
// Owns its QCustomPlot; every edit goes through the document's undo stack.

#include "document/stagegenerations.h"

#include <QPointer>
#include <QRect>
#include <QWidget>

#include <memory>
#include <optional>

class QCustomPlot;
class QCPItemRect;
class QCPItemStraightLine;
class QMenu;
class QMouseEvent;

namespace skytrace {

class Document;
class PlotNavigation;
class LegendToggle;
class PlotRedecimation;
struct AnalysisRun;
struct SpeedPlotOptions;

class TimelineView : public QWidget
{
    Q_OBJECT

public:
    explicit TimelineView(Document *document, QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }
    void refresh();
    PlotNavigation *navigation() const { return m_navigation; }
    // Re-decimates the speed curve for the visible time range after each zoom or resize.
    PlotRedecimation *redecimation() const { return m_redecimation; }
    // Splits the segment at t (one undo step) and reports it through message(); false if there is
    // no segment at t or a part would be shorter than the minimum.
    bool splitAt(double timeS);
    // Pixels within which a press grabs a boundary.
    static constexpr int kGrabPixels = 5;
    // The hover read-out at a pixel: the segment under it and, within kPointPixels, the nearest
    // point's errors (empty outside the plot or the segments).
    QString toolTipAt(const QPoint &pos) const;
    static constexpr int kPointPixels = 6;

    // The span actions (issue #11 item 14) on [fromS, toS]; each edit is one undo step
    // (document/spanedits.h) and says what it did through message(). False (and a message) if there
    // was nothing to do.
    bool zoomToSpan(double fromS, double toS);
    bool splitAtSpanEnds(double fromS, double toS);
    bool setModelForSpan(double fromS, double toS, int model);
    // The span the last drag selected, while it is the linked selection's span.
    std::optional<std::pair<double, double>> draggedSpan() const;

signals:
    // A line for the status bar ("Split S2 at 59.7 s — Ctrl+Z to undo").
    void message(const QString &text);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    enum class Edge
    {
        None,
        Start,
        End
    };
    struct Grab
    {
        int segment = -1;
        Edge edge = Edge::None;
    };

    void rebuild(bool rescale);
    SpeedPlotOptions plotOptions() const;
    bool showsSameAs(const AnalysisRun &run) const;
    void addHighlights();
    void updateHighlights(bool replot = true);
    Grab boundaryAt(double pixelX) const;
    int segmentAt(double timeS) const;
    int nearestPointAt(double timeS) const;
    void dragTo(double timeS);
    void showContextMenu(const QPoint &pos, const QPoint &globalPos);
    void addSpanActions(QMenu *menu, double fromS, double toS);
    void splitAtCursor();
    void selectAt(double timeS);
    void setModel(int segment, int model);
    void centreOn(int pointIndex);
    bool handleMouse(QEvent *event);
    // A legend entry under the pointer (the band legend, the IMM strip's): its clicks are not
    // gestures; QCustomPlot's legendClick goes to the LegendToggle.
    bool onLegendItem(const QPoint &pos) const;

    Document *m_document;
    QCustomPlot *m_plot;
    PlotNavigation *m_navigation;
    PlotRedecimation *m_redecimation;
    LegendToggle *m_legendToggle;
    bool m_firstBuild = true;
    // The run the plot was last built from and the geometry the labels were laid out for: a rerun
    // that changes neither (a q, r or model-noise edit) leaves the plot as it is.
    std::shared_ptr<const AnalysisRun> m_shownRun;
    StageGenerations m_shownStages; // of m_shownRun
    // The selection's highlights, made by addHighlights(): the span's band and the point's time.
    QPointer<QCPItemRect> m_spanItem;
    QPointer<QCPItemStraightLine> m_pointLine;
    QRect m_shownRect;
    double m_shownRangeLower = 0.0, m_shownRangeUpper = 0.0;
    Grab m_drag;
    bool m_dragMoved = false;
    int m_dragId = 0;
    bool m_selectingSpan = false;
    double m_spanStartS = 0.0;
    std::optional<std::pair<double, double>> m_draggedSpan;
    QPoint m_pressPos;
    std::optional<QPoint> m_hoverPos; // the pointer over the plot, for the S key
};

} // namespace skytrace
