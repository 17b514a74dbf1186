#pragma once

// Builds the trajectory figure (paper Fig. 1c / DESIGN §10 Trajectory) into a given QCustomPlot:
// truth path, RF estimates (glitches over the max error marked distinctly), EKF track(s), sensors as
// black squares, start/end markers, equal scale. Pure: clears the plot's plottables and items and
// refills them from the run; no state is kept. The build returns the curves a view refills
// (TrajectoryCurves); plottables also carry objectNames ("truth", "rfClean", "rfGlitch", "ekfRaw",
// "ekfClean", "sensors", "start", "end") for tests and inspection.
// Cost: ~1 ms for the demo (3,000 truth samples + 300 points), without the replot.

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

#include <QPointer>

class QCustomPlot;
class QCPAxisRect;
class QCPCurve;

namespace skytrace {

struct TrajectoryPlotOptions
{
    bool showTruth = true;
    bool showRf = true;
    bool markGlitches = true; // RF with rfError > maxErrorM drawn as red crosses
    bool showEkfRaw = false;
    bool showEkfClean = true;
    bool showSensors = true;
    bool showStartEnd = true;
    bool showLegend = true;
    bool showBasemap = true; // the project's basemap raster, if it has one (buildTrajectoryPlot only)
    bool rescale = true; // false keeps the current axis ranges (live reruns keep the zoom)
    double maxErrorM = -1; // < 0: the run's max_error_m
    int segment = -1; // >= 0: only this segment's time span (the grid panels)
    // Decimation of the truth and EKF paths to the axis rect's resolution (plots/plotdecimation.h):
    // samples per logical pixel, 0 = every sample. With decimation the clean RF markers outside the
    // visible range (plus the margin) are left out too; glitch markers are always all drawn.
    double resolution = 0;
    double decimationMargin = 0; // the ranges' size added on each side (views pan into it)
};

// The curves a build made, null where the options left one out: what a view keeps to refill them
// after a rerun instead of searching the plot for names (null again once the plot deletes them).
struct TrajectoryCurves
{
    QPointer<QCPCurve> truth;
    QPointer<QCPCurve> rfClean;
    QPointer<QCPCurve> rfGlitch;
    QPointer<QCPCurve> ekfRaw;
    QPointer<QCPCurve> ekfClean;

    QCPCurve *ekf(bool raw) const;
};

TrajectoryCurves buildTrajectoryPlot(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style,
    const TrajectoryPlotOptions &options = {});

// Fills one axis rect (used by buildTrajectoryPlot and the segment grid): the plottables are added
// to the rect's axes. Returns the curves it made.
TrajectoryCurves fillTrajectoryAxisRect(QCustomPlot *plot, QCPAxisRect *rect, const AnalysisRun &run,
    const PlotStyle &style, const TrajectoryPlotOptions &options);

// Equal scale: widens the x or y range so one metre is as long on both axes for the rect's current
// pixel size. Call after the layout has a size (the builders do it; views call it on resize).
void applyEqualScale(QCPAxisRect *rect);

// The curves of a rect filled by fillTrajectoryAxisRect, found by their objectNames among the rect's
// plottables: for the callers that build and re-decimate in different places (the figure exporter,
// the segment grid's pages).
TrajectoryCurves trajectoryCurvesIn(QCPAxisRect *rect);

// Sets the truth, EKF and clean RF curves of a rect filled by fillTrajectoryAxisRect again, decimated to the
// rect's current ranges and pixel size at options.resolution: what an exported figure does once laid out and
// a view on each zoom. Returns the number of points set (resolution 0: sets the whole truth only, the
// estimates hold every point already).
int decimateTrajectoryCurves(QCPAxisRect *rect, const TrajectoryCurves &curves, const AnalysisRun &run,
    const TrajectoryPlotOptions &options);

// Replaces the data of the RF and EKF curves a build made (`curves`, of the plot's axis rect) with
// those of run,
// leaving every other series, the legend and the ranges as they are (a rerun that changed only the
// filter). False, with nothing changed, when the plot does not have exactly the curves options ask for
// or the legend would change (glitches appearing or disappearing): then build the plot again.
// With refillRf false only the EKF curves are refilled (the caller knows the RF points are the same).
bool refillTrajectoryEstimates(QCustomPlot *plot, const TrajectoryCurves &curves, const AnalysisRun &run,
    const TrajectoryPlotOptions &options, bool refillRf = true);

} // namespace skytrace
