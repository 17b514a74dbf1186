#pragma once

// Interacting multiple model filter over {CV, CA, CT} (DESIGN §7 "imm"): the three EKFs run side by
// side on the whole flight, with no segmentation, and are mixed at every point through a Markov chain
// whose rows ("from" mode) keep the mode with probability pStay and share the rest equally. Mixing
// happens in the common state [x, y, vx, vy, ax, ay, ω]; a mode's missing components are padded with
// 0 and the prior variance (σ_a² for a, σ_ω² for ω), as the design says. Output per measurement: the
// combined estimate and the mode probabilities. A plain function of its inputs, like runSegmentFilter.

#include "tracking/commonstate.h"
#include "tracking/filtersettings.h"
#include "tracking/segmentfilter.h"

#include <QString>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace skytrace {

inline constexpr int kImmModes = 3; // indexed by int(MotionModel): CV, CA, CT

struct ImmSettings
{
    NoiseConvention noise = NoiseConvention::Continuous;
    // Process noise per mode, indexed by int(MotionModel) (qOmega is used by CT only). The modes are
    // nested (CA with a = 0 and CT with ω = 0 are CV), so they are told apart only if each is tight on
    // its own motion and loose on the others': CV a nearly-constant velocity (0.01 m²/s³, ≈ 0.1 m/s
    // of velocity change per second), CT a nearly-constant turn (0.001 on x, y; 0.001 rad²/s³ on ω),
    // CA the manoeuvre mode with a large jerk density (10 m²/s⁵, ≈ 3 m/s² of change in a second).
    // Chosen over a grid on simulated CV → CT → CA legs at 1 Hz, σ = 5 m (tst_imm::switching); the
    // earlier uniform 0.5 switched ~2 s later and identified CV legs worse (docs/imm.md).
    std::array<ProcessNoise, kImmModes> q { ProcessNoise { 0.01, 0.01, 0.0 },
        ProcessNoise { 10.0, 10.0, 0.0 }, ProcessNoise { 0.001, 0.001, 0.001 } };
    MeasurementNoise r;
    FilterInit init;
    double pStay = 0.95; // Markov matrix diagonal; off-diagonal (1 − pStay)/2
};

struct ImmPoint
{
    CommonState state = CommonState::Zero();
    CommonCovariance covariance = CommonCovariance::Zero();
    std::array<double, kImmModes> modeProbability {}; // after this point's update; sums to 1

    Eigen::Vector2d position() const { return state.head<2>(); }
    Eigen::Matrix2d positionCovariance() const { return covariance.topLeftCorner<2, 2>(); }
};

// nullopt if runnable; otherwise a message naming the field ("imm.q.CT.omega must be …").
std::optional<QString> validate(const ImmSettings &settings);

// Runs the IMM over time-sorted measurements; out gets one point per measurement (the first is z₀ with
// the initial mode probabilities 1/3 each). Same preconditions and allocation behaviour as
// runSegmentFilter.
void runImm(std::span<const Measurement> measurements, const ImmSettings &settings,
    std::vector<ImmPoint> &out) noexcept;

} // namespace skytrace
