#include "plots/nisplot.h"

#include "plots/plotlayout.h"
#include "tracking/chisquare.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

std::vector<SegmentNis> segmentNis(const AnalysisResult &result, double falseAlarm)
{
    // As findInconsistency (tracking/consistency.cpp): α/4 in each tail of the mean.
    const double confidence = 1.0 - std::clamp(falseAlarm, 1e-12, 0.5) / 2.0;
    std::vector<SegmentNis> out;
    for (std::size_t i = 0; i < result.segments.size(); ++i) {
        const SegmentResult &s = result.segments[i];
        const RunConsistency &clean = s.consistencyClean;
        if (!s.filtered() || !clean.ran || clean.testedNisCount < 1 || !std::isfinite(clean.testedNisMean))
            continue;
        const ChiSquareInterval interval = averageChiSquareInterval(2, clean.testedNisCount, confidence);
        const RunConsistency &raw = s.consistencyRaw;
        out.push_back({ .segment = int(i),
            .name = s.segment.name,
            .n = clean.testedNisCount,
            .clean = clean.testedNisMean,
            .raw = raw.ran && raw.nisCount > 0 ? raw.nisMean : std::nan(""),
            .lower = interval.lower,
            .upper = interval.upper });
    }
    return out;
}

void buildNisPlot(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style)
{
    QCPAxisRect *rect = prepareSingleAxisRect(plot, LegendPlacement::Top, Qt::AlignRight | Qt::AlignTop);
    styleAxisRect(rect, style);
    styleLegend(plot->legend, style);
    QCPAxis *xa = rect->axis(QCPAxis::atBottom);
    QCPAxis *ya = rect->axis(QCPAxis::atLeft);
    xa->setLabel(QStringLiteral("Segment"));
    ya->setLabel(QStringLiteral("Mean NIS"));
    ya->setScaleType(QCPAxis::stLogarithmic);
    ya->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
    ya->setNumberFormat(QStringLiteral("gb"));

    const std::vector<SegmentNis> rows = segmentNis(run.result, run.project.filter.divergence.falseAlarm);
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    QVector<double> x, clean, rawX, raw, mid, below, above;
    double lo = 1.0, hi = 4.0; // around E[NIS] = 2 even with no segment
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const SegmentNis &r = rows[i];
        const double xi = double(i + 1);
        ticker->addTick(xi, r.name);
        x << xi;
        clean << r.clean;
        if (std::isfinite(r.raw) && r.raw > 0) {
            rawX << xi;
            raw << r.raw;
        }
        mid << 2.0;
        below << 2.0 - r.lower;
        above << r.upper - 2.0;
        for (const double v : { r.clean, r.raw, r.lower, r.upper })
            if (std::isfinite(v) && v > 0) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    }
    xa->setTicker(ticker);
    xa->setRange(0.4, std::max<double>(1.0, double(rows.size())) + 0.6);
    ya->setRange(lo / 1.6, hi * 1.6);

    // The interval: bars about the expected 2 (a graph without line or marker carries them).
    QCPGraph *interval = plot->addGraph(xa, ya);
    interval->setObjectName(QStringLiteral("nisInterval"));
    interval->setName(
        QStringLiteral("consistent (%1 %)")
            .arg(100.0 * (1.0 - std::clamp(run.project.filter.divergence.falseAlarm, 1e-12, 0.5) / 2.0), 0,
                'g', 3));
    interval->setLineStyle(QCPGraph::lsNone);
    interval->setScatterStyle(QCPScatterStyle::ssNone);
    interval->setData(x, mid, true);
    auto *bars = new QCPErrorBars(xa, ya);
    bars->setDataPlottable(interval);
    bars->setData(below, above);
    const QColor grey(0x99, 0x99, 0x99);
    bars->setPen(QPen(grey, style.lineWidth * 2.5));
    bars->setWhiskerWidth(0);
    bars->setSymbolGap(0);
    bars->removeFromLegend();
    interval->setPen(QPen(grey, style.lineWidth * 2.5)); // its legend icon

    auto *expected = new QCPItemStraightLine(plot);
    expected->setObjectName(QStringLiteral("nisExpected"));
    expected->point1->setAxes(xa, ya);
    expected->point2->setAxes(xa, ya);
    expected->point1->setCoords(0, 2.0);
    expected->point2->setCoords(1, 2.0);
    expected->setPen(QPen(grey, style.thinWidth, Qt::DashLine));

    QCPGraph *rawGraph = plot->addGraph(xa, ya);
    rawGraph->setObjectName(QStringLiteral("nisRaw"));
    rawGraph->setName(QStringLiteral("EKF raw, outliers included"));
    rawGraph->setLineStyle(QCPGraph::lsNone);
    rawGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle,
        QPen(style.ekfRawColor, style.lineWidth), Qt::white, style.markerSize * 1.3));
    rawGraph->setData(rawX, raw, true);

    QCPGraph *cleanGraph = plot->addGraph(xa, ya);
    cleanGraph->setObjectName(QStringLiteral("nisClean"));
    cleanGraph->setName(QStringLiteral("EKF clean, as tested"));
    cleanGraph->setLineStyle(QCPGraph::lsNone);
    cleanGraph->setScatterStyle(QCPScatterStyle(
        QCPScatterStyle::ssDisc, QPen(style.ekfCleanColor, 1), style.ekfCleanColor, style.markerSize * 1.3));
    cleanGraph->setData(x, clean, true);
    plot->legend->setVisible(true);
}

} // namespace skytrace
