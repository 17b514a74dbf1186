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
#include "tracking/segmentfilter.h"

#include <span>
#include <vector>

namespace skytrace {

// Segments over the truth (t in seconds from t0, x/y metres, sorted by t), named S1, S2, … (excluded
// ones "hover n", "gap n"), each ending 1 ms before the next one starts; q and r unset (defaults).
std::vector<Segment> autoSegment(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings = {});

// The registry model among the IMM's modes whose EKF, run over z with measurement noise r and q fitted
// by maximum likelihood on a grid, has the best predictive log-likelihood less ½·(state size)·ln n
// (step 4 above, on the truth taken every labelStepS). CV for an empty z.
SegmentModel mostLikelyModel(std::span<const Measurement> z, const MeasurementNoise &r);

// The segment list both automatic segmenters build, named alike: moving segments S1, S2, …, excluded
// ones "hover n" and "gap n". A segment that continues the previous one (same model, and `joinable`:
// within one block of the data) extends it instead of starting a new one.
class AutoSegmentList
{
public:
    void moving(double startS, double endS, SegmentModel model, bool joinable);
    void hover(double startS, double endS, bool joinable);
    void gap(double startS, double endS);
    std::vector<Segment> take() { return std::move(m_segments); }

private:
    bool continues(SegmentModel model, bool hover, bool joinable) const;
    void add(double startS, double endS, SegmentModel model, const QString &name);

    std::vector<Segment> m_segments;
    int m_named = 0, m_hovers = 0, m_gaps = 0;
};

struct PreparedData;

// The segments of a project whose "segmentation.mode" is "auto": autoSegment over the prepared truth
// with the project's settings, or with "source": "rf" autoSegmentFromRf over the paired estimates.
// Leaves the project unchanged when the mode is manual.
void applyAutoSegmentation(Project &project, const PreparedData &data);

} // namespace skytrace
