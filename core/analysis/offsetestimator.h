#pragma once

// Clock offset between the RF estimates and the truth log (issue #15): the offset (added to every
// estimate time, as alignment.offset_s) that minimises a robust pairing error (by default the RMS of
// the errors up to three times their median; the median itself on request, see OffsetObjective). A coarse
// grid over ±searchS, then golden-section refinement inside the bracket of the best grid point; the
// confidence is a bootstrap percentile interval over the paired estimates (docs/offset.md says why
// not the curvature). The verdict is "no clear optimum" (offsetS NaN, a reason) when the logs do not
// overlap anywhere in the range, the optimum is at the edge of the range, the objective is flat or
// has a second valley as deep as the best one. Pairing is by interpolation (the project's max_gap_s),
// whatever the project's mode: exact pairing at a shifted clock would pair almost nothing.
// Pure computation on the local samples; never fails otherwise.

#include "data/alignment.h"

#include <QString>

#include <limits>
#include <vector>

namespace skytrace {

// What is minimised over the offset. Both are robust to the glitches (errors of 60–400 m from other
// emitters, ~10 %): the median of the pairing errors, and the root mean square of the errors up to
// three times that median (a robust "clean" RMSE with a threshold that follows the data). The median
// rests on one order statistic and is flat and V-shaped near the optimum; the trimmed RMS is smooth
// and averages every clean point, so it locates the optimum several times more precisely: it is the
// default (docs/offset.md has the figures).
enum class OffsetObjective
{
    Median,
    TrimmedRms
};

struct OffsetSearchSettings
{
    OffsetObjective objective = OffsetObjective::TrimmedRms;
    double trimFactor = 3.0; // TrimmedRms: errors above trimFactor × median do not count
    double searchS = 5.0; // the grid spans [-searchS, +searchS]
    double gridStepS = 0.1;
    double toleranceS = 1e-3; // golden-section stopping width
    int minPairs = 20; // fewer pairs at an offset: the logs do not overlap enough there
    int bootstrapSamples = 100;
    double bootstrapWindowS = 0.5; // the bootstrap looks for each replicate's optimum within ± this
    double bootstrapStepS = 0.05;
    quint64 seed = 1;
    double flatRise = 0.05; // the grid's objective must rise by this share of its minimum
    double valleyLevel = 0.1; // a second valley below min + this share of the range is ambiguous
};

struct OffsetEstimate
{
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    bool clear = false; // false: "no clear optimum", offsetS is NaN and reason says why
    double offsetS = kNaN;
    double objectiveM = kNaN; // the objective at offsetS
    double medianErrorM = kNaN; // the median pairing error at offsetS
    int pairs = 0; // paired estimates at offsetS
    double confidenceS = kNaN; // half-width of the 95 % bootstrap interval
    double lowS = kNaN, highS = kNaN; // that interval
    QString reason; // empty when clear
    std::vector<double> gridOffsetsS, gridMedianM; // the coarse objective (NaN: too few pairs)
};

// The objective over the horizontal errors of the pairs at `offsetS` (NaN with fewer than minPairs
// pairs).
double pairingObjective(const TruthSeries &truth, const std::vector<LocalSample> &estimates,
    const AlignmentSettings &alignment, double offsetS, OffsetObjective objective, int minPairs,
    int *pairs = nullptr, double trimFactor = 3.0);

OffsetEstimate estimateClockOffset(const TruthSeries &truth, const std::vector<LocalSample> &estimates,
    const AlignmentSettings &alignment, const OffsetSearchSettings &settings = {});

} // namespace skytrace
