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
// They also draw many scatter symbols on a raster painter as copies of one small image (sprites):
// QPainter::drawEllipse builds, strokes and fills a Bezier path for every symbol, and the ten-hour
// trajectory's 33,600 RF discs were most of its PNG time. The symbol is painted, as QCustomPlot paints
// it, into an image for each of kSpritePhases² sub-pixel offsets, and each point gets the copy of its
// offset at its device position rounded to 1/kSpritePhases px: the same blending, every symbol within
// 1/(2·kSpritePhases) px of where QCustomPlot would draw it. A thread keeps the sprites of the last
// few dozen symbols (the panels and pages of the segment grid share theirs). Vector output, fewer
// than kMinSpriteSymbols symbols, pixmap and custom symbols, symbols without antialiasing and a
// rotating or shearing painter keep QCustomPlot's drawing.
//
// On a vector painter (PDF, SVG) many discs whose pen is their fill's opaque colour are one path of
// circles, filled and stroked once: Qt's PDF engine writes the colour and state again for every
// ellipse (the ten-hour trajectory's 28,800 visible discs were a 12.9 MB content stream) and the SVG
// generator an element with its style each. Overlapping discs of one colour look the same either way.
//
// Builders and views create them instead of QCPGraph / QCPCurve: addGraph() / addCurve() below.

#include "plots/qcpinclude.h"

namespace skytrace {

// Vertices per piece (a piece starts at the previous one's second-to-last vertex).
inline constexpr int kLinePieceVertices = 64;
// Sub-pixel offsets of a sprite along each axis, and the fewest symbols drawn as sprites.
inline constexpr int kSpritePhases = 4;
inline constexpr int kMinSpriteSymbols = 8;

// Draws the symbols at `points` (the painter's coordinates; NaN points skipped) with the painter's
// pen and brush as copies of sprites, and returns true, when that is allowed (see above); false, and
// nothing drawn, otherwise.
bool drawScattersAsSprites(QCPPainter *painter, const QCPScatterStyle &style, const QVector<QPointF> &points);
// Draws the discs at `points` as one path and returns true when that is allowed (see above: a vector
// painter, at least kMinSpriteSymbols discs, an opaque fill and no pen or a solid one of its colour).
bool drawDiscsAsOnePath(QCPPainter *painter, const QCPScatterStyle &style, const QVector<QPointF> &points);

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
    void drawScatterPlot(
        QCPPainter *painter, const QVector<QPointF> &scatters, const QCPScatterStyle &style) const override;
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
    void drawScatterPlot(
        QCPPainter *painter, const QVector<QPointF> &points, const QCPScatterStyle &style) const override;
};

// A PiecewiseGraph / PiecewiseCurve on these axes (owned by their plot, as QCustomPlot::addGraph's).
QCPGraph *addGraph(QCPAxis *key, QCPAxis *value);
QCPCurve *addCurve(QCPAxis *key, QCPAxis *value);

} // namespace skytrace
