#pragma once

// MultilaterationSolver locates an emitter from TDoA measurements (TdoaModel): weighted Gauss–Newton
// with Levenberg–Marquardt damping on the hyperbolic range-difference equations, in the local frame.
// Two modes: KnownAltitude solves x, y with the emitter's z given (the RF estimates are 2-D), Full3D
// solves x, y, z (needs ≥ 4 sensors, well conditioned only when the sensors are not coplanar).
// The residuals are weighted with the inverse of their correlated covariance (I + 11ᵀ), so the result
// is the maximum-likelihood position for independent Gaussian arrival-time noise.
// Start: the closed-form linearisation of Chan/Fang (unknowns p and the range to the reference; a
// linear least-squares solve when over-determined, the quadratic in that range when exactly
// determined); if that does not converge, the sensor centroid.
// solve() never throws and never allocates; on failure (non-finite input, too few measurements,
// divergence) it returns converged = false with the best position it has (possibly NaN).

#include "rf/tdoamodel.h"

#include <Eigen/Core>

#include <limits>
#include <optional>

namespace skytrace::rf {

struct MultilaterationOptions
{
    enum class Mode
    {
        KnownAltitude,
        Full3D
    };
    Mode mode = Mode::KnownAltitude;
    double altitude = 0.0; // KnownAltitude: the emitter's z, same datum as the sensors' z (m)
    double timingSigmaNs = 10.0; // arrival-time σ per sensor; only scales the reported covariance
    int maxIterations = 30;
    double stepTolerance = 1e-5; // m: converged when a step is shorter than this
};

struct MultilaterationResult
{
    Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    // CRLB at the solution for options.timingSigmaNs (m²); z row and column are 0 in KnownAltitude.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
    int iterations = 0; // Gauss–Newton iterations of the run that produced the position
    bool converged = false;
    double residualRms = std::numeric_limits<double>::quiet_NaN(); // m, range-difference residuals
};

class MultilaterationSolver
{
public:
    explicit MultilaterationSolver(MultilaterationOptions options = {});

    const MultilaterationOptions &options() const noexcept { return m_options; }

    // tdoasNs: one TDoA per measurement of the model (TdoaModel::tdoasNs order), in ns.
    MultilaterationResult solve(const TdoaModel &model, const MeasurementVector &tdoasNs) const noexcept;

    // The closed-form starting points for range differences in metres (one or two candidates; none
    // when the linear system is degenerate). Exposed for tests.
    int closedFormGuesses(const TdoaModel &model, const MeasurementVector &rangeDifferences,
        Eigen::Vector3d out[2]) const noexcept;

private:
    MultilaterationOptions m_options;
};

} // namespace skytrace::rf
