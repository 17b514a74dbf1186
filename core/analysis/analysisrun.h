#pragma once

// One complete analysis: the project it ran on, the inputs as read, the prepared data and the
// results. What the headless runner, the exporters and the GUI document hold.

#include "analysis/analysis.h"
#include "analysis/tuning.h"

namespace skytrace {

struct AnalysisRun
{
    Project project;
    Experiment experiment;
    PreparedData data;
    AnalysisResult result;
    std::vector<SegmentTuning> tuning; // one per segment when the project asks for "tuning"
};

// The step between prepareData and analyze that every caller (runAnalysis, the headless run, the
// GUI's load) takes: the automatic segments when "segmentation" is "auto", then the tuned q (and r)
// of every filtered segment when "tuning" is set, written into project.segments as explicit
// values. Returns the tuning results (empty without "tuning").
std::vector<SegmentTuning> completeProject(Project &project, const PreparedData &data);

// loadExperiment + prepareData + analyze; the Error names file, line and problem.
Expected<AnalysisRun> runAnalysis(const Project &project);

} // namespace skytrace
