#pragma once

// χ² distribution functions for gating thresholds and consistency bounds (NIS/NEES tests). Computed
// from the regularised incomplete gamma function (series / continued fraction, Numerical Recipes
// §6.2), accurate to ~1e-13 relative, for any number of degrees of freedom up to a few thousand.

namespace skytrace {

// P(a, x) = γ(a, x)/Γ(a), a > 0, x >= 0. NaN for invalid arguments.
double regularizedLowerGamma(double a, double x) noexcept;

// Pr(X <= x) for X ~ χ²_dof.
double chiSquareCdf(int dof, double x) noexcept;

// The x with chiSquareCdf(dof, x) = p, for dof >= 1 and 0 <= p < 1 (0 at p = 0); NaN otherwise.
// For dof = 2 this is −2 ln(1−p) exactly (the gate: p = 0.99 → 9.2103).
double chiSquareQuantile(int dof, double p) noexcept;

// Two-sided acceptance interval of the average of `runs` independent χ²_dof values (NEES/NIS averaged
// over Monte Carlo runs, Bar-Shalom §5.4.2): [χ²_{dof·runs}((1−c)/2), χ²_{dof·runs}((1+c)/2)] / runs.
struct ChiSquareInterval
{
    double lower;
    double upper;
};
ChiSquareInterval averageChiSquareInterval(int dof, int runs, double confidence = 0.95) noexcept;

} // namespace skytrace
