#include "analysis/errorstatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {
std::vector<double> finiteSorted(std::span<const double> values)
{
    std::vector<double> v;
    v.reserve(values.size());
    for (double x : values)
        if (std::isfinite(x))
            v.push_back(x);
    std::sort(v.begin(), v.end());
    return v;
}
} // namespace

double medianInPlace(std::vector<double> &values)
{
    if (values.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1)
        return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + std::ptrdiff_t(mid));
    return 0.5 * (lower + upper);
}

double sortedQuantile(std::span<const double> sorted, double q)
{
    if (sorted.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const double h = (double(sorted.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
    const auto lo = std::size_t(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

ErrorStatistics computeErrorStatistics(std::span<const double> errors)
{
    const std::vector<double> v = finiteSorted(errors);
    ErrorStatistics s;
    s.n = int(v.size());
    if (v.empty()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        s.min = s.max = s.mean = s.std = s.median = s.p90 = s.rmse = nan;
        return s;
    }
    // Two passes (mean, then squared deviations) for accuracy.
    double sum = 0, sumSq = 0;
    for (double x : v) {
        sum += x;
        sumSq += x * x;
    }
    s.mean = sum / double(v.size());
    double dev = 0;
    for (double x : v)
        dev += (x - s.mean) * (x - s.mean);
    s.std = v.size() > 1 ? std::sqrt(dev / double(v.size() - 1)) : 0.0;
    s.min = v.front();
    s.max = v.back();
    s.median = sortedQuantile(v, 0.5);
    s.p90 = sortedQuantile(v, 0.9);
    s.rmse = std::sqrt(sumSq / double(v.size()));
    return s;
}

EmpiricalCdf empiricalCdf(std::span<const double> errors)
{
    EmpiricalCdf cdf;
    cdf.x = finiteSorted(errors);
    return cdf;
}

} // namespace skytrace
