#pragma once

// One mode of the IMM (tracking/immfilter.h): a model's EKF behind an interface, so that the IMM runs
// whatever modes the registry marks `inImm`. Estimates cross the interface in the common layout
// [x, y, vx, vy, ax, ay, ω]; a mode's missing components are padded with 0 and the prior variance.

#include "tracking/commonstate.h"
#include "tracking/ekf.h"
#include "tracking/processnoiseblocks.h"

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
    // Predict over T s (T <= 0: no prediction).
    virtual void predict(double T) noexcept = 0;
    // The innovation of z against the prediction (kept for update()): ν, S and log N(ν; 0, S).
    virtual double innovate(const Eigen::Vector2d &z, Eigen::Vector2d &nu, Eigen::Matrix2d &S) noexcept = 0;
    // The update with the innovation of the last innovate().
    virtual void update() noexcept = 0;
    virtual void setMeasurementNoise(const MeasurementNoise &r) noexcept = 0;
    // Predict and update; returns log N(ν; 0, S).
    double step(double T, const Eigen::Vector2d &z) noexcept
    {
        Eigen::Vector2d nu;
        Eigen::Matrix2d S;
        predict(T);
        const double logLikelihood = innovate(z, nu, S);
        update();
        return logLikelihood;
    }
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

    void predict(double T) noexcept override { m_ekf.predict(T); }
    double innovate(const Eigen::Vector2d &z, Eigen::Vector2d &nu, Eigen::Matrix2d &S) noexcept override
    {
        m_innovation = m_ekf.innovation(z);
        nu = m_innovation.nu;
        S = m_innovation.S;
        return -0.5 * m_innovation.nis - std::log(2.0 * std::numbers::pi)
            - 0.5 * std::log(m_innovation.S.determinant());
    }
    void update() noexcept override { m_ekf.update(m_innovation); }
    void setMeasurementNoise(const MeasurementNoise &r) noexcept override { m_ekf.setMeasurementNoise(r); }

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
    typename tracking::Ekf<Model>::Innovation m_innovation {};
};

// A mode on s = [x, y, vx, vy] with a known manoeuvre (FixedTurnMode, FixedSpeedChangeMode): CV's
// process noise (white acceleration per axis, q.x and q.y; the third is unused), a Kalman update in
// Joseph form as the EKF's, export with zero acceleration and ω and the pad variances.
class FourStateMode : public ImmMode
{
public:
    using State = Eigen::Vector4d;
    using Matrix = Eigen::Matrix4d;

    FourStateMode(const ProcessNoise &q, NoiseConvention noise, const MeasurementNoise &r,
        const FilterInit &init) noexcept
        : m_q(q)
        , m_noise(noise)
        , m_r(r)
        , m_sigmaV2(init.sigmaV * init.sigmaV)
    { }

    void initialize(const Eigen::Vector2d &z) noexcept override
    {
        m_s.setZero();
        m_s.head<2>() = z;
        m_P = State(m_r.rx, m_r.ry, m_sigmaV2, m_sigmaV2).asDiagonal();
    }

    void importEstimate(const CommonState &x, const CommonCovariance &P) noexcept override
    {
        m_s = x.head<4>();
        m_P = P.topLeftCorner<4, 4>();
    }

    void predict(double T) noexcept override
    {
        if (!(T > 0.0))
            return;
        Matrix F = Matrix::Identity();
        m_s = propagate(m_s, T, F);
        m_P = F * m_P * F.transpose();
        const Eigen::Matrix2d blk = tracking::velocityNoiseBlock(T, m_noise);
        const double qi[2] = { m_q.qx, m_q.qy };
        for (int i = 0; i < 2; ++i) {
            m_P(i, i) += qi[i] * blk(0, 0);
            m_P(i, i + 2) += qi[i] * blk(0, 1);
            m_P(i + 2, i) += qi[i] * blk(0, 1);
            m_P(i + 2, i + 2) += qi[i] * blk(1, 1);
        }
    }

    double innovate(const Eigen::Vector2d &z, Eigen::Vector2d &nu, Eigen::Matrix2d &S) noexcept override
    {
        m_nu = z - m_s.head<2>();
        m_S = m_P.topLeftCorner<2, 2>() + measurementNoise();
        m_Sinv = m_S.inverse();
        nu = m_nu;
        S = m_S;
        const double nis = m_nu.dot(m_Sinv * m_nu);
        return -0.5 * nis - std::log(2.0 * std::numbers::pi) - 0.5 * std::log(m_S.determinant());
    }

    void update() noexcept override
    {
        const Eigen::Matrix2d R = measurementNoise();
        const Eigen::Matrix<double, 4, 2> K = m_P.leftCols<2>() * m_Sinv;
        m_s += K * m_nu;
        Matrix IKH = Matrix::Identity();
        IKH.leftCols<2>() -= K;
        m_P = IKH * m_P * IKH.transpose() + K * R * K.transpose();
        m_P = 0.5 * (m_P + m_P.transpose()).eval();
    }

    void setMeasurementNoise(const MeasurementNoise &r) noexcept override { m_r = r; }

