#pragma once

// Constant-acceleration motion model (DESIGN §6), s = [x, y, vx, vy, ax, ay]. Stateless value type,
// see CvModel.

#include "tracking/filtersettings.h"
#include "tracking/processnoiseblocks.h"

#include <Eigen/Core>

#include <array>

namespace skytrace::tracking {

struct CaModel
{
    static constexpr int N = 6;
    static constexpr MotionModel kModel = MotionModel::CA;
    static constexpr std::array<int, N> kCommonIndex { 0, 1, 2, 3, 4, 5 };
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;

    static State f(const State &s, double T) noexcept
    {
        State out = s;
        out.head<2>() += T * s.segment<2>(2) + (0.5 * T * T) * s.segment<2>(4);
        out.segment<2>(2) += T * s.segment<2>(4);
        return out;
    }

    static Matrix F(const State &, double T) noexcept
    {
        Matrix m = Matrix::Identity();
        for (int i = 0; i < 2; ++i) {
            m(i, i + 2) = T;
            m(i, i + 4) = 0.5 * T * T;
            m(i + 2, i + 4) = T;
        }
        return m;
    }

    static State propagate(const State &s, double T, const ProcessNoise &, Matrix &jacobian) noexcept
    {
        jacobian = F(s, T);
        return f(s, T);
    }

    // P ← F P Fᵀ through F's structure: per axis p += T·v + T²/2·a, then v += T·a, on rows and then on
    // columns (p first, while v still holds its old value).
    static void predictCovariance(Matrix &P, const Matrix &, double T) noexcept
    {
        const double h = 0.5 * T * T;
        P.template topRows<2>() += T * P.template middleRows<2>(2) + h * P.template bottomRows<2>();
        P.template middleRows<2>(2) += T * P.template bottomRows<2>();
        P.template leftCols<2>() += T * P.template middleCols<2>(2) + h * P.template rightCols<2>();
        P.template middleCols<2>(2) += T * P.template rightCols<2>();
    }

    // Per-axis form (Ekf): axis a's block (p_a, v_a, a_a) of P ← F P Fᵀ + Q, the same operations as
    // predictCovariance and Q on the whole matrix.
    static constexpr int kAxisStates = 3;
    static void predictAxes(
        Eigen::Matrix3d (&P)[2], double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        const double h = 0.5 * T * T;
        const Eigen::Matrix3d b = accelerationNoiseBlock(T, c);
        const double qi[2] = { q.qx, q.qy };
        for (int a = 0; a < 2; ++a) {
            P[a].row(0) += T * P[a].row(1) + h * P[a].row(2);
            P[a].row(1) += T * P[a].row(2);
            P[a].col(0) += T * P[a].col(1) + h * P[a].col(2);
            P[a].col(1) += T * P[a].col(2);
            P[a] += qi[a] * b;
        }
    }

    static Matrix Q(double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        const Eigen::Matrix3d b = accelerationNoiseBlock(T, c);
        Matrix m = Matrix::Zero();
        const double qi[2] = { q.qx, q.qy };
        for (int i = 0; i < 2; ++i) {
            for (int r = 0; r < 3; ++r) {
                for (int k = 0; k < 3; ++k)
                    m(i + 2 * r, i + 2 * k) = qi[i] * b(r, k);
            }
        }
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
