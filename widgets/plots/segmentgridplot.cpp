#include "plots/segmentgridplot.h"

#include "plots/plotlayout.h"
#include "plots/segmentcolors.h"
#include "plots/trajectoryplot.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

const char kSegmentProperty[] = "skytraceSegment";

// The options of a panel of the grid (what fillTrajectoryAxisRect and the re-decimation read).
TrajectoryPlotOptions panelOptions(bool showEkf, bool showSensors, double resolution)
{
    TrajectoryPlotOptions panel;
    panel.showEkfRaw = false;
    panel.showEkfClean = showEkf;
    panel.showSensors = showSensors;
    panel.showStartEnd = false;
    panel.showLegend = false;
    panel.resolution = resolution;
    return panel;
}

std::vector<int> gridSegments(const AnalysisResult &result)
{
    std::vector<int> out;
    for (std::size_t i = 0; i < result.segments.size(); ++i)
        if (result.segments[i].model != SegmentModel::Excluded)
            out.push_back(int(i));
    return out;
}

} // namespace

int decimateSegmentGridCurves(QCustomPlot *plot, const AnalysisRun &run, double resolution)
{
    int points = 0;
    TrajectoryPlotOptions panel = panelOptions(true, false, resolution);
    for (QCPAxisRect *rect : plot->axisRects()) {
        const QVariant segment = rect->property(kSegmentProperty);
        if (!segment.isValid())
            continue;
        panel.segment = segment.toInt();
        points += decimateTrajectoryCurves(rect, trajectoryCurvesIn(rect), run, panel);
    }
    return points;
}

int segmentGridPanelCount(const AnalysisResult &result) { return int(gridSegments(result).size()); }

int segmentGridColumns(int segmentCount, int requested)
{
    if (requested > 0)
        return requested;
    if (segmentCount <= 4)
        return std::max(1, segmentCount);
    if (segmentCount <= 16)
        return 4; // the paper's 4 + 4 + 3
    return int(std::ceil(std::sqrt(double(segmentCount))));
}

QString segmentPanelTitle(const SegmentResult &s)
{
    QString title = QStringLiteral("%1 · %2").arg(s.segment.name, segmentModelName(s.model));
    if (s.firstPoint >= 0 && s.lastPoint >= 0)
        title += QStringLiteral(" · k %1–%2").arg(s.firstPoint + 1).arg(s.lastPoint + 1);
    return title;
}

void buildSegmentGridPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const SegmentGridPlotOptions &options)
{
    plot->clearPlottables();
    plot->clearItems();
    plot->plotLayout()->clear(); // also deletes plot->legend; the grid has no legend
    plot->setProperty("skytraceLayout", QStringLiteral("grid"));
    plot->xAxis = plot->yAxis = plot->xAxis2 = plot->yAxis2 = nullptr;
    plot->setAutoAddPlottableToLegend(false);

    std::vector<int> segs = gridSegments(run.result);
    const std::size_t first = std::min(segs.size(), std::size_t(std::max(0, options.firstPanel)));
    const std::size_t count = options.maxPanels > 0
        ? std::min(segs.size() - first, std::size_t(options.maxPanels))
        : segs.size() - first;
    segs = std::vector<int>(
        segs.begin() + std::ptrdiff_t(first), segs.begin() + std::ptrdiff_t(first + count));
    const int columns = segmentGridColumns(int(segs.size()), options.columns);
    // The panels go into a grid that is in the plot's layout only for adopting the plot, then taken
    // out while they are added and put back at the end: QCPAxisRect::addAxis asks the plot for its
    // first axis rect, a walk over the whole layout, which made a grid of n panels cost O(n²).
    auto *grid = new QCPLayoutGrid;
    plot->plotLayout()->addElement(0, 0, grid);
    plot->plotLayout()->take(grid);
    plot->plotLayout()->simplify();
    grid->setColumnSpacing(style.print ? 2 : 6);
    grid->setRowSpacing(style.print ? 0 : 4);

    TrajectoryPlotOptions panel = panelOptions(options.showEkf, options.showSensors, options.resolution);
    const QMargins margins = style.print ? QMargins(2, 1, 2, 1) : QMargins(4, 2, 4, 2);

    for (std::size_t n = 0; n < segs.size(); ++n) {
        const SegmentResult &s = run.result.segments[std::size_t(segs[n])];
        auto *cell = new QCPLayoutGrid;
        grid->addElement(int(n) / columns, int(n) % columns, cell);
        cell->setRowSpacing(0);
        auto *title = new QCPTextElement(plot, segmentPanelTitle(s), style.titleFont());
        title->setMargins(margins);
        cell->addElement(0, 0, title);
        auto *rect = new QCPAxisRect(plot, true);
        cell->addElement(1, 0, rect);
        cell->setRowStretchFactor(0, 0.001);
        rect->setLayer(QStringLiteral("background"));
        for (QCPAxis *axis : rect->axes()) {
            axis->setLayer(QStringLiteral("axes"));
            axis->grid()->setLayer(QStringLiteral("grid"));
        }
        styleAxisRect(rect, style);
        // A faint wash of the model's colour ties each panel to its band in the speed figure.
        QColor wash = segmentModelColor(s.model, style.segmentPalette);
        wash.setAlpha(45);
        rect->setBackground(wash);
        for (QCPAxis *axis : { rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft) }) {
            axis->setTickLabelFont(style.smallFont());
            auto ticker = QSharedPointer<QCPAxisTicker>(new QCPAxisTicker);
            ticker->setTickCount(3);
            axis->setTicker(ticker);
        }
        panel.segment = segs[n];
        rect->setProperty(kSegmentProperty, segs[n]);
        fillTrajectoryAxisRect(plot, rect, run, style, panel);
    }
    plot->plotLayout()->addElement(0, 0, grid);
    plot->setAutoAddPlottableToLegend(true);
}

} // namespace skytrace
