#pragma once

// Builds the error-CDF figure (paper's Fig. "Error CDF"), F(x) against error (m). Every estimator curve
// (EKF raw / clean dashed, optional smoother dotted, NIS-gated dash-dot, IMM dash-dot-dot) is drawn
// beside the RF curve over exactly the same points (AnalysisResult::compared), and each legend entry
// shows its n: "RF raw" / "RF clean" are the RF errors of the filtered segments' points, and the paper's
// RF-only curves over every paired point are "RF raw, all paired" / "RF clean, all paired" (thin).
// Pure: clears and refills. Graphs have objectNames "rfRaw", "rfClean", "rfAllRaw", "rfAllClean" and
// each shown estimator's EstimatorInfo::curveName ("ekfRaw", "ekfClean", "ekfGated", …), in
// Estimator order.

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

#include <QPointer>

#include <vector>

class QCustomPlot;
class QCPGraph;

namespace skytrace {

struct CdfPlotOptions
{
    bool showSmoother = false;
    bool showGated = false;
    bool showImm = false;
    bool showAllPaired = true; // the paper's RF-only curves over every paired point
    bool showLegend = true;
    double maxErrorM = -1; // x range upper bound; < 0: automatic (covers the raw RF p99)
    // The x range set to the automatic one (cdfRescaleUpper) and y to 0–1.02; false keeps the
    // plot's ranges (a view's zoom), also when the build replaces the axis rect (another legend
    // placement).
    bool rescale = true;
    // The max error as a labelled vertical line (items "maxError", "maxErrorLabel").
    bool showMaxError = true;
    // On a rescale, the x range ends at 1.5 × the max error (the clean region, where the curves
    // differ) instead of the largest error; the curves still run to the largest error (zoom out).
    bool focusOnClean = false;
    // The curves decimated (M4) to the error axis's resolution (plots/plotdecimation.h): samples per
    // logical pixel, 0 = every point; margin: the range's size added on each side.
    double resolution = 0;
    double decimationMargin = 0;

    bool operator==(const CdfPlotOptions &) const = default;
};

// The variants the project enables: the smoother's curves with the smoother, the gated run with
// gating, the IMM's with the IMM.
CdfPlotOptions cdfOptionsFor(const Project &project);

// One curve of the figure. An estimator curve names the RF curve over the same points (`pairedWith`);
// an RF curve has pairedWith empty. Exposed so that tests can walk every comparison the figure makes.
struct CdfCurve
{
    QString name; // objectName of the graph
    QString label; // legend text without the n
    const EmpiricalCdf *cdf = nullptr;
    bool rf = false;
    QString pointsKey; // Comparison::pointsKey
    QString pairedWith; // estimator curves: the RF curve over the same points
    Estimator estimator = Estimator::EkfRaw; // estimator curves: whose (its pen: estimatorDashPattern)
};
std::vector<CdfCurve> cdfCurves(const AnalysisResult &result, const CdfPlotOptions &options);

// More curves than this put the legend above the plot (LegendPlacement::Top) instead of in its lower
// right corner, where it would cover them.
inline constexpr qsizetype kMaxInsetLegendEntries = 6;

// The graphs a build made, one per cdfCurves(result, options) entry and in its order: what a view
// keeps to refill and re-decimate them (null once the plot deletes them).
using CdfGraphs = std::vector<QPointer<QCPGraph>>;

CdfGraphs buildCdfPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const CdfPlotOptions &options = {});

// The graphs of a plot built by buildCdfPlot, found by their objectNames: for the figure exporter,
// which builds and re-decimates in different places.
CdfGraphs cdfGraphsIn(QCustomPlot *plot, const AnalysisResult &result, const CdfPlotOptions &options);

// Sets the curves a build made with the same options again, decimated to the error axis's current
// range (a view on each zoom). Returns the points set.
int decimateCdfCurves(const CdfGraphs &graphs, const AnalysisRun &run, const CdfPlotOptions &options);

// Whether a plot built for `shown` with these options has the curves, labels and n that it would
// have for `next` (the legend). With the same RF errors and max error (the caller knows: the stages
// they come from, document/stagegenerations.h) only the estimator curves then differ (a filter
// edit) and, when an estimator's largest error moves the curves' right end (cdfCurvesEnd), the flat
// tails of all of them; refillCdfCurves updates a view in place.
bool sameCdfLegend(const AnalysisResult &shown, const AnalysisResult &next, const CdfPlotOptions &options);

// Where the curves end on the right: the largest error of the main CDFs (+3 %), or the option.
double cdfCurvesEnd(const AnalysisResult &result, const CdfPlotOptions &options);

// The upper end of the x range a rescale sets (from 0): cdfCurvesEnd, or with focusOnClean at most
// 1.5 × the max error.
double cdfRescaleUpper(const AnalysisResult &result, const CdfPlotOptions &options);

// Sets the estimator curves a build made (for a run with the same legend, see sameCdfLegend) to
// `run`'s, and the RF curves too when `rf`, decimated as the options say. False (and nothing
// changed) when the curves do not match the graphs or a graph is gone.
bool refillCdfCurves(const CdfGraphs &graphs, const AnalysisRun &run, const CdfPlotOptions &options, bool rf);

} // namespace skytrace
