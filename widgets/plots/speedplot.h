#pragma once

// Builds the speed-over-time figure (paper's velocity plot, DESIGN §10 Timeline): truth speed (m/s)
// against time (s), coloured segment bands behind it (CT red, CA green, CV yellow, excluded white),
// segment names and per-segment "mean ± std m/s" annotations. Pure: clears and refills the plot.
// Bands are QCPItemRect with objectName "band:<segment index>", annotations QCPItemText
// "label:<segment index>"; the curve is the graph "speed". A view can make the bands draggable.
// With the IMM enabled, its mode probabilities are drawn against a right axis (0–1).
// Cost: ~1 ms for 3,000 truth samples and eleven segments, without the replot.

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

#include <vector>

class QCustomPlot;

namespace skytrace {

struct SpeedPlotOptions
{
    bool showBands = true;
    bool showAnnotations = true; // segment name + mean ± std
    // The IMM's mode probabilities CV / CA / CT (clean run) on the right axis, 0–1: graphs "immCV",
    // "immCA", "immCT". Drawn only if the run has them (filter.imm enabled).
    bool showImm = true;
    bool rescale = true;
};

// Truth speed per truth sample by central differences (m/s), same length as data.truthT.
std::vector<double> truthSpeed(const PreparedData &data);

void buildSpeedPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const SpeedPlotOptions &options = {});

} // namespace skytrace
