#include "plots/piecewiselines.h"

#include <QDataStream>
#include <QHash>
#include <QPaintEngine>
#include <QPainterPath>

#include <algorithm>
#include <array>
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

namespace {

// The sprites of one symbol (style, pen, brush, painter scale and hints), one per phase.
struct SpriteSet
{
    int cx = 0, cy = 0; // where the symbol's centre is in a sprite, at phase 0
    std::array<QImage, kSpritePhases * kSpritePhases> images;
};

QByteArray spriteKey(const QCPPainter *painter, const QCPScatterStyle &style, double sx, double sy)
{
    QByteArray key;
    QDataStream out(&key, QIODevice::WriteOnly);
    out << int(style.shape()) << style.size() << painter->pen() << painter->brush() << sx << sy
        << int(painter->modes()) << int(painter->renderHints());
    return key;
}

SpriteSet paintSprites(
    const QCPPainter *painter, const QCPScatterStyle &style, double sx, double sy, int w, int h)
{
    SpriteSet set;
    set.cx = w / 2;
    set.cy = h / 2;
    for (int qy = 0; qy < kSpritePhases; ++qy)
        for (int qx = 0; qx < kSpritePhases; ++qx) {
            QImage &sprite = set.images[std::size_t(qy * kSpritePhases + qx)];
            sprite = QImage(w, h, QImage::Format_ARGB32_Premultiplied);
            sprite.fill(Qt::transparent);
            QCPPainter p(&sprite);
            p.setModes(painter->modes());
            p.setRenderHints(painter->renderHints());
            p.setAntialiasing(true); // QCPPainter's own flag: its drawLine rounds the ends without it
            p.setTransform(QTransform(
                sx, 0, 0, sy, set.cx + double(qx) / kSpritePhases, set.cy + double(qy) / kSpritePhases));
            p.setPen(painter->pen());
            p.setBrush(painter->brush());
            style.drawShape(&p, 0, 0);
        }
    return set;
}

// The sprites of the symbols this thread drew last (segment-grid panels and pages share theirs); a
// few dozen sets of 16 small images at most, per thread.
const SpriteSet &cachedSprites(
    const QCPPainter *painter, const QCPScatterStyle &style, double sx, double sy, int w, int h)
{
    constexpr int kMaxSets = 32;
    thread_local QHash<QByteArray, SpriteSet> cache;
    const QByteArray key = spriteKey(painter, style, sx, sy);
    if (const auto it = cache.constFind(key); it != cache.constEnd())
        return *it;
    if (cache.size() >= kMaxSets)
        cache.clear();
    return *cache.insert(key, paintSprites(painter, style, sx, sy, w, h));
}

} // namespace

bool drawScattersAsSprites(QCPPainter *painter, const QCPScatterStyle &style, const QVector<QPointF> &points)
{
    const QPaintEngine *engine = painter->paintEngine();
    const QTransform toDevice = painter->transform();
    const QCPScatterStyle::ScatterShape shape = style.shape();
    if (points.size() < kMinSpriteSymbols || painter->modes().testFlag(QCPPainter::pmVectorized) || !engine
        || engine->type() != QPaintEngine::Raster || toDevice.type() > QTransform::TxScale
        || !painter->antialiasing() // QCPPainter rounds the symbols' lines to whole units then
        || shape == QCPScatterStyle::ssNone || shape == QCPScatterStyle::ssPixmap
        || shape == QCPScatterStyle::ssCustom || !(style.size() > 0))
        return false;
    // Room for the symbol, its pen and the antialiased fringe, at the painter's scale.
    const double sx = toDevice.m11(), sy = toDevice.m22();
    const double extent = style.size() + 2.0 * std::max(1.0, painter->pen().widthF());
    const int w = int(std::ceil(extent * std::abs(sx))) + 4;
    const int h = int(std::ceil(extent * std::abs(sy))) + 4;
    if (w > 256 || h > 256)
        return false;
    const SpriteSet &sprites = cachedSprites(painter, style, sx, sy, w, h);
    const int cx = sprites.cx, cy = sprites.cy;
    // Device position of each point, rounded to a phase; copied with the painter's clip and opacity.
    const auto split = [](double d, int &whole, int &phase) {
        const double scaled = std::floor(d * kSpritePhases + 0.5);
        whole = int(std::floor(scaled / kSpritePhases));
        phase = int(scaled - double(whole) * kSpritePhases);
    };
    painter->save();
    painter->resetTransform();
    for (const QPointF &point : points) {
        if (isBreak(point))
            continue;
        const QPointF d = toDevice.map(point);
        if (!(std::abs(d.x()) < 1e7 && std::abs(d.y()) < 1e7))
            continue; // far outside any image: clipped anyway
        int ix = 0, iy = 0, qx = 0, qy = 0;
        split(d.x(), ix, qx);
        split(d.y(), iy, qy);
        painter->drawImage(QPoint(ix - cx, iy - cy), sprites.images[std::size_t(qy * kSpritePhases + qx)]);
    }
    painter->restore();
    return true;
}

bool drawDiscsAsOnePath(QCPPainter *painter, const QCPScatterStyle &style, const QVector<QPointF> &points)
{
    const QPen &pen = painter->pen();
    const QBrush &brush = painter->brush();
    if (points.size() < kMinSpriteSymbols || !painter->modes().testFlag(QCPPainter::pmVectorized)
        || style.shape() != QCPScatterStyle::ssDisc || brush.style() != Qt::SolidPattern
        || brush.color().alpha() != 255
        || (pen.style() != Qt::NoPen
            && (pen.style() != Qt::SolidLine || pen.brush().style() != Qt::SolidPattern
                || pen.color() != brush.color())))
        return false;
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    const double r = style.size() / 2.0; // QCPScatterStyle::drawShape's disc
    for (const QPointF &p : points)
        if (!isBreak(p))
            path.addEllipse(p, r, r);
    painter->drawPath(path);
    return true;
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

// QCPGraph::drawScatterPlot, with sprites where they are allowed.
void PiecewiseGraph::drawScatterPlot(
    QCPPainter *painter, const QVector<QPointF> &scatters, const QCPScatterStyle &style) const
{
    applyScattersAntialiasingHint(painter);
    style.applyTo(painter, mPen);
    if (!drawScattersAsSprites(painter, style, scatters) && !drawDiscsAsOnePath(painter, style, scatters))
        for (const QPointF &p : scatters)
            style.drawShape(painter, p.x(), p.y());
}

void PiecewiseCurve::drawCurveLine(QCPPainter *painter, const QVector<QPointF> &lines) const
{
    drawLine(*this, painter, lines);
}

// QCPCurve::drawScatterPlot, with sprites where they are allowed.
void PiecewiseCurve::drawScatterPlot(
    QCPPainter *painter, const QVector<QPointF> &points, const QCPScatterStyle &style) const
{
    applyScattersAntialiasingHint(painter);
    style.applyTo(painter, mPen);
    if (!drawScattersAsSprites(painter, style, points) && !drawDiscsAsOnePath(painter, style, points))
        for (const QPointF &p : points)
            if (!isBreak(p))
                style.drawShape(painter, p);
}

QCPGraph *addGraph(QCPAxis *key, QCPAxis *value) { return new PiecewiseGraph(key, value); }

QCPCurve *addCurve(QCPAxis *key, QCPAxis *value) { return new PiecewiseCurve(key, value); }

} // namespace skytrace
