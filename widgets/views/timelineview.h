#pragma once

// TimelineView: truth speed over time with the coloured segment bands (drawn by buildSpeedPlot(),
// as in the exported figure) and the segmentation tools on top of it:
//   - drag a segment boundary (cursor turns into ↔ within a few pixels) to move it; each move is a
//     MoveBoundaryCommand that merges for the whole drag, and the analysis reruns while dragging;
//   - click inside a segment to split it there (also "Split here" in the context menu); a click
//     also selects the nearest point in time, Ctrl+click only selects (linked selection);
//   - context menu: model CV/CA/CT, exclude, merge with next, delete;
//   - drag on empty space selects a time span (linked);
//   - wheel zooms the time axis, Shift+drag pans.
// Owns its QCustomPlot; every edit goes through the document's undo stack.

#include <QRect>
#include <QWidget>

#include <memory>

class QCustomPlot;
class QMouseEvent;

namespace skytrace {

class Document;
struct AnalysisRun;

class TimelineView : public QWidget
{
    Q_OBJECT

public:
    explicit TimelineView(Document *document, QWidget *parent = nullptr);

    QCustomPlot *plot() const { return m_plot; }
    void refresh();
    // Pixels within which a press grabs a boundary.
    static constexpr int kGrabPixels = 5;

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
    bool showsSameAs(const AnalysisRun &run) const;
    void addHighlights();
    void updateHighlights(bool replot = true);
    Grab boundaryAt(double pixelX) const;
    int segmentAt(double timeS) const;
    int nearestPointAt(double timeS) const;
    void dragTo(double timeS);
    void showContextMenu(const QPoint &pos, const QPoint &globalPos);
    void splitAt(double timeS);
    void setModel(int segment, int model);
    void centreOn(int pointIndex);
    bool handleMouse(QEvent *event);

    Document *m_document;
    QCustomPlot *m_plot;
    bool m_firstBuild = true;
    // The run the plot was last built from and the geometry the labels were laid out for: a rerun
    // that changes neither (a q, r or model-noise edit) leaves the plot as it is.
    std::shared_ptr<const AnalysisRun> m_shownRun;
    QRect m_shownRect;
    double m_shownRangeLower = 0.0, m_shownRangeUpper = 0.0;
    Grab m_drag;
    int m_dragId = 0;
    bool m_selectingSpan = false;
    double m_spanStartS = 0.0;
    QPoint m_pressPos;
};

} // namespace skytrace
