#include "plots/trajectoryplot.h"

#include "plots/basemaplayer.h"
#include "plots/piecewiselines.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"

#include "data/track.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <unordered_set>
#include <utility>

namespace skytrace {

namespace {

QCPCurve *addCurve(QCPAxisRect *rect, const QString &name, const QString &legendName)
{
    QCPCurve *curve = skytrace::addCurve(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    curve->setObjectName(name);
    curve->setName(legendName);
    curve->setAntialiased(true);
    return curve;
}

QCPScatterStyle scatter(
    QCPScatterStyle::ScatterShape shape, const QColor &pen, const QColor &fill, double size, double width)
{
    QCPScatterStyle s(shape, size);
    s.setPen(QPen(pen, width));
    s.setBrush(fill.isValid() ? QBrush(fill) : QBrush(Qt::NoBrush));
    return s;
}

// Points of the curve; NaN pairs break the line (QCPCurve draws gaps there).
struct XY
{
    QVector<double> x, y;
    void add(double a, double b)
    {
        x.push_back(a);
        y.push_back(b);
    }
    void gap()
    {
        if (!x.isEmpty() && !std::isnan(x.back()))
            add(kNaN, kNaN);
    }
};

void setCurveData(QCPCurve *curve, const XY &xy)
{
    // setData with sorted t (the index) avoids the curve's sort; the data is already in time order.
    QVector<double> t(xy.x.size());
    for (int i = 0; i < t.size(); ++i)
        t[i] = i;
    curve->setData(t, xy.x, xy.y, true);
}

// As fillTrajectoryAxisRect reads options.segment: an index out of range shows the whole flight.
bool outsideShownSegment(
    const AnalysisResult &result, const TrajectoryPlotOptions &options, const PointResult &p)
{
    return options.segment >= 0 && options.segment < int(result.segments.size())
        && p.segment != options.segment;
}

double maxErrorOf(const AnalysisResult &result, const TrajectoryPlotOptions &options)
{
    return options.maxErrorM >= 0 ? options.maxErrorM : result.maxErrorM;
}

// The points a panel shows: a segment's own [firstPoint, lastPoint] (points are in time order and
// segments do not overlap), else all of them; the panels of a long flight no longer scan every point.
std::pair<std::size_t, std::size_t> shownPoints(
    const AnalysisResult &result, const TrajectoryPlotOptions &options)
{
    if (options.segment < 0 || options.segment >= int(result.segments.size()))
        return { 0, result.points.size() };
    const SegmentResult &s = result.segments[std::size_t(options.segment)];
    if (s.firstPoint < 0 || s.lastPoint < s.firstPoint)
        return { 0, 0 };
    return { std::size_t(s.firstPoint), std::min(result.points.size(), std::size_t(s.lastPoint) + 1) };
}

// The truth samples of the shown span by bisection of the sorted sample times (same set as testing
// Segment::contains on each).
std::pair<int, int> shownTruth(const PreparedData &data, const SegmentResult *segment)
{
    if (!segment)
        return { 0, data.truthCount() };
    const auto begin = std::lower_bound(data.truthT.begin(), data.truthT.end(), segment->segment.startS);
    const auto end = std::upper_bound(begin, data.truthT.end(), segment->segment.endS);
    return { int(begin - data.truthT.begin()), int(end - data.truthT.begin()) };
}

// The RF estimates of the shown span, split into clean ones and glitches (when marked).
void collectRf(const AnalysisResult &result, const TrajectoryPlotOptions &options, XY &clean, XY &glitch)
{
    const double maxError = maxErrorOf(result, options);
    const auto [first, last] = shownPoints(result, options);
    for (std::size_t i = first; i < last; ++i) {
        const PointResult &p = result.points[i];
        if (outsideShownSegment(result, options, p))
            continue;
        if (options.markGlitches && p.rfError > maxError)
            glitch.add(p.rf.x(), p.rf.y());
        else
            clean.add(p.rf.x(), p.rf.y());
    }
}

// The object name of the EKF track curve (the estimator's curve name, estimator.h).
QString ekfCurveName(bool raw)
{
    return QLatin1String(estimatorInfo(raw ? Estimator::EkfRaw : Estimator::EkfClean).curveName);
}

// The EKF track of the shown span, broken between segments and where there is no estimate.
XY collectEkf(const AnalysisResult &result, const TrajectoryPlotOptions &options, bool raw)
{
    XY xy;
    int lastSegment = -2;
    const auto [first, last] = shownPoints(result, options);
    for (std::size_t i = first; i < last; ++i) {
        const PointResult &p = result.points[i];
        const OptionalPoint &est = p.output(raw ? Estimator::EkfRaw : Estimator::EkfClean);
        if (outsideShownSegment(result, options, p))
            continue;
        if (!est || p.segment != lastSegment)
            xy.gap(); // segments are filtered independently: no line between them
        lastSegment = p.segment;
        if (est)
            xy.add(est->x(), est->y());
    }
    return xy;
}

constexpr double kTruthMaxStepS = 2.0; // a dropout of more than 2 s in the GPS log is a gap

QCPCurve *findCurve(QCPAxisRect *rect, const QString &name)
{
    for (QCPAbstractPlottable *p : rect->plottables())
        if (p->objectName() == name)
            return qobject_cast<QCPCurve *>(p);
    return nullptr;
}

// The clean RF markers inside the axes' ranges widened by the margin and by a marker's size, at most
// one per cell of two decimation cells (2/resolution logical pixels, one output pixel): a second disc
// of the same colour within a pixel of the first changes nothing a reader can see, and on a long flight
// most of them are such repeats (1.79 M estimates of a racetrack flown for days fall in ~66 k cells of
// a 300 dpi figure; every marker was a filled ellipse for the rasteriser). Glitches are never thinned.
XY visibleMarkers(const XY &xy, QCPAxisRect *rect, double margin, double markerPx, double resolution)
{
    const QCPRange xr = rect->axis(QCPAxis::atBottom)->range();
    const QCPRange yr = rect->axis(QCPAxis::atLeft)->range();
    const QSizeF px = decimationPixels(rect);
    const double mx = margin * xr.size() + markerPx * xr.size() / px.width();
    const double my = margin * yr.size() + markerPx * yr.size() / px.height();
    // Cells of one output pixel (the path's are half a pixel): discs drawn less than a pixel apart
    // look like one, and each disc is a filled and stroked ellipse for the rasteriser (~30 µs).
    const double cellX = 2.0 * xr.size() / (px.width() * resolution);
    const double cellY = 2.0 * yr.size() / (px.height() * resolution);
    const bool thin = cellX > 0 && cellY > 0 && std::isfinite(cellX) && std::isfinite(cellY);
    std::unordered_set<std::uint64_t> cells;
    XY out;
    for (int i = 0; i < xy.x.size(); ++i) {
        const double x = xy.x[i], y = xy.y[i];
        if (!(x >= xr.lower - mx && x <= xr.upper + mx && y >= yr.lower - my && y <= yr.upper + my))
            continue;
        if (thin) {
            // Inside the widened range the cell indices fit 32 bits (a few million cells a side).
            const auto cx = std::uint32_t(std::int32_t(std::floor((x - xr.lower) / cellX)));
            const auto cy = std::uint32_t(std::int32_t(std::floor((y - yr.lower) / cellY)));
            if (!cells.insert((std::uint64_t(cx) << 32) | cy).second)
                continue;
        }
        out.add(x, y);
    }
    return out;
}

// The RF and EKF curves of the rect, decimated to its ranges (options.resolution > 0). Returns the
// points set.
int decimateEstimates(QCPAxisRect *rect, const TrajectoryCurves &curves, const AnalysisRun &run,
    const TrajectoryPlotOptions &options, bool rf)
{
    int points = 0;
    for (const bool raw : { true, false }) {
        if (QCPCurve *c = curves.ekf(raw)) {
            const XY xy = collectEkf(run.result, options, raw);
            points += setDecimatedPath(c, std::span<const double>(xy.x.constData(), std::size_t(xy.x.size())),
                std::span<const double>(xy.y.constData(), std::size_t(xy.y.size())), {}, 0.0,
                options.resolution, options.decimationMargin);
        }
    }
    if (QCPCurve *c = rf ? curves.rfClean : nullptr) {
        XY clean, glitch;
        collectRf(run.result, options, clean, glitch);
        const XY shown = options.resolution > 0 ? visibleMarkers(clean, rect, options.decimationMargin,
                             c->scatterStyle().size(), options.resolution)
                                                : clean;
        setCurveData(c, shown);
        points += int(shown.x.size());
    }
    return points;
}

} // namespace

QCPCurve *TrajectoryCurves::ekf(bool raw) const { return raw ? ekfRaw : ekfClean; }

TrajectoryCurves trajectoryCurvesIn(QCPAxisRect *rect)
{
    TrajectoryCurves curves;
    curves.truth = findCurve(rect, QStringLiteral("truth"));
    curves.rfClean = findCurve(rect, QStringLiteral("rfClean"));
    curves.rfGlitch = findCurve(rect, QStringLiteral("rfGlitch"));
    curves.ekfRaw = findCurve(rect, ekfCurveName(true));
    curves.ekfClean = findCurve(rect, ekfCurveName(false));
    return curves;
}

int decimateTrajectoryCurves(QCPAxisRect *rect, const TrajectoryCurves &curves, const AnalysisRun &run,
    const TrajectoryPlotOptions &options)
{
    int points = 0;
    if (QCPCurve *truth = curves.truth) {
        const PreparedData &data = *run.data;
        const SegmentResult *segment
            = options.segment >= 0 && options.segment < int(run.result.segments.size())
            ? &run.result.segments[std::size_t(options.segment)]
            : nullptr;
        const std::pair<int, int> shown = shownTruth(data, segment);
        const auto part = [shown](const std::vector<double> &v) {
            return std::span<const double>(
                v.data() + shown.first, std::size_t(std::max(0, shown.second - shown.first)));
        };
        points += setDecimatedPath(truth, part(data.truthX), part(data.truthY), part(data.truthT),
            kTruthMaxStepS, options.resolution, options.decimationMargin);
    }
    // Without decimation the estimates hold every point already (fillTrajectoryAxisRect).
    return points + (options.resolution > 0 ? decimateEstimates(rect, curves, run, options, true) : 0);
}

void applyEqualScale(QCPAxisRect *rect)
{
    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    const double w = rect->width();
    const double h = rect->height();
    if (w <= 1 || h <= 1)
        return;
    const double mx = xa->range().size() / w; // metres per pixel
    const double my = ya->range().size() / h;
    if (mx <= 0 || my <= 0)
        return;
    if (mx > my)
        ya->setRange(ya->range().center(), mx * h, Qt::AlignCenter);
    else
        xa->setRange(xa->range().center(), my * w, Qt::AlignCenter);
    rect->axis(QCPAxis::atTop)->setRange(xa->range());
    rect->axis(QCPAxis::atRight)->setRange(ya->range());
}

TrajectoryCurves fillTrajectoryAxisRect(QCustomPlot *plot, QCPAxisRect *rect, const AnalysisRun &run,
    const PlotStyle &style, const TrajectoryPlotOptions &options)
{
    Q_UNUSED(plot);
    TrajectoryCurves curves;
    const PreparedData &data = *run.data;
    const AnalysisResult &result = run.result;
    const double maxError = maxErrorOf(result, options);
    const SegmentResult *segment = options.segment >= 0 && options.segment < int(result.segments.size())
        ? &result.segments[std::size_t(options.segment)]
        : nullptr;
    const auto [truthBegin, truthEnd] = shownTruth(data, segment);

    double minX = std::numeric_limits<double>::infinity(), maxX = -minX, minY = minX, maxY = -minX;
    const auto grow = [&](double x, double y) {
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
    };

    if (options.showTruth) {
        // Only the bounds here: the data is set, decimated, once the ranges are known (below).
        for (int i = truthBegin; i < truthEnd; ++i)
            grow(data.truthX[std::size_t(i)], data.truthY[std::size_t(i)]);
        curves.truth = addCurve(rect, QStringLiteral("truth"), QStringLiteral("GPS truth"));
        curves.truth->setPen(QPen(style.truthColor, style.thinWidth));
    }

    if (options.showRf) {
        XY clean, glitch;
        collectRf(result, options, clean, glitch);
        for (int i = 0; i < clean.x.size(); ++i)
            grow(clean.x[i], clean.y[i]);
        QCPCurve *rf = curves.rfClean
            = addCurve(rect, QStringLiteral("rfClean"), QStringLiteral("RF estimates"));
        rf->setLineStyle(QCPCurve::lsNone);
        rf->setScatterStyle(
            scatter(QCPScatterStyle::ssDisc, style.rfColor, style.rfColor, style.markerSize * 0.8, 0));
        setCurveData(rf, clean);
        if (options.markGlitches) {
            QCPCurve *g = curves.rfGlitch = addCurve(
                rect, QStringLiteral("rfGlitch"), QStringLiteral("RF > %1 m").arg(maxError, 0, 'g', 4));
            g->setLineStyle(QCPCurve::lsNone);
            g->setScatterStyle(scatter(
                QCPScatterStyle::ssCross, style.glitchColor, QColor(), style.markerSize, style.thinWidth));
            setCurveData(g, glitch);
            // Glitches may be far away; they widen the view only when nothing else is shown.
            if (!std::isfinite(minX))
                for (int i = 0; i < glitch.x.size(); ++i)
                    grow(glitch.x[i], glitch.y[i]);
            if (glitch.x.isEmpty())
                g->removeFromLegend();
        }
    }

    const auto ekfCurve = [&](bool raw) {
        const XY xy = collectEkf(result, options, raw);
        for (int i = 0; i < xy.x.size(); ++i)
            if (!std::isnan(xy.x[i]))
                grow(xy.x[i], xy.y[i]);
        QCPCurve *c
            = addCurve(rect, ekfCurveName(raw), raw ? QStringLiteral("EKF raw") : QStringLiteral("EKF"));
        c->setPen(QPen(raw ? style.ekfRawColor : style.ekfCleanColor, style.lineWidth));
        setCurveData(c, xy);
        (raw ? curves.ekfRaw : curves.ekfClean) = c;
    };
    if (options.showEkfRaw)
        ekfCurve(true);
    if (options.showEkfClean)
        ekfCurve(false);

    if (options.showSensors && !data.sensorsLocal.empty()) {
        XY xy;
        for (const Eigen::Vector2d &s : data.sensorsLocal) {
            xy.add(s.x(), s.y());
            grow(s.x(), s.y());
        }
        QCPCurve *sensors = addCurve(rect, QStringLiteral("sensors"), QStringLiteral("Sensors"));
        sensors->setLineStyle(QCPCurve::lsNone);
        sensors->setScatterStyle(scatter(
            QCPScatterStyle::ssSquare, style.sensorColor, style.sensorColor, style.markerSize * 1.4, 0));
        setCurveData(sensors, xy);
    }

    if (options.showStartEnd) {
        const int first = truthBegin;
        const int last = truthEnd - 1;
        if (first <= last) {
            const auto marker = [&](int i, const QString &name, const QString &label,
                                    QCPScatterStyle::ScatterShape shape, const QColor &c) {
                XY xy;
                xy.add(data.truthX[std::size_t(i)], data.truthY[std::size_t(i)]);
                QCPCurve *m = addCurve(rect, name, label);
                m->setLineStyle(QCPCurve::lsNone);
                m->setScatterStyle(
                    scatter(shape, Qt::black, c, style.markerSize * 1.6, style.thinWidth * 0.8));
                setCurveData(m, xy);
            };
            marker(first, QStringLiteral("start"), QStringLiteral("Start"), QCPScatterStyle::ssTriangle,
                QColor(0x2c, 0xa0, 0x2c));
            marker(last, QStringLiteral("end"), QStringLiteral("End"), QCPScatterStyle::ssDiamond,
                QColor(0xd6, 0x27, 0x28));
        }
    }

    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    if (options.rescale && std::isfinite(minX)) {
        const double pad = 0.05 * std::max({ maxX - minX, maxY - minY, 1.0 });
        xa->setRange(minX - pad, maxX + pad);
        ya->setRange(minY - pad, maxY + pad);
        applyEqualScale(rect);
    }
    rect->axis(QCPAxis::atTop)->setRange(xa->range());
    rect->axis(QCPAxis::atRight)->setRange(ya->range());
    decimateTrajectoryCurves(rect, curves, run, options);
    return curves;
}

bool refillTrajectoryEstimates(QCustomPlot *plot, const TrajectoryCurves &curves, const AnalysisRun &run,
    const TrajectoryPlotOptions &options, bool refillRf)
{
    QCPCurve *rf = curves.rfClean;
    QCPCurve *glitch = curves.rfGlitch;
    QCPCurve *ekfRaw = curves.ekfRaw;
    QCPCurve *ekfClean = curves.ekfClean;
    if (options.showRf != bool(rf) || (options.showRf && options.markGlitches) != bool(glitch)
        || options.showEkfRaw != bool(ekfRaw) || options.showEkfClean != bool(ekfClean))
        return false;
    XY clean, glitches;
    if (rf && refillRf) {
        collectRf(run.result, options, clean, glitches);
        // The glitch legend entry is there only when there are glitches.
        if (glitch && glitches.x.isEmpty() != glitch->data()->isEmpty())
            return false;
        setCurveData(rf, clean);
        if (glitch)
            setCurveData(glitch, glitches);
    }
    if (ekfRaw)
        setCurveData(ekfRaw, collectEkf(run.result, options, true));
    if (ekfClean)
        setCurveData(ekfClean, collectEkf(run.result, options, false));
    if (options.resolution > 0)
        decimateEstimates(plot->axisRect(), curves, run, options, rf && refillRf);
    return true;
}

TrajectoryCurves buildTrajectoryPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const TrajectoryPlotOptions &options)
{
    QCPAxisRect *rect = prepareSingleAxisRect(plot, LegendPlacement::Top, Qt::AlignRight | Qt::AlignTop);
    styleAxisRect(rect, style);
    styleLegend(plot->legend, style);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->legend->setBrush(Qt::NoBrush);
    rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("x east (m)"));
    rect->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("y north (m)"));
    const TrajectoryCurves curves = fillTrajectoryAxisRect(plot, rect, run, style, options);
    if (options.showBasemap)
        addBasemap(plot, rect, run);
    fitLegendColumns(plot->legend, plot->width());
    plot->legend->setVisible(options.showLegend);
    return curves;
}

} // namespace skytrace
