#pragma once

// Extended Kalman filter of DESIGN §7 for one motion model, with H = [I₂ 0] and R = diag(r_x, r_y).
// Templated on the model (CvModel, CaModel, CtModel) so that every matrix is fixed-size and lives in
// the object: no heap allocation, no exceptions. The caller drives it (runSegmentFilter, the IMM, the
// tests): initialize() at the first point, then predict() and innovation()/update() per point; the
// caller decides whether to update (gating). Inputs must be finite; the settings must have passed
// validate() (positive variances), otherwise the results are NaN, never a crash.

#include "tracking/filtersettings.h"

#include <Eigen/Core>
#include <Eigen/LU>

namespace skytrace::tracking {

template<typename Model>
class Ekf
{
public:
    static constexpr int N = Model::N;
    using State = typename Model::State;
    using Matrix = typename Model::Matrix;
    using Gain = Eigen::Matrix<double, N, 2>;

    struct Innovation
    {
        Eigen::Vector2d nu; // z − H s⁻
        Eigen::Matrix2d S; // H P⁻ Hᵀ + R
        Eigen::Matrix2d Sinv; // S⁻¹, reused by the update
        double nis; // νᵀ S⁻¹ ν
    };

    Ekf() noexcept
        : Ekf(ProcessNoise {}, NoiseConvention::Continuous, MeasurementNoise {}, FilterInit {})
    { }

    Ekf(const ProcessNoise &q, NoiseConvention convention, const MeasurementNoise &r,
        const FilterInit &init) noexcept
        : m_q(q)
        , m_convention(convention)
        , m_initialVariances(Model::initialVariances(r, init))
    {
        m_R << r.rx, 0.0, 0.0, r.ry;
        initialize(Eigen::Vector2d::Zero());
    }

    // s₀ = [z, 0, …], P₀ = diag(r_x, r_y, σ_v², σ_v²[, σ_a², σ_a²][, σ_ω²]) (§7).
    void initialize(const Eigen::Vector2d &z) noexcept
    {
        m_s.setZero();
        m_s.template head<2>() = z;
        m_P = m_initialVariances.asDiagonal();
        m_F.setIdentity();
    }

    // s⁻ = f(s, T), P⁻ = F P Fᵀ + Q(T). T <= 0 (duplicate or out-of-order time) leaves s and P as they
    // are and sets F = I, so that the smoother sees an identity step.
    void predict(double T) noexcept
    {
        if (!(T > 0.0)) {
            m_F.setIdentity();
            return;
        }
        m_s = Model::propagate(m_s, T, m_q, m_F);
        Model::predictCovariance(m_P, m_F, T); // F P Fᵀ, exploiting F's sparsity
        m_P += Model::Q(T, m_q, m_convention);
        symmetrize();
    }

    Innovation innovation(const Eigen::Vector2d &z) const noexcept
    {
        Innovation in;
        in.nu = z - m_s.template head<2>();
        in.S = m_P.template topLeftCorner<2, 2>() + m_R;
        in.Sinv = in.S.inverse(); // closed form for 2×2
        in.nis = in.nu.dot(in.Sinv * in.nu);
        return in;
    }

    // s = s⁻ + K ν, Joseph form P = (I−KH) P⁻ (I−KH)ᵀ + K R Kᵀ (stays symmetric positive definite
    // for any gain, unlike P⁻ − K S Kᵀ), written through the structure of H = [I₂ 0] and R = diag:
    // with U = P⁻Hᵀ (P⁻'s first two columns), K = U S⁻¹ and L = (I−KH)P⁻Hᵀ = U − K·U[0:2,:],
    //   P = P⁻ − K Uᵀ − L Kᵀ + K R Kᵀ = P⁻ − [K L]·[U − K R, K]ᵀ,
    // one N×4 by 4×N product instead of three N×2 by 2×N products and two copies (bench_ekf:
    // BM_EkfStep; tst_ekf::updateMatchesDenseJoseph checks it against the dense form to 1e-12).
    void update(const Innovation &in) noexcept
    {
        const Gain U = m_P.template leftCols<2>();
        Eigen::Matrix<double, N, 4> left; // [K L]
        auto K = left.template leftCols<2>();
        K.noalias() = U * in.Sinv;
        m_s.noalias() += K * in.nu;
        auto L = left.template rightCols<2>();
        L = U;
        L.noalias() -= K * U.template topRows<2>();
        Eigen::Matrix<double, N, 4> right; // [U − K R, K]
        right.col(0) = U.col(0) - m_R(0, 0) * K.col(0);
        right.col(1) = U.col(1) - m_R(1, 1) * K.col(1);
        right.template rightCols<2>() = K;
        m_P.noalias() -= left * right.transpose();
        symmetrize();
    }

    const State &state() const noexcept { return m_s; }
    const Matrix &covariance() const noexcept { return m_P; }
    // F of the last predict() (identity after initialize() or a T <= 0 step).
    const Matrix &transition() const noexcept { return m_F; }
    const Eigen::Matrix2d &measurementNoise() const noexcept { return m_R; }

    // Replaces R (adaptive R); the variances must be positive.
    void setMeasurementNoise(const MeasurementNoise &r) noexcept { m_R << r.rx, 0.0, 0.0, r.ry; }

    // Replaces the estimate (IMM mixing). P must be symmetric positive definite.
    void setEstimate(const State &s, const Matrix &P) noexcept
    {
        m_s = s;
        m_P = P;
    }

private:
    // Round-off makes the products slightly asymmetric; left alone it accumulates over long runs.
    void symmetrize() noexcept
    {
        const Matrix Pt = m_P.transpose();
        m_P = 0.5 * (m_P + Pt);
    }

    ProcessNoise m_q;
    NoiseConvention m_convention;
    State m_initialVariances;
    Eigen::Matrix2d m_R;
    State m_s;
    Matrix m_P;
    Matrix m_F;
};

} // namespace skytrace::tracking
