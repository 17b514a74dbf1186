#pragma once

// One mode of the IMM (tracking/immfilter.h): a model's EKF behind an interface, so that the IMM runs
// whatever modes the registry marks `inImm`. Estimates cross the interface in the common layout
// [x, y, vx, vy, ax, ay, ω]; a mode's missing components are padded with 0 and the prior variance.

#include "tracking/commonstate.h"
#include "tracking/ekf.h"

#include <cmath>
#include <numbers>

namespace skytrace {

class ImmMode
{
public:
    virtual ~ImmMode() = default;
    virtual void initialize(const Eigen::Vector2d &z) noexcept = 0;
    // The mixed estimate in, restricted to the model's components.
    virtual void importEstimate(const CommonState &x, const CommonCovariance &P) noexcept = 0;
    // Predict and update; returns log N(ν; 0, S).
    virtual double step(double T, const Eigen::Vector2d &z) noexcept = 0;
    // The estimate out, padded with 0 and `padVariance` for the components the model lacks.
    virtual void exportEstimate(
        const CommonState &padVariance, CommonState &x, CommonCovariance &P) const noexcept = 0;
};

template<typename Model>
class ImmModeFor final : public ImmMode
{
public:
    ImmModeFor(const ProcessNoise &q, NoiseConvention noise, const MeasurementNoise &r,
        const FilterInit &init) noexcept
        : m_ekf(q, noise, r, init)
    { }

    void initialize(const Eigen::Vector2d &z) noexcept override { m_ekf.initialize(z); }

    void importEstimate(const CommonState &mx, const CommonCovariance &mP) noexcept override
    {
        typename Model::State s;
        typename Model::Matrix S;
        for (int i = 0; i < Model::N; ++i) {
            s(i) = mx(Model::kCommonIndex[i]);
            for (int j = 0; j < Model::N; ++j)
                S(i, j) = mP(Model::kCommonIndex[i], Model::kCommonIndex[j]);
        }
        m_ekf.setEstimate(s, S);
    }

    double step(double T, const Eigen::Vector2d &z) noexcept override
    {
        m_ekf.predict(T);
        const auto in = m_ekf.innovation(z);
        const double logLikelihood
            = -0.5 * in.nis - std::log(2.0 * std::numbers::pi) - 0.5 * std::log(in.S.determinant());
        m_ekf.update(in);
        return logLikelihood;
    }

    void exportEstimate(
        const CommonState &padVariance, CommonState &x, CommonCovariance &P) const noexcept override
    {
        x.setZero();
        P = padVariance.asDiagonal();
        for (int i = 0; i < Model::N; ++i) {
            const int ci = Model::kCommonIndex[i];
            P(ci, ci) = 0.0;
        }
        for (int i = 0; i < Model::N; ++i) {
            const int ci = Model::kCommonIndex[i];
            x(ci) = m_ekf.state()(i);
            for (int j = 0; j < Model::N; ++j)
                P(ci, Model::kCommonIndex[j]) = m_ekf.covariance()(i, j);
        }
    }

private:
    tracking::Ekf<Model> m_ekf;
};

} // namespace skytrace
