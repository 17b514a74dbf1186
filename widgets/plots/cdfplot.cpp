#include "plots/cdfplot.h"

#include "plots/plotlayout.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

// The empirical CDF as a left step function starting at (0, 0): F = f_i on [x_i, x_{i+1}).
void setCdfData(QCPGraph *graph, const EmpiricalCdf &cdf, double xEnd)
{
    QVector<double> x, f;
    x.reserve(qsizetype(cdf.x.size()) + 2);
    f.reserve(qsizetype(cdf.x.size()) + 2);
    if (!cdf.x.empty()) {
        x.push_back(std::min(0.0, cdf.x.front()));
        f.push_back(0.0);
        for (std::size_t i = 0; i < cdf.x.size(); ++i) {
            x.push_back(cdf.x[i]);
            f.push_back(cdf.f[i]);
        }
        if (xEnd > x.back()) {
            x.push_back(xEnd);
            f.push_back(f.back());
        }
    }
    graph->setData(x, f, true);
}

} // namespace

CdfPlotOptions cdfOptionsFor(const Project &project)
{
    CdfPlotOptions options;
    options.showSmoother = project.filter.smoother;
    options.showGated = project.filter.gating.enabled;
    options.showImm = project.filter.imm.enabled;
    return options;
}

void buildCdfPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const CdfPlotOptions &options)
{
    QCPAxisRect *rect = prepareSingleAxisRect(plot, LegendPlacement::Inset, Qt::AlignRight | Qt::AlignBottom);
    styleAxisRect(rect, style);
    styleLegend(plot->legend, style);
    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    xa->setLabel(QStringLiteral("Error (m)"));
    ya->setLabel(QStringLiteral("Empirical CDF"));

    const AnalysisResult &r = run.result;
    double xMax = options.maxErrorM;
    if (xMax <= 0) {
        xMax = 1.0;
        for (const EmpiricalCdf *c : { &r.cdfRfRaw, &r.cdfRfClean, &r.cdfEkfRaw, &r.cdfEkfClean })
            if (!c->x.empty())
                xMax = std::max(xMax, c->x.back());
        xMax *= 1.03;
    }

    struct Curve
    {
        const char *name;
        QString label;
        const EmpiricalCdf *cdf;
        QColor color;
        Qt::PenStyle pen;
    };
    std::vector<Curve> curves {
        { "rfRaw", QStringLiteral("RF raw"), &r.cdfRfRaw, style.cdfRawColor, Qt::SolidLine },
        { "rfClean", QStringLiteral("RF clean"), &r.cdfRfClean, style.cdfCleanColor, Qt::SolidLine },
        { "ekfRaw", QStringLiteral("EKF raw"), &r.cdfEkfRaw, style.cdfRawColor, Qt::DashLine },
        { "ekfClean", QStringLiteral("EKF clean"), &r.cdfEkfClean, style.cdfCleanColor, Qt::DashLine },
    };
    if (options.showSmoother) {
        curves.push_back(
            { "smoothRaw", QStringLiteral("RTS raw"), &r.cdfSmoothRaw, style.cdfRawColor, Qt::DotLine });
        curves.push_back({ "smoothClean", QStringLiteral("RTS clean"), &r.cdfSmoothClean, style.cdfCleanColor,
            Qt::DotLine });
    }
    if (options.showGated)
        curves.push_back({ "ekfGated", QStringLiteral("EKF gated"), &r.cdfEkfGated, style.cdfGatedColor,
            Qt::DashDotLine });
    if (options.showImm) {
        curves.push_back(
            { "immRaw", QStringLiteral("IMM raw"), &r.cdfImmRaw, style.cdfRawColor, Qt::DashDotDotLine });
        curves.push_back({ "immClean", QStringLiteral("IMM clean"), &r.cdfImmClean, style.cdfCleanColor,
            Qt::DashDotDotLine });
    }
    for (const Curve &c : curves) {
        QCPGraph *g = plot->addGraph(xa, ya);
        g->setObjectName(QLatin1String(c.name));
        g->setName(QStringLiteral("%1 (n = %2)").arg(c.label).arg(c.cdf->x.size()));
        QPen pen(c.color, style.lineWidth, c.pen);
        if (c.pen == Qt::DashLine)
            pen.setDashPattern({ 4, 2.5 });
        else if (c.pen == Qt::DotLine)
            pen.setDashPattern({ 1, 2 });
        else if (c.pen == Qt::DashDotLine)
            pen.setDashPattern({ 5, 2, 1, 2 });
        else if (c.pen == Qt::DashDotDotLine)
            pen.setDashPattern({ 6, 2, 1, 2, 1, 2 });
        g->setPen(pen);
        g->setLineStyle(QCPGraph::lsStepLeft);
        g->setAntialiased(true);
        setCdfData(g, *c.cdf, xMax);
        if (c.cdf->x.empty())
            g->removeFromLegend();
    }
    if (options.rescale) {
        xa->setRange(0, xMax);
        ya->setRange(0, 1.02);
    }
    rect->axis(QCPAxis::atTop)->setRange(xa->range());
    rect->axis(QCPAxis::atRight)->setRange(ya->range());
    plot->legend->setVisible(options.showLegend);
}

} // namespace skytrace
