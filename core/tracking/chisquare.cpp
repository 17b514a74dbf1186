#include "tracking/chisquare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = 1e-16;
constexpr int kMaxIterations = 100000;

// exp(−x + a ln x − ln Γ(a)), the common prefactor of both expansions.
double gammaPrefactor(double a, double x) noexcept
{
    // lgamma_r: std::lgamma writes the global signgam, a data race between analysis threads.
    int sign = 0;
    return std::exp(-x + a * std::log(x) - ::lgamma_r(a, &sign));
}

// P(a, x) by its power series; converges quickly for x < a + 1.
double lowerGammaSeries(double a, double x) noexcept
{
    double term = 1.0 / a;
    double sum = term;
    for (int n = 1; n < kMaxIterations; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum) * kEps)
            break;
    }
    return sum * gammaPrefactor(a, x);
}

// Q(a, x) = 1 − P(a, x) by its continued fraction (modified Lentz); converges for x > a + 1.
double upperGammaContinuedFraction(double a, double x) noexcept
{
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0 / tiny;
    double d = 1.0 / b;
    double h = d;
    for (int i = 1; i < kMaxIterations; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny)
            d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny)
            c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < kEps)
            break;
    }
    return gammaPrefactor(a, x) * h;
}

} // namespace

double regularizedLowerGamma(double a, double x) noexcept
{
    if (!(a > 0.0) || !(x >= 0.0))
        return kNaN;
    if (x == 0.0)
        return 0.0;
    if (std::isinf(x))
        return 1.0;
    return x < a + 1.0 ? lowerGammaSeries(a, x) : 1.0 - upperGammaContinuedFraction(a, x);
}

double chiSquareCdf(int dof, double x) noexcept
{
    if (dof < 1 || std::isnan(x))
        return kNaN;
    if (x <= 0.0)
        return 0.0;
    return regularizedLowerGamma(0.5 * dof, 0.5 * x);
}

double chiSquareQuantile(int dof, double p) noexcept
{
    if (dof < 1 || !(p >= 0.0 && p < 1.0))
        return kNaN;
    if (p == 0.0)
        return 0.0;
    if (dof == 2)
        return -2.0 * std::log1p(-p);
    // Bracket, then bisect: the CDF is monotone, so this cannot fail to converge, and at ~60 CDF
    // evaluations it is cheap for what it is used for (once per run, or in tests).
    double lo = 0.0;
    double hi = std::max(1.0, double(dof));
    while (chiSquareCdf(dof, hi) < p)
        hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (chiSquareCdf(dof, mid) < p)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

ChiSquareInterval averageChiSquareInterval(int dof, int runs, double confidence) noexcept
{
    if (runs < 1)
        return { kNaN, kNaN };
    const int total = dof * runs;
    const double tail = 0.5 * (1.0 - confidence);
    return { chiSquareQuantile(total, tail) / runs, chiSquareQuantile(total, 1.0 - tail) / runs };
}

} // namespace skytrace
