#pragma once

// One complete analysis: the project it ran on, the inputs as read, the prepared data and the
// results. What the headless runner, the exporters and the GUI document hold.

#include "analysis/analysis.h"
#include "analysis/tuning.h"

#include <memory>

namespace skytrace {

struct AnalysisRun
{
    Project project;
    // The inputs as read and as prepared, immutable and shared: the reruns of one experiment (every
    // edit in the GUI) point at the same ones instead of copying them (a long flight's truth is
    // megabytes). Never null: an empty run holds empty ones.
    std::shared_ptr<const Experiment> experiment = std::make_shared<const Experiment>();
    std::shared_ptr<const PreparedData> data = std::make_shared<const PreparedData>();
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
