#pragma once

// The analysis pipeline, a plain function of (inputs, settings) → results (CONVENTIONS: compute is
// separate from drawing). Called the same way by tests, the headless runner and the GUI's live rerun.
//   loadExperiment(project) → prepareData(experiment, project) → analyze(prepared, project)
// analyze() is the cheap stage (cleaning, segments, per-segment EKF on raw and clean points,
// statistics, CDFs): it never fails; problems of single segments are reported as warnings.

#include "analysis/analysisresult.h"
#include "analysis/prepareddata.h"

namespace skytrace {

AnalysisResult analyze(const PreparedData &data, const Project &project);

// Truth samples of [startS, endS] as index range [first, last) into PreparedData::truthT.
std::pair<int, int> truthRange(const PreparedData &data, double startS, double endS);

// The defaults of DESIGN §6 for one segment (used when q or r is omitted, and by the GUI's
// "estimate from truth"): q from the truth inside, r from the clean errors of the points inside.
ProcessNoise defaultProcessNoiseFor(const PreparedData &data, const Segment &segment);
MeasurementNoise defaultMeasurementNoiseFor(
    const PreparedData &data, const Project &project, const Segment &segment);

// The settings of a segment's paper runs (raw and clean EKF): the project's convention, init and
// smoother with the segment's model, q and r; gating off (the gated run is separate).
FilterSettings segmentFilterSettings(
    const Project &project, MotionModel model, const ProcessNoise &q, const MeasurementNoise &r);

} // namespace skytrace
