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

// analyze()'s stages, in order, each callable on its own:
// the paired points with their RF errors and clean flags (no estimator outputs yet);
std::vector<PointResult> buildPoints(const PreparedData &data, const Project &project);
// the segment results and the segmentwise estimators' outputs (EKF raw, clean, gated; RTS) on
// result.points;
void filterSegments(const PreparedData &data, const Project &project, AnalysisResult &result);
// the IMM's outputs over the whole flight (filter.imm);
void runImmOverFlight(const Project &project, AnalysisResult &result);
// every estimator's statistics per segment and overall, the CDFs and the RF-vs-estimator
// comparisons, from the outputs on result.points.
void summarize(const Project &project, AnalysisResult &result);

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
