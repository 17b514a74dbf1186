#include "plots/cdfplot.h"

#include "plots/piecewiselines.h"
#include "plots/plotdecimation.h"
#include "plots/plotlayout.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

// The empirical CDF as a left step function starting at (0, 0): F = f_i on [x_i, x_{i+1}), decimated
// to the graph's key range.
int setCdfData(QCPGraph *graph, const EmpiricalCdf &cdf, double xEnd, const CdfPlotOptions &options)
{
    std::vector<double> x, f;
    x.reserve(cdf.x.size() + 2);
    f.reserve(cdf.x.size() + 2);
    if (!cdf.x.empty()) {
        x.push_back(std::min(0.0, cdf.x.front()));
        f.push_back(0.0);
        x.insert(x.end(), cdf.x.begin(), cdf.x.end());
        for (std::size_t i = 0; i < cdf.x.size(); ++i)
            f.push_back(cdf.f(i));
        if (xEnd > x.back()) {
            x.push_back(xEnd);
            f.push_back(f.back());
        }
    }
    return setDecimatedSeries(graph, x, f, options.resolution, options.decimationMargin);
}

} // namespace

double cdfCurvesEnd(const AnalysisResult &r, const CdfPlotOptions &options)
{
    if (options.maxErrorM > 0)
        return options.maxErrorM;
    double xMax = 1.0;
    for (const EmpiricalCdf *c :
        { &r.cdfRfRaw, &r.cdfRfClean, &r.run(Estimator::EkfRaw).cdf, &r.run(Estimator::EkfClean).cdf })
        if (!c->x.empty())
            xMax = std::max(xMax, c->x.back());
    return xMax * 1.03;
}

double cdfRescaleUpper(const AnalysisResult &r, const CdfPlotOptions &options)
{
    const double xMax = cdfCurvesEnd(r, options);
    if (options.focusOnClean && std::isfinite(r.maxErrorM) && r.maxErrorM > 0)
        return std::min(xMax, 1.5 * r.maxErrorM);
    return xMax;
}

std::vector<CdfCurve> cdfCurves(const AnalysisResult &r, const CdfPlotOptions &options)
{
    // Which enabled estimators the options show (EKF raw and clean always).
    const auto shown = [&](Estimator e) {
        switch (estimatorInfo(e).method) {
        case EstimatorMethod::Ekf:
            return true;
        case EstimatorMethod::GatedEkf:
            return options.showGated;
        case EstimatorMethod::Smoother:
            return options.showSmoother;
        case EstimatorMethod::Imm:
            return options.showImm;
        }
        return false;
    };
    // The RF curve of each point set, created when a shown comparison (or showAllPaired) needs it.
    struct RfSet
    {
        const char *pointsKey;
        const char *name;
        const char *label;
    };
    const RfSet rfSets[] = { { "filtered_raw", "rfRaw", "RF raw" },
        { "filtered_clean", "rfClean", "RF clean" }, { "all_raw", "rfAllRaw", "RF raw, all paired" },
        { "all_clean", "rfAllClean", "RF clean, all paired" } };
    const auto rfSetOf = [&](const QString &pointsKey) -> const RfSet * {
        for (const RfSet &set : rfSets)
            if (pointsKey == QLatin1String(set.pointsKey))
                return &set;
        return nullptr;
    };

    std::vector<CdfCurve> rfCurves, estimatorCurves;
    const auto addRf = [&](const RfSet &set, const EmpiricalCdf *cdf) {
        for (const CdfCurve &c : rfCurves)
            if (c.name == QLatin1String(set.name))
                return;
        rfCurves.push_back({ QLatin1String(set.name), QLatin1String(set.label), cdf, true,
            QLatin1String(set.pointsKey), QString() });
    };
    for (const Comparison &c : r.compared) {
        const RfSet *set = shown(c.id) ? rfSetOf(c.pointsKey) : nullptr;
        if (!set)
            continue;
        addRf(*set, &c.cdfRf);
        estimatorCurves.push_back({ QLatin1String(estimatorInfo(c.id).curveName), estimatorLabel(c.id),
            &c.cdfEstimator, false, c.pointsKey, QLatin1String(set->name), c.id });
    }
    if (options.showAllPaired) {
        addRf(rfSets[2], &r.cdfRfRaw);
        addRf(rfSets[3], &r.cdfRfClean);
    }
    // RF first (solid), then the estimators in the order above: the legend reads pairs top-down.
    std::vector<CdfCurve> curves = std::move(rfCurves);
    curves.insert(curves.end(), estimatorCurves.begin(), estimatorCurves.end());
    return curves;
}

