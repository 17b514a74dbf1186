#pragma once

// The run's basemap (AnalysisRun::basemap, loaded off the GUI thread with the project's opacity
// applied) under the trajectory: a QCPItemPixmap (objectName "basemap") on a layer "basemap" between the axis
// background and the grid. A basemap that cannot be loaded puts a one-line message (item "basemap:error") in
// the corner instead of failing the plot.

#include "analysis/analysisrun.h"

class QCustomPlot;
class QCPAxisRect;

namespace skytrace {

// Adds the basemap of the run (if any) to rect; returns true if one was drawn. Reads no file.
bool addBasemap(QCustomPlot *plot, QCPAxisRect *rect, const AnalysisRun &run);

// Why the project's basemap cannot be drawn ("file: problem"), empty if it can or there is none.
// Views show it in a message bar instead of the in-plot item "basemap:error".
QString basemapError(const AnalysisRun &run);

} // namespace skytrace
