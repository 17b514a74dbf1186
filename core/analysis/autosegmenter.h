#pragma once

// Automatic segmentation of the flight from the 10 Hz truth track (issue #15; docs/autosegmentation.md
// has the method and why its penalty is what it is):
// 1. the track is cut at truth gaps longer than maxGapS (each gap becomes an excluded segment);
// 2. per sample, speed, heading rate and tangential acceleration from local linear fits over
//    smoothingS; each feature is scaled by its noise level (MAD of lag-window second differences);
// 3. PELT finds the change points of a piecewise-linear model of the three features, with a
//    BIC-like penalty (penalty × window × (2·3 + 1) · ln(n / window)) and a minimum segment duration;
// 4. each segment is labelled excluded when its mean speed is below hoverSpeedMps (hover, take-off,
//    landing; neighbouring hovers are one), else with the registry model (the IMM's modes: CV, CA, CT) whose
//    filter, run on the truth within the segment, has the best predictive log-likelihood less ½·(state
//    size)·ln(n).
// Pure computation; never fails (too little truth gives no segment at all).

#include "project/project.h"
#include "project/segmentationsettings.h"

#include <span>
#include <vector>

namespace skytrace {

// Segments over the truth (t in seconds from t0, x/y metres, sorted by t), named S1, S2, … (excluded
// ones "hover n", "gap n"), each ending 1 ms before the next one starts; q and r unset (defaults).
std::vector<Segment> autoSegment(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings = {});

struct PreparedData;

// The segments of a project whose "segmentation.mode" is "auto": autoSegment over the prepared truth
// with the project's settings. Leaves the project unchanged when the mode is manual.
void applyAutoSegmentation(Project &project, const PreparedData &data);

} // namespace skytrace
