#include "plots/plotdecimation.h"

#include "util/polylinedecimation.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kLogicalDpi = 96.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

} // namespace

double screenDecimationResolution(const QWidget *widget)
{
    return 2.0 * (widget ? std::max(1.0, widget->devicePixelRatioF()) : 1.0);
}

double exportDecimationResolution(bool png, int dpi, bool vector)
{
    double r = 0;
    if (png)
        r = std::max(r, 2.0 * dpi / kLogicalDpi);
    if (vector)
        r = std::max(r, 4.0 * 72.0 / kLogicalDpi);
    return r;
}

QSizeF decimationPixels(const QCPAxisRect *rect)
{
    if (rect->width() > 10 && rect->height() > 10)
        return QSizeF(rect->width(), rect->height());
    const QCustomPlot *plot = rect->parentPlot();
    return QSizeF(std::max(100, plot->width()), std::max(100, plot->height()));
}

int setDecimatedPath(QCPCurve *curve, std::span<const double> x, std::span<const double> y,
    std::span<const double> t, double maxStepS, double resolution, double margin, bool skipCoveredCells)
{
    const std::size_t n = std::min(x.size(), y.size());
    std::vector<std::size_t> kept;
    if (resolution > 0) {
        const QCPRange xr = curve->keyAxis()->range();
        const QCPRange yr = curve->valueAxis()->range();
        const QSizeF px = decimationPixels(curve->keyAxis()->axisRect());
        PathGrid grid;
        grid.xLower = xr.lower - margin * xr.size();
        grid.xUpper = xr.upper + margin * xr.size();
        grid.yLower = yr.lower - margin * yr.size();
        grid.yUpper = yr.upper + margin * yr.size();
        grid.cellX = xr.size() / (px.width() * resolution);
        grid.cellY = yr.size() / (px.height() * resolution);
        grid.skipCoveredCells = skipCoveredCells;
        kept = decimatePath(x.first(n), y.first(n), grid, t, maxStepS);
    } else {
        kept.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const bool gap = !std::isfinite(x[i]) || !std::isfinite(y[i])
                || (i > 0 && t.size() >= n && !(t[i] - t[i - 1] <= maxStepS));
            if (gap && !kept.empty() && kept.back() != kPolylineBreak)
                kept.push_back(kPolylineBreak);
            if (std::isfinite(x[i]) && std::isfinite(y[i]))
                kept.push_back(i);
        }
    }
    QVector<double> index(qsizetype(kept.size())), cx(qsizetype(kept.size())), cy(qsizetype(kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const std::size_t i = kept[k];
        index[qsizetype(k)] = double(k);
        cx[qsizetype(k)] = i == kPolylineBreak ? kNaN : x[i];
        cy[qsizetype(k)] = i == kPolylineBreak ? kNaN : y[i];
    }
    // Sorted by the index: QCPCurve keeps the order and does not sort.
    curve->setData(index, cx, cy, true);
    return int(kept.size());
}

int setDecimatedSeries(QCPGraph *graph, std::span<const double> keys, std::span<const double> values,
    double resolution, double margin)
{
    const std::size_t n = std::min(keys.size(), values.size());
    QVector<double> k, v;
    if (resolution > 0) {
        QCPRange r = graph->keyAxis()->range();
        const double width = decimationPixels(graph->keyAxis()->axisRect()).width();
        const int columns = std::max(1, int(std::ceil(width * resolution * (1 + 2 * margin))));
        // On a log axis the columns are even in log(key): decimate the logarithms (keys <= 0 fall
        // left of any range a log axis can have).
        std::vector<double> logKeys;
        std::span<const double> columnKeys = keys.first(n);
        if (graph->keyAxis()->scaleType() == QCPAxis::stLogarithmic && r.lower > 0) {
            logKeys.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                logKeys[i] = keys[i] > 0 ? std::log(keys[i]) : std::numeric_limits<double>::lowest();
            columnKeys = logKeys;
            r = QCPRange(std::log(r.lower), std::log(r.upper));
        }
        const std::vector<std::size_t> kept = decimateSeries(
            columnKeys, values.first(n), r.lower - margin * r.size(), r.upper + margin * r.size(), columns);
        k.reserve(qsizetype(kept.size()));
        v.reserve(qsizetype(kept.size()));
        for (std::size_t i : kept) {
            // A break at the key of the sample before it keeps the keys sorted.
            k.push_back(i == kPolylineBreak ? k.back() : keys[i]);
            v.push_back(i == kPolylineBreak ? kNaN : values[i]);
        }
    } else {
        k = QVector<double>(keys.begin(), keys.begin() + std::ptrdiff_t(n));
        v = QVector<double>(values.begin(), values.begin() + std::ptrdiff_t(n));
    }
    // QCustomPlot's own adaptive sampling works per logical pixel, coarser than a 300 dpi PNG's
    // pixels: off when the data is M4 at the output's resolution already; without decimation
    // (resolution 0) the graph draws as it always did.
    graph->setAdaptiveSampling(resolution <= 0);
    graph->setData(k, v, true);
    return int(k.size());
}

} // namespace skytrace
