#pragma once

// Builds the speed-over-time figure (paper's velocity plot, DESIGN §10 Timeline): truth speed (m/s)
// against time (s), coloured segment bands behind it (CT red, CA green, CV yellow, excluded white),
// segment names and per-segment "mean ± std m/s" annotations. Pure: clears and refills the plot.
// Bands are QCPItemRect with objectName "band:<segment index>", annotations QCPItemText
// "label:<segment index>" (hidden where it would overlap a neighbour's: fitSpeedLabels); the curve is the
// graph "speed". A view can make the bands draggable. With the IMM enabled, its mode probabilities are drawn
// against a right axis (0–1). Cost: ~1 ms for 3,000 truth samples and eleven segments, without the replot.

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
    // The speed curve decimated (M4) to the time axis's resolution (plots/plotdecimation.h): samples
    // per logical pixel, 0 = every sample; margin: the range's size added on each side.
    double resolution = 0;
    double decimationMargin = 0;
};

// Truth speed per truth sample by central differences (m/s), same length as data.truthT.
std::vector<double> truthSpeed(const PreparedData &data);

// Sets the "speed" graph of a plot built by buildSpeedPlot again, decimated to the time axis's
// current range and the axis rect's width (a view on each zoom). Returns the points set, -1 if the
// plot has no speed graph.
int decimateSpeedCurve(QCustomPlot *plot, const AnalysisRun &run, const SpeedPlotOptions &options);

// Hides the segment labels ("label:<i>") that would overlap a neighbour's at the plot's current scale
// (narrow adjacent bands), shows the others again; after a layout or zoom (buildSpeedPlot does it at
// the scale it knows). Returns whether any label changed visibility (then replot).
bool fitSpeedLabels(QCustomPlot *plot);

void buildSpeedPlot(
    QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style, const SpeedPlotOptions &options = {});

} // namespace skytrace
