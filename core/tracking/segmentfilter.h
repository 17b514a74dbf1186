#pragma once

// The per-segment filter run of DESIGN §5–7: one motion model, one set of parameters, the EKF from the
// first to the last measurement of the segment, with optional NIS gating and RTS smoothing. A plain
// function of its inputs, called by the analysis pipeline once per segment and run (raw / clean), by
// the headless runner and by tests alike.
//
//   std::vector<FilterPoint> filtered, smoothed;           // keep them: capacity is reused
//   if (auto problem = validate(settings)) { /* refuse, show *problem */ }
//   runSegmentFilter(measurements, settings, filtered, settings.smoother ? &smoothed : nullptr);
//   filtered[k].position() is the EKF output for measurements[k].

#include "tracking/commonstate.h"
#include "tracking/filtersettings.h"

#include <Eigen/Core>

#include <limits>
#include <span>
#include <vector>

namespace skytrace {

// One RF position estimate in the project frame: t in seconds (from t0), z = (x, y) in metres.
struct Measurement
{
    double t = 0.0;
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
};

// Why a gated run restarted at a point (FilterPoint::restart; GatingOptions).
enum class RestartCause : unsigned char
{
    None,
    Refused, // refused points that agree with each other, or maxConsecutive refusals: the track is lost
    Unconfirmed, // the point after a (re)initialisation refuted it
    Speed, // the prediction or the update left the speed bound
    TurnRate, // … the turn-rate bound
    Other // a restart made outside the filter (the analysis' re-initialisation option)
};

// The filter's output at one measurement. The estimate is in the common layout
// [x, y, vx, vy, ax, ay, ω]; components the model does not have are 0 with zero (co)variance.
struct FilterPoint
{
    CommonState state = CommonState::Zero();
    CommonCovariance covariance = CommonCovariance::Zero();
    // νᵀS⁻¹ν of this point's measurement against the prediction; NaN at the first point and wherever
    // the filter was (re)initialised. For a gated point it is the value that failed the gate.
    double nis = std::numeric_limits<double>::quiet_NaN();
    bool gated = false; // measurement rejected by the gate: the output is the prediction
    bool reinitialized = false; // filter restarted here (s = [z, 0, …], P = P₀; gated runs: z = median of the
                                // refused points)
    RestartCause restart = RestartCause::None; // why it was reinitialized (None where it was not)
    MeasurementNoise r; // the R this point's update used (settings.r unless adaptive R moved it)

    Eigen::Vector2d position() const { return state.head<2>(); }
    Eigen::Matrix2d positionCovariance() const { return covariance.topLeftCorner<2, 2>(); }
    Eigen::Vector2d velocity() const { return state.segment<2>(kVx); }
};

// Runs the EKF of settings.model over one segment's measurements (sorted by t; T = t_k − t_k−1 <= 0
// means no prediction step). filtered gets one point per measurement; the first is z₀ with covariance
// R. If `smoothed` is non-null it gets the RTS-smoothed run when settings.smoother is set (equal to
// `filtered` at the last point and at each point before a re-initialisation; nis/gated/reinitialized
// copied from the forward run), and is cleared otherwise. Vectors are resized, never shrunk in
// capacity: reuse them across calls and the only allocations are the first calls' (also for the
// smoother's internal per-thread buffers). Preconditions: validate(settings) returned nullopt and all
// inputs are finite. Should a step's state or covariance still not be finite (NaN or ±inf: a
// measurement that is not, or settings that were not validated), the run stops there: that point and
// every later one get a NaN state and covariance (no estimate; FilterPoint::position() is NaN), the
// smoothed run covers the points before it only, and assessConsistency() reports the run as diverged
// with DivergenceReason::NonFinite at that point. The call is always safe.
// Thread-safe: concurrent calls on different output vectors are fine.
void runSegmentFilter(std::span<const Measurement> measurements, const FilterSettings &settings,
    std::vector<FilterPoint> &filtered, std::vector<FilterPoint> *smoothed) noexcept;

} // namespace skytrace
