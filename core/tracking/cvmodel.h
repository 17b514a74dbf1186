#pragma once

// Constant-velocity motion model (DESIGN §6), s = [x, y, vx, vy]. A stateless value type: the EKF,
// the smoother and the IMM are templated on it, so everything is fixed-size and inline.

#include "tracking/filtersettings.h"
#include "tracking/processnoiseblocks.h"

#include <Eigen/Core>

#include <array>

namespace skytrace::tracking {

struct CvModel
{
    static constexpr int N = 4;
    static constexpr MotionModel kModel = MotionModel::CV;
    static constexpr std::array<int, N> kCommonIndex { 0, 1, 2, 3 };
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;

    static State f(const State &s, double T) noexcept
    {
        State out = s;
        out.head<2>() += T * s.segment<2>(2);
        return out;
    }

    static Matrix F(const State &, double T) noexcept
    {
        Matrix m = Matrix::Identity();
        m(0, 2) = T;
        m(1, 3) = T;
        return m;
    }

    // f and F together (one evaluation of the shared terms; the EKF's predict uses this). The process
    // noise is passed for models whose transition depends on their parameters (Singer's τ).
    static State propagate(const State &s, double T, const ProcessNoise &, Matrix &jacobian) noexcept
    {
        jacobian = F(s, T);
        return f(s, T);
    }

    // P ← F P Fᵀ for F = F(·, T), through F's structure (p += T·v on rows, then on columns): a quarter
    // of the work of the dense product on the per-step path.
    static void predictCovariance(Matrix &P, const Matrix &, double T) noexcept
    {
        P.template topRows<2>() += T * P.template middleRows<2>(2);
        P.template leftCols<2>() += T * P.template middleCols<2>(2);
    }

    // Per-axis form (Ekf): axis a's block (p_a, v_a) of P ← F P Fᵀ + Q, the same operations as
    // predictCovariance and Q on the whole matrix.
    static constexpr int kAxisStates = 2;
    static void predictAxes(
        Eigen::Matrix2d (&P)[2], double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        const Eigen::Matrix2d b = velocityNoiseBlock(T, c);
        const double qi[2] = { q.qx, q.qy };
        for (int a = 0; a < 2; ++a) {
            P[a].row(0) += T * P[a].row(1);
            P[a].col(0) += T * P[a].col(1);
            P[a] += qi[a] * b;
        }
    }

    static Matrix Q(double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        const Eigen::Matrix2d b = velocityNoiseBlock(T, c);
        Matrix m = Matrix::Zero();
        const double qi[2] = { q.qx, q.qy };
        for (int i = 0; i < 2; ++i) {
            m(i, i) = qi[i] * b(0, 0);
            m(i, i + 2) = m(i + 2, i) = qi[i] * b(0, 1);
            m(i + 2, i + 2) = qi[i] * b(1, 1);
        }
        return m;
    }

    // Diagonal of P₀ (§7): position from R, velocity from the prior.
    static State initialVariances(const MeasurementNoise &r, const FilterInit &init) noexcept
    {
        const double v2 = init.sigmaV * init.sigmaV;
        return State(r.rx, r.ry, v2, v2);
    }
};

} // namespace skytrace::tracking
