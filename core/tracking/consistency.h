#pragma once

// Filter-consistency measures (DESIGN §7 "consistency"): the normalised estimation error squared of an
// output against the truth. A consistent filter has NEES ~ χ²_n on average (n = 2 for position, the
// model's state size for the full state); compare Monte Carlo averages with averageChiSquareInterval().
// NIS is produced by the filter itself (FilterPoint::nis).

#include "tracking/filtersettings.h"
#include "tracking/segmentfilter.h"

#include <Eigen/Core>

#include <limits>
#include <span>
#include <vector>

namespace skytrace {

// Number of state components of a model (CV 4, CA 6, CT 5): the dof of its full-state NEES.
int stateDimension(MotionModel model) noexcept;

// (p − p̂)ᵀ P_pos⁻¹ (p − p̂) for a truth position p. NaN if the position covariance is not positive
// definite.
double positionNees(const Eigen::Vector2d &truthPosition, const FilterPoint &estimate) noexcept;

// NEES over the components the model estimates, with truth given in the common layout
// [x, y, vx, vy, ax, ay, ω] (only the model's components are read). NaN if that block of the covariance
// is not positive definite.
double stateNees(const CommonState &truth, const FilterPoint &estimate, MotionModel model) noexcept;

// The verdicts on one run (DESIGN §7 "verdicts", docs/verdicts.md): three separate findings.
//   outliers      isolated measurements the outlier screen refused (NIS above χ²₂(nis_probability)),
//                 counted, not a fault of the filter;
//   inconsistent  the NIS of the points the screen accepted does not follow χ²₂: the whole-segment
//                 mean outside its two-sided interval, or one window of nis_window values above its
//                 bound with the multiple-window (Bonferroni) correction; false alarm ≤ false_alarm
//                 per segment whatever its length;
//   lost track    a sustained departure once outliers are discounted: the outlier screen gives the
//                 track up (refused points that agree with each other or come too many in a row, or
//                 a state out of the physical bounds) twice within 2·nis_window points; or the run's
//                 own state is not finite, or outside the physical bounds for nis_window points in a
//                 row (a glitch's pull lasts a few).
// The outlier screen is the run's filter with the NIS gate of GatingOptions at nis_probability
// (outlierScreenSettings()): where the run is right to ignore a measurement, the screen refuses it and
// goes on; where the run lost the target, the screen refuses point after point and restarts.
enum class DivergenceReason
{
    None,
    NisWindow, // inconsistent: a window's mean NIS above its corrected bound
    NisMeanHigh, // inconsistent: the segment's mean NIS above its interval
    NisMeanLow, // inconsistent: below it (the filter's covariance is too large)
    Speed, // lost track: |v| above maxSpeedMps (in the screen, or in the run for nis_window points)
    TurnRate, // lost track: |ω| above maxTurnRateRadps (the same)
    NonFinite, // lost track: the state or covariance is NaN or infinite (the run stopped there)
    Innovations // lost track: the outlier screen gave the track up twice within 2·nis_window points
};
// "nis_window", "nis_mean_high", "nis_mean_low", "speed", "turn_rate", "non_finite", "innovations"
// (report.json); "" for None.
QString divergenceReasonKey(DivergenceReason reason);

// One finding (inconsistent or lost track): why, where (index into the run, -1 for the whole-segment
// mean), the offending value and its bound.
struct ConsistencyFinding
{
    DivergenceReason reason = DivergenceReason::None;
    int index = -1; // index into the run's points where it was first seen, -1 if none or not a point
    int firstK = -1; // the 1-based k of `index` (set by the analysis, which knows the points)
    double value = std::numeric_limits<double>::quiet_NaN(); // mean NIS, speed or |ω|; the restart's k
    double bound = std::numeric_limits<double>::quiet_NaN(); // the bound it broke (lower bound: NisMeanLow)
    explicit operator bool() const noexcept { return reason != DivergenceReason::None; }
    // e.g. "mean NIS over 10 points 9.61 > 4.21 (chi-square, corrected for 51 windows) at k = 57",
    // "speed above 40 m/s from k = 12" (ASCII); empty for None.
    QString description() const;
};

// The consistency summary of one run over one segment: mean NIS and the share of NIS values outside the
// two-sided 95 % χ²₂ interval [χ²₂(0.025), χ²₂(0.975)] = [0.0506, 7.378] over the run's own points
// (NaN NIS — the first point, re-initialisations — and gated points not counted; a run with no NIS
// value has NaN mean and share), and the three findings.
struct RunConsistency
{
    bool ran = false; // false: the run does not exist (excluded segment, too few points)
    int nisCount = 0;
    double nisMean = std::numeric_limits<double>::quiet_NaN();
    double nisOutside95 = std::numeric_limits<double>::quiet_NaN();
    // What the mean test of `inconsistent` reads: the NIS of the points the outlier screen accepted
    // (not its restarts; differs from nisMean where the screen restarted on a start-up transient).
    int testedNisCount = 0;
    double testedNisMean = std::numeric_limits<double>::quiet_NaN();
    int outliers = 0; // measurements the outlier screen refused
    std::vector<int> outlierIndex; // their indices into the run
    ConsistencyFinding inconsistent;
    ConsistencyFinding lostTrack;
    int reinitializations = 0; // restarts made because the track was lost (criteria.reinitialize)
    bool lost() const noexcept { return bool(lostTrack); }
    // report.json's retired "diverged", kept equal to lost track for one version.
    bool diverged() const noexcept { return lost(); }
    // The finding report.json's first_k and reason give: lost track if any, else inconsistent.
    const ConsistencyFinding &primary() const noexcept { return lostTrack ? lostTrack : inconsistent; }
};

// The outlier screen of a run with `settings`: the same filter with the NIS gate on at
// criteria.nisProbability (3 refusals before a restart, the physical bounds of the criteria), no
// smoother. If the run is itself gated the same way, the screen is the run.
FilterSettings outlierScreenSettings(const FilterSettings &settings, const DivergenceCriteria &criteria);

// Summarises a run from its points and its outlier screen's (the screen's run over the same
// measurements; empty: no screen, so no outliers and no innovation test). `model` tells which state
// components exist (ω only for CT).
RunConsistency assessConsistency(std::span<const FilterPoint> run, std::span<const FilterPoint> screen,
    MotionModel model, const DivergenceCriteria &criteria) noexcept;

// The lost-track finding of a run alone (reason None if it kept the track).
ConsistencyFinding findLostTrack(std::span<const FilterPoint> run, std::span<const FilterPoint> screen,
    MotionModel model, const DivergenceCriteria &criteria) noexcept;

// The inconsistency finding from the NIS values of the screen's accepted points.
ConsistencyFinding findInconsistency(
    std::span<const FilterPoint> screen, const DivergenceCriteria &criteria) noexcept;

// Index of the first point whose state or covariance is not finite, or -1.
int firstNonFinite(std::span<const FilterPoint> run) noexcept;

} // namespace skytrace
