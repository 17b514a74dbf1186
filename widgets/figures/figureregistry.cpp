#include "figures/figureregistry.h"

#include "plots/cdfplot.h"
#include "plots/nisplot.h"
#include "plots/segmentgridplot.h"
#include "plots/speedplot.h"
#include "plots/trajectoryplot.h"

#include "plots/qcpinclude.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace skytrace {

namespace {

// --- Trajectory ---

void buildTrajectory(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, int, double resolution)
{
    TrajectoryPlotOptions options;
    options.resolution = resolution;
    buildTrajectoryPlot(plot, run, style, options);
}

// Twice: the new ranges can change the tick labels and so the margins.
void settleEqualScale(QCustomPlot *plot, const AnalysisRun &, const PlotStyle &, QSize logical, double)
{
    for (int pass = 0; pass < 2; ++pass) {
        for (QCPAxisRect *rect : plot->axisRects())
            applyEqualScale(rect);
        layOutFigure(plot, logical);
    }
}

void redecimateTrajectory(QCustomPlot *plot, const AnalysisRun &run, double resolution)
{
    TrajectoryPlotOptions options;
    options.resolution = resolution;
    decimateTrajectoryCurves(plot->axisRect(), trajectoryCurvesIn(plot->axisRect()), run, options);
}

// --- Speed ---

void buildSpeed(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, int, double resolution)
{
    SpeedPlotOptions options;
    options.resolution = resolution;
    buildSpeedPlot(plot, run, style, options);
}

// Built again with the axis rect's real width (which labels fit, the decimation).
void settleSpeed(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, QSize logical, double resolution)
{
    buildSpeed(plot, run, style, 0, resolution);
    layOutFigure(plot, logical);
}

// --- CDF ---

void buildCdf(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, int, double resolution)
{
    CdfPlotOptions options = cdfOptionsFor(run.project);
    options.resolution = resolution;
    buildCdfPlot(plot, run, style, options);
}

void redecimateCdf(QCustomPlot *plot, const AnalysisRun &run, double resolution)
{
    CdfPlotOptions options = cdfOptionsFor(run.project);
    options.resolution = resolution;
    decimateCdfCurves(cdfGraphsIn(plot, run.result, options), run, options);
}

// A truth-only experiment has no errors: no CDF figure rather than empty axes.
bool noErrors(const AnalysisRun &run) { return run.result.paired == 0; }

// --- Segment grid: kSegmentGridPanelsPerPage filtered segments a page ---

int segmentGridColumnsFor(double widthInches) { return widthInches < 5.0 ? 3 : 4; }

int segmentGridPages(const AnalysisRun &run)
{
    const int panels = segmentGridPanelCount(run.result);
    return std::max(1, (panels + kSegmentGridPanelsPerPage - 1) / kSegmentGridPanelsPerPage);
}

// Keeps the width and takes the height the rows of that page need: square-ish panels plus a title
// line each.
QSizeF segmentGridPageSize(const AnalysisRun &run, QSizeF requested, int page)
{
    const double width = requested.width();
    const int columns = segmentGridColumnsFor(width);
    const int panels = std::clamp(
        segmentGridPanelCount(run.result) - page * kSegmentGridPanelsPerPage, 0, kSegmentGridPanelsPerPage);
    const int rows = std::max(1, (panels + columns - 1) / columns);
    return { width, std::clamp(rows * (width / columns * 0.92 + 0.16), 1.0, 20.0) };
}

void buildSegmentGrid(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, int page, double resolution)
{
    SegmentGridPlotOptions options;
    options.resolution = resolution;
    options.columns = segmentGridColumnsFor(plot->width() / kFigureLogicalDpi);
    options.firstPanel = page * kSegmentGridPanelsPerPage;
    options.maxPanels = kSegmentGridPanelsPerPage;
    buildSegmentGridPlot(plot, run, style, options);
}

void redecimateSegmentGrid(QCustomPlot *plot, const AnalysisRun &run, double resolution)
{
    decimateSegmentGridCurves(plot, run, resolution);
}

// --- NIS per segment ---

void buildNis(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, int, double)
{
    buildNisPlot(plot, run, style);
}

// No filtered segment with a clean run: no figure rather than empty axes.
bool noSegmentNis(const AnalysisRun &run)
{
    return segmentNis(run.result, run.project.filter.divergence.falseAlarm).empty();
}

// --- The registry: one row a figure, in figureNames() order ---

constexpr std::array kFigureRegistry {
    FigureInfo { .kind = FigureKind::Trajectory,
        .build = buildTrajectory,
        .settle = settleEqualScale,
        .redecimate = redecimateTrajectory },
    FigureInfo { .kind = FigureKind::Speed, .build = buildSpeed, .settle = settleSpeed },
    FigureInfo { .kind = FigureKind::Cdf, .build = buildCdf, .redecimate = redecimateCdf, .skip = noErrors },
    FigureInfo { .kind = FigureKind::Segments,
        .pages = segmentGridPages,
        .pageSize = segmentGridPageSize,
        .build = buildSegmentGrid,
        .settle = settleEqualScale,
        .redecimate = redecimateSegmentGrid },
    FigureInfo { .kind = FigureKind::Nis, .build = buildNis, .skip = noSegmentNis },
};

} // namespace

const FigureInfo &figureInfo(FigureKind kind)
{
    for (const FigureInfo &row : kFigureRegistry)
        if (row.kind == kind)
            return row;
    // Every kind has a row (tst_figureexport); the first is a safe answer for a value out of range.
    return kFigureRegistry.front();
}

void layOutFigure(QCustomPlot *plot, const QSize &logical)
{
    plot->setViewport(QRect(QPoint(0, 0), logical));
    QCPLayoutGrid *layout = plot->plotLayout();
    layout->update(QCPLayoutElement::upPreparation);
    layout->update(QCPLayoutElement::upMargins);
    layout->update(QCPLayoutElement::upLayout);
}

QList<FigureSizePreset> figureSizePresets()
{
    return { { QStringLiteral("IEEE single column (3.5 in)"), QSizeF(3.5, 2.6) },
        { QStringLiteral("IEEE double column (7.16 in)"), QSizeF(7.16, 3.6) } };
}

} // namespace skytrace
