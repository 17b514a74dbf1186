#include "plots/piecewiselines.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

bool isBreak(const QPointF &p) { return !std::isfinite(p.x()) || !std::isfinite(p.y()); }

// QCustomPlot's own rule (QCPAbstractPlottable1D::drawPolyline): on a raster painter a 1 px pen is
// drawn cosmetic, which Qt 6 paints much faster and which looks the same.
void cosmeticOnRaster(QCPPainter *painter)
{
    if (!painter->modes().testFlag(QCPPainter::pmVectorized) && qFuzzyCompare(painter->pen().widthF(), 1.0)) {
        QPen pen = painter->pen();
        pen.setWidth(0);
        painter->setPen(pen);
    }
}

bool visiblePen(const QCPPainter *painter)
{
    return painter->pen().style() != Qt::NoPen && painter->pen().color().alpha() != 0;
}

} // namespace

bool drawsLineInPieces(const QCPPainter *painter)
{
    const QPen &pen = painter->pen();
    return !painter->modes().testFlag(QCPPainter::pmVectorized) && pen.style() == Qt::SolidLine
        && pen.color().alpha() == 255 && pen.brush().style() == Qt::SolidPattern;
}

void drawPolylineInPieces(QCPPainter *painter, const QVector<QPointF> &lines)
{
    cosmeticOnRaster(painter);
    const QPen pen = painter->pen();
    // Pieces overlap by one segment and end flat: the next piece draws the join at the previous
    // one's last vertex as the polyline would, and no cap sticks out there. The run's own ends get
    // the pen's cap from their first and last segments drawn again with it.
    QPen flat = pen;
    flat.setCapStyle(Qt::FlatCap);
    const QPointF *p = lines.constData();
    const int n = int(lines.size());
    int i = 0;
    while (i < n) {
        while (i < n && isBreak(p[i]))
            ++i;
        int end = i; // [i, end) is one unbroken run
        while (end < n && !isBreak(p[end]))
            ++end;
        if (end - i <= kLinePieceVertices) {
            painter->drawPolyline(p + i, end - i); // one piece: as QCustomPlot draws it
        } else {
            painter->setPen(flat);
            for (int first = i; first + 1 < end; first += kLinePieceVertices - 2)
                painter->drawPolyline(p + first, std::min(kLinePieceVertices, end - first));
            painter->setPen(pen);
            if (pen.capStyle() != Qt::FlatCap) {
                painter->drawPolyline(p + i, 2);
                painter->drawPolyline(p + end - 2, 2);
            }
        }
        i = end;
    }
}

// QCPGraph::drawLinePlot and QCPCurve::drawCurveLine, with the pieces where they are allowed.
template<typename Plottable>
void drawLine(const Plottable &plottable, QCPPainter *painter, const QVector<QPointF> &lines)
{
    if (!visiblePen(painter))
        return;
    plottable.applyAntialiasing(painter);
    if (drawsLineInPieces(painter))
        drawPolylineInPieces(painter, lines);
    else
        plottable.drawWholePolyline(painter, lines);
}

void PiecewiseGraph::drawLinePlot(QCPPainter *painter, const QVector<QPointF> &lines) const
{
    drawLine(*this, painter, lines);
}

void PiecewiseCurve::drawCurveLine(QCPPainter *painter, const QVector<QPointF> &lines) const
{
    drawLine(*this, painter, lines);
}

QCPGraph *addGraph(QCPAxis *key, QCPAxis *value) { return new PiecewiseGraph(key, value); }

QCPCurve *addCurve(QCPAxis *key, QCPAxis *value) { return new PiecewiseCurve(key, value); }

} // namespace skytrace