    void exportEstimate(
        const CommonState &padVariance, CommonState &x, CommonCovariance &P) const noexcept override
    {
        x.setZero();
        P = padVariance.asDiagonal();
        P.topLeftCorner<4, 4>() = m_P;
        x.head<4>() = m_s;
        exportManoeuvre(x, P);
    }

protected:
    // s⁻ = f(s, T) and F = ∂f/∂s.
    virtual State propagate(const State &s, double T, Matrix &F) const noexcept = 0;
    // The known manoeuvre into the common state's a and ω (with zero variance).
    virtual void exportManoeuvre(CommonState &x, CommonCovariance &P) const noexcept = 0;

private:
    Eigen::Matrix2d measurementNoise() const noexcept
    {
        Eigen::Matrix2d R;
        R << m_r.rx, 0.0, 0.0, m_r.ry;
        return R;
    }
    ProcessNoise m_q;
    NoiseConvention m_noise;
    MeasurementNoise m_r;
    double m_sigmaV2;
    State m_s = State::Zero();
    Matrix m_P = Matrix::Identity();
    Eigen::Vector2d m_nu = Eigen::Vector2d::Zero();
    Eigen::Matrix2d m_S = Eigen::Matrix2d::Identity(), m_Sinv = Eigen::Matrix2d::Identity();
};

// A coordinated turn at a fixed, known rate ω₀ (Bar-Shalom's IMM-CT): the velocity rotates by ω₀T per
// step, so the model is linear and its transition exact,
//   p' = p + A v,  v' = B v,  A = [[S/ω₀, −(1−C)/ω₀], [(1−C)/ω₀, S/ω₀]],  B = [[C, −S], [S, C]],
// with S = sin(ω₀T), C = cos(ω₀T). Unlike the CT model with ω in the state it does not contain CV
// (ω₀ ≠ 0): on a straight leg it is wrong by the centripetal v·ω₀ every step, which is what lets the
// IMM's probabilities leave it after a turn. Exported with ω = ω₀.
class FixedTurnMode final : public FourStateMode
{
public:
    FixedTurnMode(double omega, const ProcessNoise &q, NoiseConvention noise, const MeasurementNoise &r,
        const FilterInit &init) noexcept
        : FourStateMode(q, noise, r, init)
        , m_omega(omega)
    { }

protected:
    State propagate(const State &s, double T, Matrix &F) const noexcept override
    {
        const double u = m_omega * T, S = std::sin(u), C = std::cos(u);
        const double a = S / m_omega, b = (C > 0.0 ? S * S / (1.0 + C) : 1.0 - C) / m_omega;
        F(0, 2) = a;
        F(0, 3) = -b;
        F(1, 2) = b;
        F(1, 3) = a;
        F(2, 2) = C;
        F(2, 3) = -S;
        F(3, 2) = S;
        F(3, 3) = C;
        return F * s;
    }

    void exportManoeuvre(CommonState &x, CommonCovariance &P) const noexcept override
    {
        x(kOmega) = m_omega;
        P(kOmega, kOmega) = 0.0;
    }

private:
    double m_omega;
};

// A speed change at a fixed, known rate a₀ (m/s², negative: slowing down) along the velocity:
//   p' = p + v T + ½ a₀ T² û,  v' = v + a₀ T û,  û = v/|v|,
// an EKF (∂û/∂v = (I − ûûᵀ)/|v|); below 0.1 m/s, where û is undefined, it predicts as CV. Like
// FixedTurnMode it does not contain CV: on a leg of constant speed it is wrong by a₀ every step.
// Exported with a = a₀ û.
class FixedSpeedChangeMode final : public FourStateMode
{
public:
    FixedSpeedChangeMode(double accel, const ProcessNoise &q, NoiseConvention noise,
        const MeasurementNoise &r, const FilterInit &init) noexcept
        : FourStateMode(q, noise, r, init)
        , m_accel(accel)
    { }

protected:
    State propagate(const State &s, double T, Matrix &F) const noexcept override
    {
        F(0, 2) = F(1, 3) = T;
        State out = s;
        out.head<2>() += T * s.segment<2>(2);
        const Eigen::Vector2d v = s.segment<2>(2);
        const double speed = v.norm();
        if (!(speed > kMinSpeed))
            return out;
        const Eigen::Vector2d u = v / speed;
        const Eigen::Matrix2d J = (Eigen::Matrix2d::Identity() - u * u.transpose()) / speed;
        out.head<2>() += 0.5 * m_accel * T * T * u;
        out.segment<2>(2) += m_accel * T * u;
        F.block<2, 2>(0, 2) += 0.5 * m_accel * T * T * J;
        F.block<2, 2>(2, 2) += m_accel * T * J;
        m_lastDirection = u;
        return out;
    }

    void exportManoeuvre(CommonState &x, CommonCovariance &P) const noexcept override
    {
        x.segment<2>(kAx) = m_accel * m_lastDirection;
        P.block<2, 2>(kAx, kAx).setZero();
    }

private:
    static constexpr double kMinSpeed = 0.1;
    double m_accel;
    mutable Eigen::Vector2d m_lastDirection = Eigen::Vector2d::Zero();
};

} // namespace skytrace
