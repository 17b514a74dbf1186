#pragma once

// Pairs RF estimates with truth by time (DESIGN §4). Both inputs are in the local frame already and
// sorted by time. Unpaired estimates are counted, never silently lost.

#include "data/timestamp.h"

#include <Eigen/Core>
#include <QString>

#include <optional>
#include <vector>

namespace skytrace {

enum class AlignmentMode
{
    Exact,
    Nearest,
    Interpolate
};

QString alignmentModeName(AlignmentMode mode);
std::optional<AlignmentMode> parseAlignmentMode(const QString &name);

struct AlignmentSettings
{
    AlignmentMode mode = AlignmentMode::Interpolate;
    double toleranceS = 0.05; // nearest: max |Δt|
    double maxGapS = 0.5; // interpolate: max spacing of the bracketing truth samples
    double offsetS = 0.0; // added to every estimate time before pairing
    // "offset_s": "auto" — prepareData estimates the offset (analysis/offsetestimator.h) within
    // ±searchS and pairs with it; offsetS is then only the value shown before the estimate.
    bool offsetAuto = false;
    double searchS = 5.0;
};

// A local-frame sample: time and east/north position in metres.
struct LocalSample
{
    TimeNs t = 0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct PairedPoint
{
    int estimateIndex = -1; // index into the estimate series
    TimeNs t = 0; // estimate time after the offset
    Eigen::Vector2d truth; // truth position at t
    Eigen::Vector2d estimate;
};

struct AlignmentResult
{
    std::vector<PairedPoint> pairs;
    int unpaired = 0; // estimates that found no truth partner
    int outsideTruthSpan = 0; // of those, how many lie before the first or after the last truth sample
};

// Truth and estimates must each be sorted by time (the readers guarantee it).
AlignmentResult alignEstimatesToTruth(const std::vector<LocalSample> &truth,
    const std::vector<LocalSample> &estimates, const AlignmentSettings &settings);

} // namespace skytrace
