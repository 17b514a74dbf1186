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

// Why a run was judged diverged.
enum class DivergenceReason
{
    None,
    Nis, // windowed mean NIS above its bound
    Speed, // |v| above maxSpeedMps
    TurnRate, // |ω| above maxTurnRateRadps
    NonFinite // the state or covariance is NaN or infinite: the run stopped there (runSegmentFilter)
};
// "nis", "speed", "turn_rate", "non_finite" (report.json); "" for None.
QString divergenceReasonKey(DivergenceReason reason);

// The consistency summary of one run over one segment: mean NIS, the share of NIS values outside the
// two-sided 95 % χ²₂ interval [χ²₂(0.025), χ²₂(0.975)] = [0.0506, 7.378], and the first point (index
// into the run) where it diverged. NIS values that are NaN (the first point, re-initialisations) are
// not counted, nor are gated points (their NIS is the value the gate refused); a run with no NIS value has
// NaN mean and share.
struct RunConsistency
{
    bool ran = false; // false: the run does not exist (excluded segment, too few points)
    int nisCount = 0;
    double nisMean = std::numeric_limits<double>::quiet_NaN();
    double nisOutside95 = std::numeric_limits<double>::quiet_NaN();
    DivergenceReason reason = DivergenceReason::None;
    int firstIndex = -1; // index into the run's points where divergence was first detected, -1 if none
    double value = std::numeric_limits<double>::quiet_NaN(); // the offending windowed NIS, speed or |ω|
    double bound = std::numeric_limits<double>::quiet_NaN(); // the bound it exceeded
    int reinitializations = 0; // restarts made because of divergence (criteria.reinitialize)
    int firstK = -1; // the 1-based k of firstIndex (set by the analysis, which knows the points)
    bool diverged() const noexcept { return reason != DivergenceReason::None; }
    // e.g. "windowed mean NIS 37.2 > 4.53 (chi-square bound) at k = 57", "non-finite state at k = 2"
    // (ASCII); empty when not diverged.
    QString description() const;
};

// Summarises a run; `model` tells which state components exist (ω only for CT). A run with a
// non-finite point is diverged with reason NonFinite at the first one, whatever diverged before it:
// the points from there have no estimate, which the summary must not hide behind an earlier NIS.
RunConsistency assessConsistency(
    std::span<const FilterPoint> run, MotionModel model, const DivergenceCriteria &criteria) noexcept;

// Index of the first point from which the run is diverged (see DivergenceCriteria; a non-finite
// state or covariance is NonFinite), or -1; for the NIS criterion the last point of the first
// offending window. Sets reason/value/bound when found.
int firstDivergence(std::span<const FilterPoint> run, MotionModel model, const DivergenceCriteria &criteria,
    RunConsistency *out = nullptr) noexcept;

// Index of the first point whose state or covariance is not finite, or -1.
int firstNonFinite(std::span<const FilterPoint> run) noexcept;

} // namespace skytrace
