#pragma once

// Extended Kalman filter of DESIGN §7 for one motion model, with H = [I₂ 0] and R = diag(r_x, r_y).
// Templated on the model (CvModel, CaModel, CtModel) so that every matrix is fixed-size and lives in
// the object: no heap allocation, no exceptions. The caller drives it (runSegmentFilter, the IMM, the
// tests): initialize() at the first point, then predict() and innovation()/update() per point; the
// caller decides whether to update (gating). Inputs must be finite; the settings must have passed
// validate() (positive variances), otherwise the results are NaN, never a crash.
//
// Per-axis form. A model whose x and y evolve alike and apart (CV, CA, Singer: state index a + 2k is
// axis a's k-th derivative, F and Q have no x–y terms; it declares kAxisStates and predictAxes) keeps
// P free of x–y terms as long as P₀ and R are diagonal, which they are in a segment filter. While that
// holds the filter runs as two independent filters of kAxisStates states with a scalar measurement
// each: the same equations, a third less time (bench_ekf: BM_EkfStep vs BM_EkfStepCoupled). IMM mixing
// couples the axes (setEstimate with x–y terms); from then on the coupled form runs, until the next
// initialize(). tst_ekf::axisFormMatchesCoupledForm checks the two forms agree to 1e-12 over long runs.

#include "tracking/filtersettings.h"

#include <Eigen/Core>
#include <Eigen/LU>

#include <limits>

namespace skytrace::tracking {

template<typename Model>
class Ekf
{
public:
    static constexpr int N = Model::N;
    using State = typename Model::State;
    using Matrix = typename Model::Matrix;
    using Gain = Eigen::Matrix<double, N, 2>;
    static constexpr bool kHasAxisForm = requires { Model::kAxisStates; };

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
        m_axisForm = kHasAxisForm && m_axisFormAllowed;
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
        if constexpr (kHasAxisForm) {
            if (m_axisForm) {
                predictAxes(T);
                return;
            }
        }
        Model::predictCovariance(m_P, m_F, T); // F P Fᵀ, exploiting F's sparsity
        if constexpr (requires(Matrix & P) { Model::addQ(P, T, m_q, m_convention); })
            Model::addQ(m_P, T, m_q, m_convention); // Q's non-zero entries only: the same sums
        else
            m_P += Model::Q(T, m_q, m_convention);
        symmetrize();
    }

    // An S that is not positive definite as computed has no usable inverse: S⁻¹ is NaN, and so is
    // the update, which stops a segment's run (runSegmentFilter) instead of updating with a gain of
    // the wrong sign. It happens when P⁻ is so much larger than R along one direction that R is lost
    // in P⁻'s rounding (CT: the position variance that ω's uncertainty drives over an hour-long step,
    // 1e21 m² against an r of 1 m²), never for a well-conditioned S.
    Innovation innovation(const Eigen::Vector2d &z) const noexcept
    {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        Innovation in;
        in.nu = z - m_s.template head<2>();
        if (m_axisForm) {
            const double sx = m_P(0, 0) + m_R(0, 0), sy = m_P(1, 1) + m_R(1, 1);
            in.S << sx, 0.0, 0.0, sy;
            in.Sinv << (sx > 0.0 ? 1.0 / sx : nan), 0.0, 0.0, (sy > 0.0 ? 1.0 / sy : nan);
            in.nis = in.nu(0) * in.nu(0) * in.Sinv(0, 0) + in.nu(1) * in.nu(1) * in.Sinv(1, 1);
            return in;
        }
        in.S = m_P.template topLeftCorner<2, 2>() + m_R;
        const double det = in.S(0, 0) * in.S(1, 1) - in.S(0, 1) * in.S(1, 0);
        if (det > 0.0 && in.S(0, 0) > 0.0)
            in.Sinv = in.S.inverse(); // closed form for 2×2
        else
            in.Sinv.setConstant(nan);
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
        if constexpr (kHasAxisForm) {
            if (m_axisForm) {
                updateAxis(0, in);
                updateAxis(1, in);
                return;
            }
        }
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
        m_axisForm = kHasAxisForm && m_axisFormAllowed && axesApart(P);
    }

    // Whether the per-axis form runs now (see the top of the file).
    bool axisForm() const noexcept { return m_axisForm; }
    // Tests and benchmarks: false makes every step take the coupled form (from the next
    // initialize() or setEstimate()).
    void allowAxisForm(bool allowed) noexcept { m_axisFormAllowed = allowed; }

private:
    static constexpr int axisStates() noexcept
    {
        if constexpr (kHasAxisForm)
            return Model::kAxisStates;
        else
            return 1;
    }
    using AxisMatrix = Eigen::Matrix<double, axisStates(), axisStates()>;
    using AxisVector = Eigen::Matrix<double, axisStates(), 1>;

    // No x–y term: P(a + 2k, b + 2l) == 0 for a ≠ b (exactly; NaN is not 0).
    static bool axesApart(const Matrix &P) noexcept
    {
        if constexpr (!kHasAxisForm)
            return false;
        for (int i = 0; i < N; i += 2)
            for (int j = 1; j < N; j += 2)
                if (P(i, j) != 0.0)
                    return false;
        return true;
    }

    AxisMatrix axisBlock(int a) const noexcept
    {
        AxisMatrix b;
        for (int k = 0; k < axisStates(); ++k)
            for (int l = 0; l < axisStates(); ++l)
                b(k, l) = m_P(a + 2 * k, a + 2 * l);
        return b;
    }

    // Writes an axis block back, symmetrised as symmetrize() does.
    void setAxisBlock(int a, const AxisMatrix &b) noexcept
    {
        for (int k = 0; k < axisStates(); ++k) {
            m_P(a + 2 * k, a + 2 * k) = b(k, k);
            for (int l = k + 1; l < axisStates(); ++l)
                m_P(a + 2 * k, a + 2 * l) = m_P(a + 2 * l, a + 2 * k) = 0.5 * (b(k, l) + b(l, k));
        }
    }

    void predictAxes(double T) noexcept
    {
        AxisMatrix blocks[2] = { axisBlock(0), axisBlock(1) };
        Model::predictAxes(blocks, T, m_q, m_convention);
        setAxisBlock(0, blocks[0]);
        setAxisBlock(1, blocks[1]);
    }

    // The update's Joseph form (below) for one axis: u = P⁻ h, k = u / s, l = u − k·u₀,
    // P = P⁻ − (k (u − k r)ᵀ + l kᵀ), its upper triangle computed and mirrored (the axis's P is
    // symmetric by construction here; the coupled form's averaging pass has nothing to average).
    void updateAxis(int a, const Innovation &in) noexcept
    {
        constexpr int n = axisStates();
        const double sinv = in.Sinv(a, a), r = m_R(a, a);
        double u[n], k[n], l[n], c[n];
        for (int i = 0; i < n; ++i) {
            u[i] = m_P(a + 2 * i, a);
            k[i] = u[i] * sinv;
        }
        for (int i = 0; i < n; ++i) {
            l[i] = u[i] - k[i] * u[0];
            c[i] = u[i] - r * k[i];
            m_s(a + 2 * i) += k[i] * in.nu(a);
        }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i <= j; ++i)
                m_P(a + 2 * i, a + 2 * j) = m_P(a + 2 * j, a + 2 * i)
                    = m_P(a + 2 * i, a + 2 * j) - (k[i] * c[j] + l[i] * k[j]);
    }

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
    bool m_axisForm = false;
    bool m_axisFormAllowed = true;
};

} // namespace skytrace::tracking
