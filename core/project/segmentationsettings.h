#pragma once

// "segmentation" in the project file: how the segments come about. Manual (the default) is the
// "segments" array as written; auto runs the truth-based segmenter (analysis/autosegmenter.h) or,
// with "source": "rf", the one that reads the RF estimates only (analysis/rfsegmenter.h), with these
// settings when the experiment is analysed and uses its segments as if they had been written.

#include <optional>

namespace skytrace {

// The gap limit of the truth segmentation when "max_gap_s" is not set: kDefaultMaxGapFactor × the
// truth's median step, at least kDefaultMaxGapS (1 s at 10 Hz as always; 3 s for a 1 Hz vehicle log,
// whose dropped fixes of 2 s would otherwise each cut the flight).
inline constexpr double kDefaultMaxGapS = 1.0;
inline constexpr double kDefaultMaxGapFactor = 3.0;
inline constexpr double kMaxSegmentationGapS = 86400.0; // the key's upper bound ("max_gap_s")

struct AutoSegmentSettings
{
    double penalty = 1.0; // multiplier of the BIC-like penalty; larger = fewer segments
    double minDurationS = 3.0; // shortest segment the change-point search proposes
    double smoothingS = 1.6; // width of the local fits that give the features
    double hoverSpeedMps = 1.0; // a segment slower than this on average is excluded (hover)
    // A longer step between truth samples is a gap (excluded); unset: max(kDefaultMaxGapS,
    // kDefaultMaxGapFactor × the median step), autoSegmentMaxGapS (analysis/autosegmenter.h).
    std::optional<double> maxGapS;
    double labelStepS = 0.5; // the model filters see the truth at this spacing
    double truthSigmaM = 0.3; // measurement noise of the truth for those filters (m, per axis)
    friend bool operator==(const AutoSegmentSettings &, const AutoSegmentSettings &) = default;
};

// What the automatic segmentation reads: the UAV's own GPS log (the paper's situation) or the RF
// estimates alone (the field case, analysis/rfsegmenter.h).
enum class SegmentationSource
{
    Truth,
    Rf,
};

// The segmentation from the RF estimates (docs/autosegmentation.md §6): an outlier screen, then the
// IMM's mode probabilities, smoothed and followed with hysteresis.
struct RfSegmentSettings
{
    double smoothingS = 4.0; // centred moving average of the mode probabilities
    double hysteresis = 0.1; // another mode must lead the current one by this much to take over
    double minDurationS = 5.0; // shorter runs are merged into a neighbour
    double hoverSpeedMps = 1.5; // slower than this is a hover (excluded)
    double speedWindowS = 8.0; // the speed is the slope of line fits over this window
    double maxGapS = 5.0; // a longer step between kept estimates is a gap (excluded)
    double outlierK
        = 5.0; // an estimate farther than this × the robust spread from its neighbours is a glitch
    double outlierFloorM = 15.0; // ... and farther than this (m)
    int outlierHalfWindow = 3; // neighbours on each side the screen compares with
    double pStay = 0.95; // the IMM's Markov diagonal
    friend bool operator==(const RfSegmentSettings &, const RfSegmentSettings &) = default;
};

struct SegmentationSettings
{
    bool automatic = false; // "mode": "auto" (else "manual")
    SegmentationSource source = SegmentationSource::Truth; // "source": "truth" | "rf"
    AutoSegmentSettings settings;
    RfSegmentSettings rf;
    friend bool operator==(const SegmentationSettings &, const SegmentationSettings &) = default;
};

} // namespace skytrace
