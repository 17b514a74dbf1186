#pragma once

// Builds the segmentation figure (paper's Fig. "Segmentation"): one small trajectory panel per
// segment in a grid, each titled "<name> · <model> · k a–b". Pure: clears the plot's layout and
// refills it with one QCPAxisRect per segment. Cost grows with the segment count (~0.3 ms each).

#include "analysis/analysisrun.h"
#include "plots/plotstyle.h"

class QCustomPlot;

namespace skytrace {

struct SegmentGridPlotOptions
{
    int columns = 0; // 0: automatic (4 for eleven segments, like the paper)
    bool showEkf = true;
    bool showSensors = false;
};

int segmentGridColumns(int segmentCount, int requested = 0);
QString segmentPanelTitle(const SegmentResult &segment);

void buildSegmentGridPlot(QCustomPlot *plot, const AnalysisRun &run, const PlotStyle &style,
    const SegmentGridPlotOptions &options = {});

} // namespace skytrace
