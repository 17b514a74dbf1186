#pragma once

// Per-axis process-noise blocks of DESIGN §6 for unit intensity, shared by the CV, CA and CT models so
// that the closed forms exist exactly once. Multiply by q_i and scatter onto (p_i, v_i[, a_i]).

#include "tracking/filtersettings.h"

#include <Eigen/Core>

namespace skytrace::tracking {

// On (p, v): continuous [[T³/3, T²/2], [T²/2, T]], discrete [[T⁴/4, T³/2], [T³/2, T²]].
inline Eigen::Matrix2d velocityNoiseBlock(double T, NoiseConvention c) noexcept
{
    const double T2 = T * T, T3 = T2 * T;
    Eigen::Matrix2d b;
    if (c == NoiseConvention::Continuous)
        b << T3 / 3.0, T2 / 2.0, T2 / 2.0, T;
    else
        b << T2 * T2 / 4.0, T3 / 2.0, T3 / 2.0, T2;
    return b;
}

// On (p, v, a): continuous [[T⁵/20, T⁴/8, T³/6], [T⁴/8, T³/3, T²/2], [T³/6, T²/2, T]],
// discrete [[T⁴/4, T³/2, T²/2], [T³/2, T², T], [T²/2, T, 1]].
inline Eigen::Matrix3d accelerationNoiseBlock(double T, NoiseConvention c) noexcept
{
    const double T2 = T * T, T3 = T2 * T, T4 = T2 * T2;
    Eigen::Matrix3d b;
    if (c == NoiseConvention::Continuous)
        b << T4 * T / 20.0, T4 / 8.0, T3 / 6.0, //
            T4 / 8.0, T3 / 3.0, T2 / 2.0, //
            T3 / 6.0, T2 / 2.0, T;
    else
        b << T4 / 4.0, T3 / 2.0, T2 / 2.0, //
            T3 / 2.0, T2, T, //
            T2 / 2.0, T, 1.0;
    return b;
}

// Variance added to ω per step: q_ω·T (continuous) or q_ω·T² (discrete).
inline double turnRateNoise(double T, double qOmega, NoiseConvention c) noexcept
{
    return c == NoiseConvention::Continuous ? qOmega * T : qOmega * T * T;
}

} // namespace skytrace::tracking
