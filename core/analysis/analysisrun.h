#pragma once

// One complete analysis: the project it ran on, the inputs as read, the prepared data and the
// results. What the headless runner, the exporters and the GUI document hold.

#include "analysis/analysis.h"

namespace skytrace {

struct AnalysisRun
{
    Project project;
    Experiment experiment;
    PreparedData data;
    AnalysisResult result;
};

// loadExperiment + prepareData + analyze; the Error names file, line and problem.
Expected<AnalysisRun> runAnalysis(const Project &project);

} // namespace skytrace
