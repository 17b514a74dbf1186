#pragma once

// Interacting multiple model filter (DESIGN §7 "imm"; docs/imm.md): EKFs of several motion modes run
// side by side on the whole flight, with no segmentation, and are mixed at every point through a
// Markov chain. Two mode sets:
// - Nested: the registry's models marked inImm ({CV, CA, CT with ω in the state}); CA with a = 0 and CT
//   with ω = 0 are CV, so a straight leg after a manoeuvre is fitted as well by the richer mode.
// - FixedTurns (the default): CV, coordinated turns at fixed rates ±ω₀ for every ω₀ of turnRates
//   (Bar-Shalom's IMM-CT: linear, exact transition; they do not contain CV) and CA for speed changes.
//   The fixed-rate turn modes' probabilities add up to CT's in ImmPoint::modeProbability.
// The chain is per second: a mode is kept over a step of T seconds with probability pStay^T, the rest
// shared equally by the other modes, so switching does not depend on the sample rate. Mixing happens
// in the common state [x, y, vx, vy, ax, ay, ω]; a mode's missing components are padded with 0 and the
// prior variance (σ_a² for a, σ_ω² for ω; a fixed-rate turn mode reports ω = ±ω₀ with variance 0).
// Output per measurement: the combined estimate and the mode probabilities. A plain function of its
// inputs, like runSegmentFilter.

#include "tracking/commonstate.h"
#include "tracking/filtersettings.h"
#include "tracking/segmentfilter.h"

#include <QString>

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace skytrace {

enum class ImmModeSet
{
    Nested, // the registry's inImm models: CV, CA, CT
    FixedTurns, // CV, CT at ±ω₀ for each ω₀ of ImmSettings::turnRates, CA
};

// The default q per mode, indexed by int(MotionModel): the registry's immQ for Nested; for FixedTurns
// the same except CA's x, y (30 m²/s⁵ instead of 10, docs/imm.md).
std::array<ProcessNoise, kMotionModelCount> defaultImmProcessNoise(
    ImmModeSet modeSet = ImmModeSet::FixedTurns);

// At most this many turn rates in ImmSettings::turnRates and speed changes in speedChanges (each
// gives two modes).
inline constexpr int kMaxImmTurnRates = 3;
inline constexpr int kMaxImmSpeedChanges = 2;

struct ImmSettings
{
    NoiseConvention noise = NoiseConvention::Continuous;
    ImmModeSet modeSet = ImmModeSet::FixedTurns;
    // Process noise per mode, indexed by int(MotionModel) (models not in the IMM ignore theirs; for
    // FixedTurns q[CT]'s x, y are the fixed-rate turn modes' and its third is unused). The defaults
    // (docs/imm.md) are those of FixedTurns; a Nested IMM should take defaultImmProcessNoise(Nested).
    std::array<ProcessNoise, kMotionModelCount> q = defaultImmProcessNoise();
    MeasurementNoise r;
    FilterInit init;
    // Probability of keeping the mode over one second: over a step of T s the Markov matrix diagonal
    // is pStay^T, the off-diagonal (1 − pStay^T)/(modes − 1). (At 1 Hz the per-step matrix of before.)
    double pStay = 0.99;
    // FixedTurns: |ω₀| (rad/s) of the fixed-rate turn modes, each run at +ω₀ and −ω₀ (1 to
    // kMaxImmTurnRates values; default docs/imm.md).
    std::vector<double> turnRates { 0.3 };
    // FixedTurns: |a₀| (m/s²) of speed-change modes along the velocity at ±a₀ (0 to
    // kMaxImmSpeedChanges values; q as the turns'), reported as CA, and whether CA itself is a mode.
    std::vector<double> speedChanges {};
    bool caMode = true;
    // NIS gate on the mixture's predicted measurement (moment-matched over the modes with the mixing
    // weights): a refused point is not used for the update (every mode keeps its prediction, the mode
    // probabilities their predicted values); after maxConsecutive refusals in a row, or when the
    // first point after a (re)start is refused, every mode restarts at the median of the refused
    // points and the current one. Off by default (the IMM of the paper-shaped runs sees what it is
    // given); maxSpeedMps and maxTurnRateRadps are not used.
    GatingOptions gating;
    // Robust innovation-adaptive R: per axis the median of ν² over the last `window` innovations,
    // refused ones included, less the mean prior position variance (immfilter.cpp, RobustRWindow).
    AdaptiveR adaptiveR;
};

struct ImmPoint
{
    CommonState state = CommonState::Zero();
    CommonCovariance covariance = CommonCovariance::Zero();
    // After this point's update, indexed by int(MotionModel); sums to 1 (0 for models not in the IMM;
    // CT is the sum over the fixed-rate turn modes of FixedTurns).
    std::array<double, kMotionModelCount> modeProbability {};
    // With ImmSettings::gating: the mixture's NIS (NaN at the first point and at restarts), whether
    // the point was refused, whether the modes restarted there.
    double nis = std::numeric_limits<double>::quiet_NaN();
    bool gated = false;
    bool reinitialized = false;

    Eigen::Vector2d position() const { return state.head<2>(); }
    Eigen::Matrix2d positionCovariance() const { return covariance.topLeftCorner<2, 2>(); }
};

// nullopt if runnable; otherwise a message naming the field ("imm.q.CT.omega must be …").
std::optional<QString> validate(const ImmSettings &settings);

// Runs the IMM over time-sorted measurements; out gets one point per measurement (the first is z₀ with
// equal initial mode probabilities). Same preconditions and allocation behaviour as
// runSegmentFilter.
void runImm(std::span<const Measurement> measurements, const ImmSettings &settings,
    std::vector<ImmPoint> &out) noexcept;

} // namespace skytrace
