#pragma once

// Interacting multiple model filter (DESIGN §7 "imm") over the registry's models marked inImm ({CV, CA,
// CT}): their EKFs run side by side on the whole flight, with no segmentation, and are mixed at every
// point through a Markov chain whose rows ("from" mode) keep the mode with probability pStay and share
// the rest equally. Mixing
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

// The registry's immQ of every model, indexed by int(MotionModel).
std::array<ProcessNoise, kMotionModelCount> defaultImmProcessNoise();

struct ImmSettings
{
    NoiseConvention noise = NoiseConvention::Continuous;
    // Process noise per mode, indexed by int(MotionModel) (models not in the IMM ignore theirs). The
    // defaults (the registry's immQ, docs/imm.md) are tight on each mode's own motion: the modes are
    // nested (CA with a = 0 and CT with ω = 0 are CV), so they are told apart only that way.
    std::array<ProcessNoise, kMotionModelCount> q = defaultImmProcessNoise();
    MeasurementNoise r;
    FilterInit init;
    double pStay = 0.95; // Markov matrix diagonal; off-diagonal (1 − pStay)/(modes − 1)
};

struct ImmPoint
{
    CommonState state = CommonState::Zero();
    CommonCovariance covariance = CommonCovariance::Zero();
    // After this point's update, indexed by int(MotionModel); sums to 1 (0 for models not in the IMM).
    std::array<double, kMotionModelCount> modeProbability {};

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
