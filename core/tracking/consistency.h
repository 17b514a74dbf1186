#pragma once

// Filter-consistency measures (DESIGN §7 "consistency"): the normalised estimation error squared of an
// output against the truth. A consistent filter has NEES ~ χ²_n on average (n = 2 for position, the
// model's state size for the full state); compare Monte Carlo averages with averageChiSquareInterval().
// NIS is produced by the filter itself (FilterPoint::nis).

#include "tracking/filtersettings.h"
#include "tracking/segmentfilter.h"

#include <Eigen/Core>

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

} // namespace skytrace
