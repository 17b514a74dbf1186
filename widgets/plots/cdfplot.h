#pragma once

// Builds the error-CDF figure (paper's Fig. "Error CDF"): RF raw and RF clean solid, EKF on raw and
// EKF on clean dashed, F(x) against error (m), optional smoother (dotted), NIS-gated (dash-dot) and
// IMM (dash-dot-dot) curves. Pure: clears and refills. Graphs have objectNames "rfRaw", "rfClean",
// "ekfRaw", "ekfClean" (+ "smoothRaw", "smoothClean", "ekfGated", "immRaw", "immClean").

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

class QCustomPlot;

namespace skytrace {

struct CdfPlotOptions
{
    bool showSmoother = false;
    bool showGated = false;
    bool showImm = false;
    bool showLegend = true;
    double maxErrorM = -1; // x range upper bound; < 0: automatic (covers the raw RF p99)
    bool rescale = true;
};

// The variants the project enables: the smoother's curves with the smoother, the gated run with
// gating, the IMM's with the IMM.
CdfPlotOptions cdfOptionsFor(const Project &project);

void buildCdfPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const CdfPlotOptions &options = {});

} // namespace skytrace