CdfPlotOptions cdfOptionsFor(const Project &project)
{
    CdfPlotOptions options;
    options.showSmoother = project.filter.smoother;
    options.showGated = project.filter.gating.enabled;
    options.showImm = project.filter.imm.enabled;
    return options;
}

bool sameCdfLegend(const AnalysisResult &shown, const AnalysisResult &next, const CdfPlotOptions &options)
{
    const std::vector<CdfCurve> a = cdfCurves(shown, options);
    const std::vector<CdfCurve> b = cdfCurves(next, options);
    return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const CdfCurve &x, const CdfCurve &y) {
        return x.name == y.name && x.label == y.label && x.rf == y.rf && x.cdf->x.size() == y.cdf->x.size();
    });
}

namespace {

// The curves of `run` into the graphs a build made: all, or (rf false) the estimators' only. -1, with
// nothing set, when they do not match.
int setCurves(const CdfGraphs &graphs, const AnalysisRun &run, const CdfPlotOptions &options, bool rf)
{
    const std::vector<CdfCurve> curves = cdfCurves(run.result, options);
    if (curves.size() != graphs.size())
        return -1;
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (!graphs[i] || graphs[i]->objectName() != curves[i].name)
            return -1;
    const double xMax = cdfCurvesEnd(run.result, options);
    int points = 0;
    for (std::size_t i = 0; i < curves.size(); ++i)
        if (rf || !curves[i].rf)
            points += setCdfData(graphs[i], *curves[i].cdf, xMax, options);
    return points;
}

} // namespace

CdfGraphs cdfGraphsIn(QCustomPlot *plot, const AnalysisResult &result, const CdfPlotOptions &options)
{
    CdfGraphs graphs;
    for (const CdfCurve &c : cdfCurves(result, options)) {
        QCPGraph *graph = nullptr;
        for (int i = 0; i < plot->graphCount() && !graph; ++i)
            if (plot->graph(i)->objectName() == c.name)
                graph = plot->graph(i);
        graphs.emplace_back(graph);
    }
    return graphs;
}

int decimateCdfCurves(const CdfGraphs &graphs, const AnalysisRun &run, const CdfPlotOptions &options)
{
    return std::max(0, setCurves(graphs, run, options, true));
}

bool refillCdfCurves(const CdfGraphs &graphs, const AnalysisRun &run, const CdfPlotOptions &options, bool rf)
{
    return setCurves(graphs, run, options, rf) >= 0;
}

