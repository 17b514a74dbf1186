#pragma once

// Builds the error-CDF figure (paper's Fig. "Error CDF"): RF raw and RF clean solid, EKF on raw and
// EKF on clean dashed, F(x) against error (m), optional smoother curves. Pure: clears and refills.
// Graphs have objectNames "rfRaw", "rfClean", "ekfRaw", "ekfClean" (+ "smoothRaw", "smoothClean").

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

class QCustomPlot;

namespace skytrace {

struct CdfPlotOptions
{
    bool showSmoother = false;
    bool showLegend = true;
    double maxErrorM = -1; // x range upper bound; < 0: automatic (covers the raw RF p99)
    bool rescale = true;
};

void buildCdfPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const CdfPlotOptions &options = {});

} // namespace skytrace
