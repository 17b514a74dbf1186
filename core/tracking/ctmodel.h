#pragma once

// Coordinated-turn motion model with unknown turn rate (DESIGN §6), s = [x, y, vx, vy, ω], ω in rad/s.
// Stateless value type, see CvModel. For |ω·T| < kSeriesThreshold the sin/ω and (1−cos)/ω terms and
// their ω-derivatives are replaced by their series, so nothing ever divides by a small ω and f and F
// stay continuous through ω = 0 (where CT reduces exactly to CV).

#include "tracking/filtersettings.h"
#include "tracking/processnoiseblocks.h"

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace skytrace::tracking {

struct CtModel
{
    static constexpr int N = 5;
    static constexpr MotionModel kModel = MotionModel::CT;
    static constexpr std::array<int, N> kCommonIndex { 0, 1, 2, 3, 6 };
    static constexpr double kSeriesThreshold = 1e-4;
    using State = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;

    // The turn terms for one (ω, T): a = sin(ωT)/ω, b = (1−cos(ωT))/ω, their ω-derivatives, and S, C.
    struct TurnTerms
    {
        double a, b, da, db, S, C;
    };

    static TurnTerms turnTerms(double w, double T) noexcept
    {
        TurnTerms t;
        const double u = w * T;
        t.S = std::sin(u);
        t.C = std::cos(u);
        if (std::abs(u) < kSeriesThreshold) {
            // The truncated series of §6 and their exact ω-derivatives (so F is the Jacobian of this f).
            const double T2 = T * T, w2 = w * w;
            t.a = T - w2 * T2 * T / 6.0;
            t.b = w * T2 / 2.0 - w2 * w * T2 * T2 / 24.0;
            t.da = -w * T2 * T / 3.0;
            t.db = T2 / 2.0 - w2 * T2 * T2 / 8.0;
        } else {
            t.a = t.S / w;
            // 1 − cos u cancels for small u; sin²u/(1 + cos u) is the same number without cancellation
            // (and without a third trigonometric call), valid while cos u is not near −1.
            t.b = (t.C > 0.0 ? t.S * t.S / (1.0 + t.C) : 1.0 - t.C) / w;
            t.da = (T * t.C - t.a) / w;
            t.db = (T * t.S - t.b) / w;
        }
        return t;
    }

    static State f(const State &s, double T) noexcept { return apply(s, turnTerms(s(4), T)); }

    static Matrix F(const State &s, double T) noexcept { return jacobian(s, T, turnTerms(s(4), T)); }

    static State propagate(const State &s, double T, const ProcessNoise &, Matrix &jac) noexcept
    {
        const TurnTerms t = turnTerms(s(4), T);
        jac = jacobian(s, T, t);
        return apply(s, t);
    }

    // P ← F P Fᵀ through F's block structure F = [[I₂, A], [0, B]] (A = F[0:2, 2:5], B = F[2:5, 2:5]).
    static void predictCovariance(Matrix &P, const Matrix &F, double) noexcept
    {
        const auto A = F.template block<2, 3>(0, 2);
        const auto B = F.template block<3, 3>(2, 2);
        Matrix X; // F P
        X.template topRows<2>() = P.template topRows<2>();
        X.template topRows<2>().noalias() += A * P.template bottomRows<3>();
        X.template bottomRows<3>().noalias() = B * P.template bottomRows<3>();
        P.template leftCols<2>() = X.template leftCols<2>();
        P.template leftCols<2>().noalias() += X.template rightCols<3>() * A.transpose();
        P.template rightCols<3>().noalias() = X.template rightCols<3>() * B.transpose();
    }

    static Matrix Q(double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        Matrix m = Matrix::Zero();
        addQ(m, T, q, c);
        return m;
    }

    // P += Q(T) through Q's seven non-zero entries (Ekf::predict; adding Q's zeros changes nothing).
    static void addQ(Matrix &P, double T, const ProcessNoise &q, NoiseConvention c) noexcept
    {
        const Eigen::Matrix2d b = velocityNoiseBlock(T, c);
        const double qi[2] = { q.qx, q.qy };
        for (int i = 0; i < 2; ++i) {
            P(i, i) += qi[i] * b(0, 0);
            P(i, i + 2) += qi[i] * b(0, 1);
            P(i + 2, i) += qi[i] * b(0, 1);
            P(i + 2, i + 2) += qi[i] * b(1, 1);
        }
        P(4, 4) += turnRateNoise(T, q.third, c);
    }

    static State initialVariances(const MeasurementNoise &r, const FilterInit &init) noexcept
    {
        const double v2 = init.sigmaV * init.sigmaV;
        State d;
        d << r.rx, r.ry, v2, v2, init.sigmaOmega * init.sigmaOmega;
        return d;
    }

private:
    static State apply(const State &s, const TurnTerms &t) noexcept
    {
        const double vx = s(2), vy = s(3);
        State out;
        out << s(0) + vx * t.a - vy * t.b, s(1) + vx * t.b + vy * t.a, vx * t.C - vy * t.S,
            vx * t.S + vy * t.C, s(4);
        return out;
    }

    static Matrix jacobian(const State &s, double T, const TurnTerms &t) noexcept
    {
        const double vx = s(2), vy = s(3);
        Matrix m;
        m << 1, 0, t.a, -t.b, vx * t.da - vy * t.db, //
            0, 1, t.b, t.a, vx * t.db + vy * t.da, //
            0, 0, t.C, -t.S, -T * (vx * t.S + vy * t.C), //
            0, 0, t.S, t.C, T * (vx * t.C - vy * t.S), //
            0, 0, 0, 0, 1;
        return m;
    }
};

} // namespace skytrace::tracking
