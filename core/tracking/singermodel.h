#pragma once

// Singer acceleration model (Singer 1970; X. R. Li and V. P. Jilkov, "Survey of maneuvering target
// tracking. Part I: Dynamic models", IEEE TAES 39(4), 2003, §4.1), s = [x, y, vx, vy, ax, ay]. Per
// axis the acceleration is a first-order Markov process ȧ = −α a + w, α = 1/τ, whose stationary
// variance is σ_m² (w white with PSD 2ασ_m²). Between CA (τ → ∞) and CV (τ → 0): a manoeuvre that
// decays over τ seconds. Parameters (ProcessNoise): q.x, q.y = σ_m² per axis in m²/s⁴, third = τ in
// s. Stateless value type, see CvModel.
//
// Transition per axis, e = exp(−αT): Φ = [[1, T, (αT − 1 + e)/α²], [0, 1, (1 − e)/α], [0, 0, e]].
// Process noise per axis Q = 2ασ_m² ∫₀ᵀ φ(u) φ(u)ᵀ du, φ(u) = Φ(u)·[0, 0, 1]ᵀ, in closed form (Li &
// Jilkov eq. 33):
//   q11 = [1 − e² + 2αT + 2α³T³/3 − 2α²T² − 4αT e] / (2α⁵)
//   q12 = [e² + 1 − 2e + 2αT e − 2αT + α²T²] / (2α⁴)
//   q13 = [1 − e² − 2αT e] / (2α³)
//   q22 = [4e − 3 − e² + 2αT] / (2α³)
//   q23 = [e² + 1 − 2e] / (2α²)
//   q33 = [1 − e²] / (2α)
// The closed form cancels catastrophically for small αT (q11's bracket is O((αT)⁵) from O(1) terms);
// below kClosedFormThreshold the same integral is evaluated by 8-point Gauss–Legendre quadrature,
// exact to rounding there (the integrand is smooth, the error term (αT)¹⁶/16!). The model is defined
// in continuous time: both noise conventions use this Q.
//
// The range of τ (kMinTau…kMaxTau, what validate() and the project file accept). The closed form
// divides by α⁵ and its bracket holds 2(αT)³/3, so F and Q are finite while α⁵ is (α < 2.9e61,
// τ > 3.5e-62 s) and αT < 5e102; below that τ, α⁵ = inf and q11 = inf/inf is NaN from the first
// prediction on (τ = 1e-300 made every EKF output from k = 2 NaN). For α → 0 (τ → ∞) the quadrature
// path is bounded (φ → [u²/2, u, 1], psd 2ασ_m² → 0): finite for every large τ, the model tends to a
// noiseless CA. The bounds are where τ still means something: below 1 ms the acceleration decorrelates
// faster than any time stamp resolves (the model is CV with white acceleration, α⁵ ≤ 1e15 far from
// overflow); above 10⁶ s (11.6 days) exp(−T/τ) over a whole flight is 1 to within a few per cent and the
// model is CA.

