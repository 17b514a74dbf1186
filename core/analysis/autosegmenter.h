#pragma once

// Automatic segmentation of the flight from the 10 Hz truth track (issue #15; docs/autosegmentation.md
// has the method and why its penalty is what it is):
// 1. the track is cut at truth gaps longer than maxGapS (each gap becomes an excluded segment; unset:
//    max(1 s, 3 × the median step), autoSegmentMaxGapS);
// 2. per sample, speed, heading rate and tangential acceleration from local linear fits over
//    smoothingS; each feature is scaled by its noise level (MAD of lag-window second differences);
// 3. PELT finds the change points of a piecewise-linear model of the three features, with a
//    BIC-like penalty (penalty × window × (2·3 + 1) · ln(n / window)) and a minimum segment duration,
//    looking back a bounded time for a segment's start (linear time on any flight); neighbours are
//    then joined while that lowers the objective, and the change points beside long segments weighed
//    again (docs/autosegmentation.md §2: the exact optimum whenever that has no segment longer than
//    the look-back, and never worse than the bounded one);
// 4. each segment is labelled excluded when its mean speed is below hoverSpeedMps (hover, take-off,
//    landing; neighbouring hovers are one), else with the registry model (the IMM's modes: CV, CA, CT) whose
//    filter, run on the truth within the segment, has the best predictive log-likelihood less ½·(state
//    size)·ln(n).
// Pure computation; never fails (too little truth gives no segment at all; a cancelled call none
// either).

#include "project/project.h"
#include "project/segmentationsettings.h"
#include "tracking/segmentfilter.h"

#include <array>
#include <limits>
#include <span>
#include <vector>

namespace skytrace {

class ProgressReporter;

// How step 3 searches: not project settings, as they change the time it takes and, beyond the bound
// docs/autosegmentation.md §2 states, not what it finds.
struct AutoSegmentSearch
{
    // A segment's start is searched within this much before its end (never less than four minimum
    // durations); a longer smooth stretch, cut there, is joined again afterwards. Infinity: the
    // exact PELT, quadratic in time on smooth flights (a 3 h orbit at 10 Hz: 68 s instead of 0.4 s).
    double maxLookbackS = 60.0;
    // Not owned; may be null. Gets the fraction done, and is polled for a cancel every 2^20 cost
    // evaluations (a few milliseconds): a cancelled call returns then, with no segment (no change
    // point).
    ProgressReporter *progress = nullptr;
};

// Segments over the truth (t in seconds from t0, x/y metres, sorted by t), named S1, S2, … (excluded
// ones "hover n", "gap n"), each ending 1 ms before the next one starts; q and r unset (defaults).
std::vector<Segment> autoSegment(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings = {},
    const AutoSegmentSearch &search = {});

// The gap limit step 1 cuts at: settings.maxGapS when set, else max(kDefaultMaxGapS, kDefaultMaxGapFactor
// × the median step between the samples of t) — 1 s for a 10 Hz log, 3 s for a 1 Hz one.
double autoSegmentMaxGapS(std::span<const double> t, const AutoSegmentSettings &settings);

// Steps 1 and 2 apart, for the tests' exact reference and the benchmarks: the gap-free blocks of the
// truth with what step 3 minimises over each. The cost of samples [a, b) of a block is, summed over
// the features, the residual sum of squares of a least-squares line in t through feature / scale;
// step 3 minimises Σ (cost + penalty) over the segments, each at least minLength samples long.
struct AutoSegmentFeatures
{
    static constexpr int kFeatures = 3; // speed (m/s), heading rate (rad/s), tangential acceleration (m/s²)
    struct Block
    {
        std::size_t begin = 0, end = 0; // truth samples [begin, end)
        std::array<double, kFeatures> scale {}; // the features' noise levels over the block
        double penalty = 0.0; // β, in the units of the cost
        bool searched = false; // false: too short for two segments, one segment as it is
    };
    std::vector<Block> blocks;
    std::array<std::vector<double>, kFeatures> features; // per truth sample
    std::size_t minLength = 2; // samples
    double stepS = 0.1; // the median step between truth samples
};
AutoSegmentFeatures autoSegmentFeatures(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings = {});

// Step 3 over one block of `features`: the change points (offsets in the block: 0, …, its length) and
// the objective they reach (NaN for a block too short to search). No change point (an empty list)
// when cancelled.
struct AutoSegmentCuts
{
    std::vector<std::size_t> cuts;
    double objective = std::numeric_limits<double>::quiet_NaN();
};
AutoSegmentCuts autoSegmentChangePoints(std::span<const double> t, const AutoSegmentFeatures &features,
    std::size_t block, const AutoSegmentSearch &search = {});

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

// How long a segment must be to hold `points` clean estimates (paired, error within maxErrorM) at
// their mean rate: points / rate, the rate being the clean estimates' steps per second of the time
// they cover, steps longer than 10 × the median step left out (gaps, where a segment has none
// anyway). 0 with fewer than two clean estimates. The floor of the automatic segmentations' minimum
// duration (issue #28: 3 s at 1 Hz gave segments of 2–5 points, which tuning fitted to their
// noise): a segment of it holds as many estimates as tuning needs on average — where detections are
// sparser than the flight's mean it can still hold fewer, and tuning then says so.
double segmentDurationForPoints(const PreparedData &data, double maxErrorM, int points);

// The segmentation settings with their minimum durations raised to segmentDurationForPoints: the
// truth source's for `points` clean estimates, the RF source's (which reads no truth) for `points` of
// all the paired estimates.
SegmentationSettings withMinimumPoints(
    SegmentationSettings settings, const PreparedData &data, double maxErrorM, int points);

// The clean estimates an automatically proposed segment should hold: what tuning needs to fit the
// process noise of any model (minimumTuningPointsForAnyModel, analysis/tuning.h), with r too when
// the project's "tuning" fits it.
int minimumAutoSegmentPoints(const Project &project);

// The segments of a project whose "segmentation.mode" is "auto": autoSegment over the prepared truth
// with the project's settings, or with "source": "rf" autoSegmentFromRf over the paired estimates,
// the minimum durations raised to hold minimumAutoSegmentPoints(project) estimates
// (withMinimumPoints). Leaves the project unchanged when the mode is manual.
void applyAutoSegmentation(Project &project, const PreparedData &data);

} // namespace skytrace
