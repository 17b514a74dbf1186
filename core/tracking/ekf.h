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
    // for any gain, unlike (I−KH)P⁻). The products with I−KH are evaluated through the structure of
    // H = [I₂ 0]: (I−KH)P = P − K·P[0:2,:] and M(I−KH)ᵀ = M − M[:,0:2]·Kᵀ.
    void update(const Innovation &in) noexcept
    {
        Gain K;
        K.noalias() = m_P.template leftCols<2>() * in.Sinv;
        m_s.noalias() += K * in.nu;
        Matrix M = m_P;
        M.noalias() -= K * m_P.template topRows<2>();
        m_P = M;
        m_P.noalias() -= M.template leftCols<2>() * K.transpose();
        const Gain KR = K * m_R;
        m_P.noalias() += KR * K.transpose();
        symmetrize();
    }

    const State &state() const noexcept { return m_s; }
    const Matrix &covariance() const noexcept { return m_P; }
    // F of the last predict() (identity after initialize() or a T <= 0 step).
    const Matrix &transition() const noexcept { return m_F; }
    const Eigen::Matrix2d &measurementNoise() const noexcept { return m_R; }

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
