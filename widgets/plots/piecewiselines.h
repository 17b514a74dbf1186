#pragma once

// Line plottables that stroke long lines in pieces on raster painters (issue #13).
//
// QCustomPlot strokes a graph's or curve's line as one QPainter::drawPolyline. Qt's raster engine
// fills the stroke of a long, self-crossing polyline — a decimated curve's per-pixel-column min/max
// zig-zag is exactly that — in time that grows far faster than its length: 8,000 vertices at 4.5 px
// take 620 ms to paint, the same vertices in pieces of 64 (each sharing its first vertex with the
// previous piece's last) 29 ms. The exported speed figure of a one-hour flight spent 70 % of its PNG
// time in that one call. These plottables draw an opaque solid line in such pieces on a raster
// painter; vector output (PDF, SVG: one path in the file, which viewers draw well), dashed lines
// (a piece would restart the dash pattern) and translucent ones (what pieces share would be painted
// twice) keep QCustomPlot's one polyline. Pieces overlap by one segment and end flat, so that every
// join is drawn as the polyline draws it; only the antialiased fringe of the shared segments is
// blended twice (tst_decimatedplots compares the figures with the single-polyline ones).
//
// Builders and views create them instead of QCPGraph / QCPCurve: addGraph() / addCurve() below.

#include "plots/qcpinclude.h"

namespace skytrace {

// Vertices per piece (a piece starts at the previous one's second-to-last vertex).
inline constexpr int kLinePieceVertices = 64;

// Whether a line drawn with this painter's pen may be drawn in pieces (see above).
bool drawsLineInPieces(const QCPPainter *painter);
// Draws `lines` as QCustomPlot's drawPolyline does (NaN and inf vertices break the line), in pieces
// of at most kLinePieceVertices vertices.
void drawPolylineInPieces(QCPPainter *painter, const QVector<QPointF> &lines);

class PiecewiseGraph : public QCPGraph
{
public:
    using QCPGraph::QCPGraph;
    // For drawLine (piecewiselines.cpp): the protected parts of QCustomPlot it calls.
    void applyAntialiasing(QCPPainter *painter) const { applyDefaultAntialiasingHint(painter); }
    void drawWholePolyline(QCPPainter *painter, const QVector<QPointF> &lines) const
    {
        drawPolyline(painter, lines);
    }

protected:
    void drawLinePlot(QCPPainter *painter, const QVector<QPointF> &lines) const override;
};

class PiecewiseCurve : public QCPCurve
{
public:
    using QCPCurve::QCPCurve;
    // For drawLine (piecewiselines.cpp): the protected parts of QCustomPlot it calls.
    void applyAntialiasing(QCPPainter *painter) const { applyDefaultAntialiasingHint(painter); }
    void drawWholePolyline(QCPPainter *painter, const QVector<QPointF> &lines) const
    {
        drawPolyline(painter, lines);
    }

protected:
    void drawCurveLine(QCPPainter *painter, const QVector<QPointF> &lines) const override;
};

// A PiecewiseGraph / PiecewiseCurve on these axes (owned by their plot, as QCustomPlot::addGraph's).
QCPGraph *addGraph(QCPAxis *key, QCPAxis *value);
QCPCurve *addCurve(QCPAxis *key, QCPAxis *value);

} // namespace skytrace