CdfGraphs buildCdfPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const CdfPlotOptions &options)
{
    CdfGraphs graphs;
    const AnalysisResult &r = run.result;
    const std::vector<CdfCurve> curves = cdfCurves(r, options);
    // Up to kMaxInsetEntries the legend sits in the lower right, where CDFs have reached 1; more
    // (gating, smoother and IMM on: 11 curves) would cover the curves (issue #11 item 12), so the
    // legend goes above the plot in as many columns as the width holds.
    const bool top = qsizetype(curves.size()) > kMaxInsetLegendEntries;
    // Without a rescale the ranges are the caller's: kept across a new axis rect (the other legend
    // placement), which would start at QCustomPlot's 0–5 × 0–5.
    const bool keepRanges = !options.rescale && plot->axisRectCount() == 1 && plot->xAxis && plot->yAxis;
    const QCPRange keptX = keepRanges ? plot->xAxis->range() : QCPRange();
    const QCPRange keptY = keepRanges ? plot->yAxis->range() : QCPRange();
    QCPAxisRect *rect = prepareSingleAxisRect(
        plot, top ? LegendPlacement::Top : LegendPlacement::Inset, Qt::AlignRight | Qt::AlignBottom);
    styleAxisRect(rect, style);
    styleLegend(plot->legend, style);
    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    xa->setLabel(QStringLiteral("Error (m)"));
    ya->setLabel(QStringLiteral("Empirical CDF"));

    const double xMax = cdfCurvesEnd(r, options);
    // The ranges first: the curves are decimated to them.
    if (options.rescale) {
        xa->setRange(0, cdfRescaleUpper(r, options));
        ya->setRange(0, 1.02);
    } else if (keepRanges) {
        xa->setRange(keptX);
        ya->setRange(keptY);
    }

    for (const CdfCurve &c : curves) {
        QCPGraph *g = addGraph(xa, ya);
        graphs.emplace_back(g);
        g->setObjectName(c.name);
        g->setName(QStringLiteral("%1 (n = %2)").arg(c.label).arg(c.cdf->x.size()));
        const bool clean = c.pointsKey.endsWith(QLatin1String("clean"));
        const bool allPaired = c.pointsKey.startsWith(QLatin1String("all"));
        const bool gated = !c.rf && estimatorInfo(c.estimator).method == EstimatorMethod::GatedEkf;
        QColor color = gated ? style.cdfGatedColor : (clean ? style.cdfCleanColor : style.cdfRawColor);
        QPen pen(color, style.lineWidth, Qt::SolidLine);
        if (c.rf && allPaired) {
            color.setAlphaF(0.55);
            pen.setColor(color);
            pen.setWidthF(std::max(0.5, 0.6 * style.lineWidth));
        } else if (!c.rf) {
            const std::span<const double> dashes = estimatorDashPattern(c.estimator);
            pen.setDashPattern(QList<qreal>(dashes.begin(), dashes.end()));
        }
        g->setPen(pen);
        g->setLineStyle(QCPGraph::lsStepLeft);
        g->setAntialiased(true);
        setCdfData(g, *c.cdf, xMax, options);
        if (c.cdf->x.empty())
            g->removeFromLegend();
    }
    if (options.showMaxError && std::isfinite(r.maxErrorM) && r.maxErrorM > 0) {
        // The max error (project cleaning.max_error_m): errors beyond it are glitches.
        auto *line = new QCPItemStraightLine(plot);
        line->setObjectName(QStringLiteral("maxError"));
        line->setClipAxisRect(rect);
        line->setPen(QPen(QColor(0x55, 0x55, 0x55), std::max(0.5, 0.7 * style.lineWidth), Qt::DashDotLine));
        line->point1->setAxes(xa, ya);
        line->point2->setAxes(xa, ya);
        line->point1->setCoords(r.maxErrorM, 0.0);
        line->point2->setCoords(r.maxErrorM, 1.0);
        line->setSelectable(false);
        auto *label = new QCPItemText(plot);
        label->setObjectName(QStringLiteral("maxErrorLabel"));
        label->setClipAxisRect(rect);
        label->position->setAxes(xa, ya);
        label->position->setCoords(r.maxErrorM, 0.7); // above the inset legend of the view
        // Read bottom to top, just right of the line (the unrotated box's top edge on it).
        label->setPositionAlignment(Qt::AlignHCenter | Qt::AlignTop);
        label->setRotation(-90);
        label->setPadding(QMargins(4, 2, 4, 2));
        label->setFont(style.smallFont());
        label->setColor(QColor(0x55, 0x55, 0x55));
        label->setText(QStringLiteral("max error %1 m").arg(r.maxErrorM, 0, 'g', 4));
        label->setSelectable(false);
    }
    rect->axis(QCPAxis::atTop)->setRange(xa->range());
    rect->axis(QCPAxis::atRight)->setRange(ya->range());
    plot->legend->setVisible(options.showLegend);
    if (top)
        fitLegendColumns(plot->legend, plot->width());
    return graphs;
}

} // namespace skytrace
