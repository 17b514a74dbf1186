#pragma once

// Builds the segmentation figure (paper's Fig. "Segmentation"): one small trajectory panel per
// segment in a grid, each titled "<name> · <model> · k a–b". Pure: clears the plot's layout and
// refills it with one QCPAxisRect per segment. A page of the figure (firstPanel, maxPanels) shows a
// slice of the filtered segments: the exported figure has at most kSegmentGridPanelsPerPage panels
// a page. Each panel slices the truth and the points by its time span (bisection), and the panels
// are laid out in a grid detached from the plot's layout while they are added (QCustomPlot walks
// the whole layout for every axis added to a rect in it), so the cost is linear in the panels.

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

class QCustomPlot;

namespace skytrace {

inline constexpr int kSegmentGridPanelsPerPage = 24;

struct SegmentGridPlotOptions
{
    int columns = 0; // 0: automatic (4 for eleven segments, like the paper)
    bool showEkf = true;
    bool showSensors = false;
    int firstPanel = 0; // the first filtered segment shown
    int maxPanels = 0; // 0: all from firstPanel
    double resolution = 0; // decimation of each panel's paths (TrajectoryPlotOptions::resolution)
};

// Decimates every panel's truth and EKF paths again for the panels' laid-out sizes (each panel's rect
// carries its segment index in the property "skytraceSegment"). Returns the points set.
int decimateSegmentGridCurves(QCustomPlot *plot, const AnalysisRun &run, double resolution);

int segmentGridColumns(int segmentCount, int requested = 0);
int segmentGridPanelCount(const AnalysisResult &result); // the filtered (not excluded) segments
QString segmentPanelTitle(const SegmentResult &segment);

void buildSegmentGridPlot(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style,
    const SegmentGridPlotOptions &options = {});

} // namespace skytrace
