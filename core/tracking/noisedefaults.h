#pragma once

// Default filter parameters from the data (DESIGN §6), used when a segment's q or r is omitted and by
// the "estimate from truth" button: process noise from the truth track inside the segment, measurement
// noise from the RF errors of the segment's clean points. Pure functions; empty or too short inputs
// give the floors, never NaN.

#include "tracking/filtersettings.h"

#include <QString>

#include <optional>
#include <span>

namespace skytrace {

inline constexpr double kProcessNoiseFloor = 1e-3; // every q component
inline constexpr double kMeasurementNoiseFloor = 1.0; // m², every r component
// Below this speed (m/s) the heading of a finite-difference velocity is noise; such samples give no
// turn rate (a hovering take-off would otherwise dominate var(ω)).
inline constexpr double kMinSpeedForHeading = 0.5;

// Truth-derived q. Finite differences over the samples in order, skipping pairs with Δt <= 0:
//   v_k = (p_k+1 − p_k)/(t_k+1 − t_k), placed at τ_k = (t_k + t_k+1)/2;
//   a_k = (v_k+1 − v_k)/(τ_k+1 − τ_k);
//   ω_k = wrap(θ_k+1 − θ_k)/(τ_k+1 − τ_k), θ = atan2(vy, vx), wrap to (−π, π] (= unwrapping), only
//         where both speeds are >= kMinSpeedForHeading.
// Variances are sample variances (N−1, as the statistics of §4). q = (var vx, var vy) for the models
// whose registry entry says TruthNoise::VelocityVariance (CV, CT), (var ax, var ay) for
// AccelerationVariance (CA). third = var ω, unless the model's third parameter is not a turn-rate
// noise (then its registry default).
// Each component is floored at kProcessNoiseFloor. t, x, y must have the same length (the shortest
// is used otherwise).
ProcessNoise defaultProcessNoise(
    MotionModel model, std::span<const double> t, std::span<const double> x, std::span<const double> y);

enum class MeasurementNoisePreset
{
    MeanSquare, // r = mean(e²): the variance of a zero-mean error (default)
    PaperLiteral // r = mean|e| used as m², as the paper's text reads
};
// "mean-square", "paper-literal".
QString measurementNoisePresetName(MeasurementNoisePreset preset);
std::optional<MeasurementNoisePreset> parseMeasurementNoisePreset(const QString &text);

// Per-axis r from the errors e = estimate − truth of the segment's clean points, floored at
// kMeasurementNoiseFloor. Non-finite errors are ignored.
MeasurementNoise defaultMeasurementNoise(std::span<const double> ex, std::span<const double> ey,
    MeasurementNoisePreset preset = MeasurementNoisePreset::MeanSquare);

} // namespace skytrace
