#pragma once

// "segmentation" in the project file: how the segments come about. Manual (the default) is the
// "segments" array as written; auto runs the truth-based segmenter (analysis/autosegmenter.h) with
// these settings when the experiment is analysed and uses its segments as if they had been written.

namespace skytrace {

struct AutoSegmentSettings
{
    double penalty = 1.0; // multiplier of the BIC-like penalty; larger = fewer segments
    double minDurationS = 3.0; // shortest segment the change-point search proposes
    double smoothingS = 1.6; // width of the local fits that give the features
    double hoverSpeedMps = 1.0; // a segment slower than this on average is excluded (hover)
    double maxGapS = 1.0; // a longer step between truth samples is a gap (excluded)
    double labelStepS = 0.5; // the model filters see the truth at this spacing
    double truthSigmaM = 0.3; // measurement noise of the truth for those filters (m, per axis)
    friend bool operator==(const AutoSegmentSettings &, const AutoSegmentSettings &) = default;
};

struct SegmentationSettings
{
    bool automatic = false; // "mode": "auto" (else "manual")
    AutoSegmentSettings settings;
    friend bool operator==(const SegmentationSettings &, const SegmentationSettings &) = default;
};

} // namespace skytrace
