#pragma once

// The parameters of one filter run (DESIGN §6–7), as plain values: the project file fills them, the
// analysis pipeline passes them per segment to runSegmentFilter(). Nothing here is checked on
// construction; call validate() once after editing and refuse the run on a message. The names used in
// the messages and in the string conversions are the project file's (§8) so that a user can find the
// offending key.

#include <QString>

#include <optional>

namespace skytrace {

enum class MotionModel
{
    CV,
    CA,
    CT
};

// Process-noise discretisation (§6). Continuous = integrated white noise (L&J eq. 17, 22), the default;
// Discrete = piecewise-constant white acceleration (CV, CT) or jerk-like increment (CA).
enum class NoiseConvention
{
    Continuous,
    Discrete
};

// Intensities per axis. Units depend on model and convention: CV continuous m²/s³ (white acceleration
// PSD), CA continuous m²/s⁵ (white jerk PSD), discrete: variance of the per-step increment driver.
// qOmega is used by CT only (rad²/s³ continuous, rad²/s⁴ discrete).
struct ProcessNoise
{
    double qx = 1.0;
    double qy = 1.0;
    double qOmega = 0.01;
};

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
// there (so at most maxConsecutive consecutive outputs are predictions).
struct GatingOptions
{
    bool enabled = false;
    double probability = 0.99;
    int maxConsecutive = 3;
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
};

// "CV", "CA", "CT".
QString motionModelName(MotionModel model);
// Case-insensitive, surrounding blanks ignored; nullopt for anything else (including "excluded",
// which is a segment property, not a motion model).
std::optional<MotionModel> parseMotionModel(const QString &text);

// "continuous", "discrete".
QString noiseConventionName(NoiseConvention convention);
std::optional<NoiseConvention> parseNoiseConvention(const QString &text);

// nullopt if the settings can be run; otherwise one sentence naming the first offending field by its
// project-file key (e.g. "q.x must be a positive finite number, got 0"). Only the parameters the model
// uses are checked (q.omega for CT, init.sigma_a for CA, init.sigma_omega for CT).
std::optional<QString> validate(const FilterSettings &settings);

} // namespace skytrace
