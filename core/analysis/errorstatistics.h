#pragma once

// Summary statistics and the empirical CDF of a set of 2-D position errors (metres), DESIGN §4.
// std is the sample standard deviation (N−1); median and p90 interpolate linearly between order
// statistics (Hyndman–Fan type 7, numpy's default). NaN values are ignored; an empty set gives n = 0
// and NaN everywhere else.

#include <span>
#include <vector>

namespace skytrace {

struct ErrorStatistics
{
    int n = 0;
    double min = 0, max = 0, mean = 0, std = 0, median = 0, p90 = 0, rmse = 0;
};

ErrorStatistics computeErrorStatistics(std::span<const double> errors);

// Linear-interpolated quantile (type 7) of values sorted ascending; q in [0, 1].
double sortedQuantile(std::span<const double> sorted, double q);

// The median of `values` (type 7: the mean of the two middle values for an even count) without a
// full sort; reorders them. NaN for none.
double medianInPlace(std::vector<double> &values);

// The empirical CDF as a step function: x = the sorted errors, F(x_i) = (i+1)/n.
struct EmpiricalCdf
{
    std::vector<double> x; // the finite errors, sorted
    // F at x[i]: (i + 1) / n (computed, not stored: a long flight's result holds a dozen CDFs of
    // millions of points).
    double f(std::size_t i) const noexcept { return double(i + 1) / double(x.size()); }
};
EmpiricalCdf empiricalCdf(std::span<const double> errors);

} // namespace skytrace