#include "tracking/filtersettings.h"

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace skytrace::tracking {

struct SingerModel
{
    static constexpr int N = 6;
    static constexpr MotionModel kModel = MotionModel::Singer;
    static constexpr std::array<int, N> kCommonIndex { 0, 1, 2, 3, 4, 5 };
    static constexpr double kClosedFormThreshold = 0.5; // αT
    static constexpr double kMinTau = 1e-3, kMaxTau = 1e6; // s (see the top of the file)
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;

    // φ(u) = Φ(u)·[0, 0, 1]ᵀ = [(αu − 1 + e)/α², (1 − e)/α, e], e = exp(−αu), without cancellation:
    // the first component is u²·Σ (−αu)ᵏ/(k+2)! for small αu.
    static Eigen::Vector3d accelerationResponse(double alpha, double u) noexcept
    {
        const double x = alpha * u;
        double first;
        if (x < kClosedFormThreshold) {
            double term = 0.5, sum = 0.0; // (−x)ᵏ/(k+2)!
            for (int k = 0; k < 18; ++k) {
                sum += term;
                term *= -x / double(k + 3);
            }
            first = u * u * sum;
        } else {
            first = (x - 1.0 + std::exp(-x)) / (alpha * alpha);
        }
        const double second = x == 0.0 ? u : -std::expm1(-x) / alpha;
        return { first, second, std::exp(-x) };
    }

    // Φ for one axis (p, v, a).
    static Eigen::Matrix3d axisTransition(double alpha, double T) noexcept
    {
        const Eigen::Vector3d phi = accelerationResponse(alpha, T);
        Eigen::Matrix3d m;
        m << 1.0, T, phi(0), 0.0, 1.0, phi(1), 0.0, 0.0, phi(2);
        return m;
    }

    // ∫₀ᵀ φ(u) φ(u)ᵀ du (unit PSD) for one axis.
    static Eigen::Matrix3d axisNoise(double alpha, double T) noexcept
    {
        const double x = alpha * T;
        Eigen::Matrix3d q;
        if (x >= kClosedFormThreshold) {
            const double e = std::exp(-x), e2 = e * e, a2 = alpha * alpha, a3 = a2 * alpha;
            const double a4 = a3 * alpha, a5 = a4 * alpha, T2 = T * T, T3 = T2 * T;
            const double q11
                = (1.0 - e2 + 2.0 * x + 2.0 * a3 * T3 / 3.0 - 2.0 * a2 * T2 - 4.0 * x * e) / (2.0 * a5);
            const double q12 = (e2 + 1.0 - 2.0 * e + 2.0 * x * e - 2.0 * x + a2 * T2) / (2.0 * a4);
            const double q13 = (1.0 - e2 - 2.0 * x * e) / (2.0 * a3);
            const double q22 = (4.0 * e - 3.0 - e2 + 2.0 * x) / (2.0 * a3);
            const double q23 = (e2 + 1.0 - 2.0 * e) / (2.0 * a2);
            const double q33 = (1.0 - e2) / (2.0 * alpha);
            q << q11, q12, q13, q12, q22, q23, q13, q23, q33;
            return q;
        }
        // 8-point Gauss–Legendre on [0, T].
        static constexpr std::array<double, 4> nodes { 0.1834346424956498, 0.5255324099163290,
            0.7966664774136267, 0.9602898564975363 };
        static constexpr std::array<double, 4> weights { 0.3626837833783620, 0.3137066458778873,
            0.2223810344533745, 0.1012285362903763 };
        q.setZero();
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            for (double sign : { -1.0, 1.0 }) {
                const Eigen::Vector3d phi = accelerationResponse(alpha, 0.5 * T * (1.0 + sign * nodes[i]));
                q += weights[i] * (phi * phi.transpose());
            }
        }
        return 0.5 * T * q;
    }

    static double alphaOf(const ProcessNoise &q) noexcept { return 1.0 / q.third; }

    static State f(const State &s, double T, const ProcessNoise &q) noexcept { return F(T, q) * s; }

    static Matrix F(double T, const ProcessNoise &q) noexcept
    {
        const Eigen::Matrix3d a = axisTransition(alphaOf(q), T);
        Matrix m = Matrix::Zero();
        for (int i = 0; i < 2; ++i)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    m(i + 2 * r, i + 2 * c) = a(r, c);
        return m;
    }

    static State propagate(const State &s, double T, const ProcessNoise &q, Matrix &jacobian) noexcept
    {
        jacobian = F(T, q);
        return jacobian * s;
    }

    static void predictCovariance(Matrix &P, const Matrix &F, double) noexcept
    {
        const Matrix FP = F * P;
        P.noalias() = FP * F.transpose();
    }

    // Per-axis form (Ekf): axis a's block (p_a, v_a, a_a) of P ← F P Fᵀ + Q, with the transition and
    // noise blocks computed once for both axes.
    static constexpr int kAxisStates = 3;
    static void predictAxes(
        Eigen::Matrix3d (&P)[2], double T, const ProcessNoise &q, NoiseConvention) noexcept
    {
        const double alpha = alphaOf(q);
        const Eigen::Matrix3d f = axisTransition(alpha, T);
        const Eigen::Matrix3d b = axisNoise(alpha, T);
        const double psd[2] = { 2.0 * alpha * q.qx, 2.0 * alpha * q.qy };
        for (int a = 0; a < 2; ++a) {
            const Eigen::Matrix3d fp = f * P[a];
            P[a].noalias() = fp * f.transpose();
            P[a] += psd[a] * b;
        }
    }

    static Matrix Q(double T, const ProcessNoise &q, NoiseConvention) noexcept
    {
        const double alpha = alphaOf(q);
        const Eigen::Matrix3d b = axisNoise(alpha, T);
        const double psd[2] = { 2.0 * alpha * q.qx, 2.0 * alpha * q.qy };
        Matrix m = Matrix::Zero();
        for (int i = 0; i < 2; ++i)
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    m(i + 2 * r, i + 2 * c) = psd[i] * b(r, c);
        return m;
    }

    static State initialVariances(const MeasurementNoise &r, const FilterInit &init) noexcept
    {
        const double v2 = init.sigmaV * init.sigmaV, a2 = init.sigmaA * init.sigmaA;
        State d;
        d << r.rx, r.ry, v2, v2, a2, a2;
        return d;
    }
};

} // namespace skytrace::tracking
