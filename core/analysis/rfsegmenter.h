#pragma once

// Automatic segmentation from the RF estimates alone (issue #15, the field case: no GPS log of the
// UAV; docs/autosegmentation.md §6 has the method and what it achieves):
// 1. an outlier screen (a Hampel filter in 2-D): an estimate farther from the median of its
//    neighbours than outlierK × the flight's robust spread of those distances (and outlierFloorM) is
//    taken for a glitch and left out;
// 2. R per axis from the kept estimates' residuals against the line through their neighbours (MAD);
// 3. the IMM (tracking/immfilter.h) over the kept estimates with that R and its defaults: CV, turns at
//    fixed rates ±ω₀ (their probabilities are CT's) and CA, a per-second Markov chain of p_stay;
// 4. its mode probabilities, from a run forward and one backward in time (μ_f · μ_b / μ̄), smoothed
//    by a centred moving average over smoothingS; per estimate the leading mode, followed with hysteresis
//    (another mode takes over only when it leads by `hysteresis`); where the speed (line fits of the kept
//    estimates over speedWindowS) is below hoverSpeedMps a hover (excluded);
// 5. runs shorter than minDurationS merged into their longer neighbour, each run labelled with the
//    mode of highest mean probability over it; steps longer than maxGapS are excluded gaps.
// Pure computation; never fails (too few estimates give no segment at all).

#include "project/project.h"
#include "project/segmentationsettings.h"
#include "tracking/segmentfilter.h"

#include <array>
#include <span>
#include <vector>

namespace skytrace {

struct RfSegmentation
{
    // Named S1, S2, … (excluded ones "hover n", "gap n") like autoSegment's, each ending 1 ms before
    // the next one starts; they cover the estimates' time span.
    std::vector<Segment> segments;
    std::vector<char> outlier; // per measurement: 1 = left out by the screen (a glitch)
    MeasurementNoise r; // the R the IMM ran with
    // Per measurement (NaN for outliers): the smoothed mode probabilities (by int(MotionModel)) and
    // the fitted speed (m/s), as the labels were read from them.
    std::vector<std::array<double, kMotionModelCount>> probability;
    std::vector<double> speedMps;
};

// measurements: time-sorted (t in seconds from t0, positions in the local frame).
RfSegmentation autoSegmentFromRf(
    std::span<const Measurement> measurements, const RfSegmentSettings &settings = {});

struct ImmSettings;

// The same with the IMM's mode set, q and turn rates taken from `imm` (its r and p_stay are replaced by
// the estimated R and settings.pStay); the one above passes ImmSettings {} (tst_rfsegmenter's grid).
RfSegmentation autoSegmentFromRf(
    std::span<const Measurement> measurements, const RfSegmentSettings &settings, const ImmSettings &imm);

struct PreparedData;

// The paired RF estimates as the segmenter reads them (pair times after the offset, seconds from t0).
std::vector<Measurement> rfMeasurements(const PreparedData &data);

// How well `other` reproduces `reference` (two segmentations of one flight): the share of the
// reference's boundaries with one of other's within toleranceS, the share of other's boundaries
// with one of the reference's within toleranceS, and the share of the time both cover (sampled
// every 0.1 s) where they give the same model (excluded counts as a model).
struct SegmentationAgreement
{
    double boundaryRecall = 0.0;
    double boundaryPrecision = 0.0;
    double labelAgreement = 0.0;
    double coveredS = 0.0;
};
SegmentationAgreement compareSegmentations(
    const std::vector<Segment> &reference, const std::vector<Segment> &other, double toleranceS);

} // namespace skytrace
