#pragma once

// The parameters of one filter run (DESIGN §6–7), as plain values: the project file fills them, the
// analysis pipeline passes them per segment to runSegmentFilter(). Nothing here is checked on
// construction; call validate() once after editing and refuse the run on a message. The names used in
// the messages and in the string conversions are the project file's (§8) so that a user can find the
// offending key.

#include "tracking/motionmodel.h"

#include <QString>

#include <optional>

namespace skytrace {

// Process-noise discretisation (§6). Continuous = integrated white noise (L&J eq. 17, 22), the default;
// Discrete = piecewise-constant white acceleration (CV, CT) or jerk-like increment (CA).
enum class NoiseConvention
{
    Continuous,
    Discrete
};

// Intensities per axis. Units depend on model and convention: CV continuous m²/s³ (white acceleration
// PSD), CA continuous m²/s⁵ (white jerk PSD), discrete: variance of the per-step increment driver.
// `third` is the model's own third parameter where it has one (its registry entry's `third`: CT's
// q_ω in rad²/s³ continuous, rad²/s⁴ discrete, project key "omega"); models without one ignore it.
struct ProcessNoise
{
    double qx = 1.0;
    double qy = 1.0;
    double third = 0.01;
};

// The values validate() and the project file accept for q (q.x, q.y, and a third parameter that is a
// variance, CT's q_ω) and r (m²). Numerically a step stays finite far beyond them: F P Fᵀ + Q and the
// update need Q and R finite and R positive, and the coupled form's 2×2 S⁻¹ (det S ≈ r_x r_y) and the
// NIS (ν²/r for ν up to 10⁷ m) do not overflow for r ≥ 1e-150; q and r of 1e308 overflow P to inf.
// The bounds are tighter, at what a setting can mean: a q below 1e-12 is no process noise at all, an r
// below 1e-8 m² an RF position better than 0.1 mm, and above 1e12 (a σ of 10⁶ m) neither is a
// flight's. The defaults from the data (noisedefaults.h) are floored well inside, also after tuning
// (6 decades down from the floors: q 1e-9, r 1e-6). Whether a run stays finite depends on the data
// too (a step of hours makes CT's S singular in double precision): what the key ranges cannot
// exclude, runSegmentFilter stops and reports.
inline constexpr double kMinProcessNoise = 1e-12;
inline constexpr double kMaxProcessNoise = 1e12;
inline constexpr double kMinMeasurementNoise = 1e-8; // m²
inline constexpr double kMaxMeasurementNoise = 1e12; // m²

// Measurement noise variances of the RF position estimate, m².
struct MeasurementNoise
{
    double rx = 1.0;
    double ry = 1.0;
};

// Prior standard deviations of the components that the first measurement does not observe (§7).
struct FilterInit
{
    double sigmaV = 10.0; // m/s
    double sigmaA = 3.0; // m/s²
    double sigmaOmega = 0.3; // rad/s
};

// NIS gate (§7 "gating"). A point whose NIS exceeds χ²₂(probability) is not used for the update; after
// maxConsecutive such points in a row, the next point that fails the gate re-initialises the filter
// at the component-wise median of the refused points and itself (so at most maxConsecutive consecutive
// outputs are predictions, and one glitch cannot become the new start).
// Two rules keep a gated run from coasting on a wrong start: a point that fails the gate right after a
// (re)initialisation restarts the filter there (one unconfirmed point is no track), and a predicted
// state outside the physical bounds (speed, |ω| for CT: "filter.bounds") restarts it at once.
struct GatingOptions
{
    bool enabled = false;
    double probability = 0.99;
    int maxConsecutive = 3;
    double maxSpeedMps = 40.0; // the analysis copies filter.bounds here
    double maxTurnRateRadps = 1.5;
};

// Innovation-adaptive R ("filter.adaptive_r", issue #15; docs/adaptive-r.md): windowed covariance
// matching (Mehra 1970; Mohamed & Schwarz 1999). After each accepted update the filter keeps ν and
// H P⁻ Hᵀ of the last `window` updates and, once it has `window` / 2 of them, runs on
// R̂ = mean(ν νᵀ) − mean(H P⁻ Hᵀ) per axis (diagonal, as R is), floored at floorM² so that it
// stays positive. The segment's r (configured or the DESIGN §6 default) is where it starts.
inline constexpr int kMaxAdaptiveWindow = 256;
struct AdaptiveR
{
    bool enabled = false;
    int window = 30; // updates, 4 … kMaxAdaptiveWindow
    double floorM = 0.5; // σ floor per axis (m)
    friend bool operator==(const AdaptiveR &, const AdaptiveR &) = default;
};

// The verdict criteria of one filter run ("filter.bounds" and "filter.divergence" in the project file;
// the tests and their false-alarm rates in consistency.h and docs/verdicts.md). A NIS above
// χ²₂(nisProbability) is an outlier; the inconsistency test on the other NIS values has a false-alarm
// probability of at most `falseAlarm` per segment, whatever its length, its window test using windows
// of `nisWindow` values; the track is lost where the state leaves the physical bounds (speed above
// maxSpeedMps, |ω| above maxTurnRateRadps for CT) for more than a transient, stops being finite, or the
// outlier screen gives it up twice within nisWindow points.
inline constexpr int kMaxNisWindow = 64;
struct DivergenceCriteria
{
    double maxSpeedMps = 40.0;
    double maxTurnRateRadps = 1.5;
    int nisWindow = 10; // 1…kMaxNisWindow
    double nisProbability = 0.999; // the outlier gate
    double falseAlarm = 0.01; // per segment, (0, 0.5]
    bool reinitialize = false; // restart the run where it lost track (off: the paper's runs)
    friend bool operator==(const DivergenceCriteria &, const DivergenceCriteria &) = default;
};

struct FilterSettings
{
    MotionModel model = MotionModel::CV;
    NoiseConvention noise = NoiseConvention::Continuous;
    ProcessNoise q;
    MeasurementNoise r;
    FilterInit init;
    GatingOptions gating;
    bool smoother = false; // also compute the RTS-smoothed run (see runSegmentFilter)
    AdaptiveR adaptiveR;
};

// The registry's name ("CV", "CA", "CT", …).
QString motionModelName(MotionModel model);
// Case-insensitive, surrounding blanks ignored; nullopt for anything else (including "excluded",
// which is a segment property, not a motion model).
std::optional<MotionModel> parseMotionModel(const QString &text);

// "continuous", "discrete".
QString noiseConventionName(NoiseConvention convention);
std::optional<NoiseConvention> parseNoiseConvention(const QString &text);

// nullopt if the settings can be run; otherwise one sentence naming the first offending field by its
// project-file key (e.g. "q.x must be a positive finite number, got 0", "q.tau must be from 0.001 to
// 1e+06, got 1e-300"). Only the parameters the model uses are checked (its registry entry: the third q
// parameter and its range, init.sigma_a, init.sigma_omega); q and r within the k…Noise ranges above.
std::optional<QString> validate(const FilterSettings &settings);
// The same for the divergence criteria, with the project-file keys ("bounds.max_speed_mps", …).
std::optional<QString> validate(const DivergenceCriteria &criteria);

} // namespace skytrace
