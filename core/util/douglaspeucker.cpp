#include "util/douglaspeucker.h"

#include <algorithm>

namespace skytrace {

void douglasPeucker(const double *x, const double *y, std::size_t first, std::size_t end, double tolerance,
    std::vector<std::size_t> &out, DouglasPeuckerScratch &scratch, double scaleX, double scaleY,
    std::size_t chunk)
{
    if (end <= first)
        return;
    const std::size_t n = end - first;
    if (!(tolerance > 0.0) || n <= 2) {
        for (std::size_t i = first; i < end; ++i)
            out.push_back(i);
        return;
    }
    chunk = std::max<std::size_t>(chunk, 2);
    const double tolerance2 = tolerance * tolerance;
    std::vector<unsigned char> &keep = scratch.keep;
    auto &stack = scratch.stack;
    keep.assign(n, 0);
    stack.clear();
    for (std::size_t a = first; a + 1 < end; a += chunk) {
        const std::size_t b = std::min(a + chunk, end - 1);
        keep[a - first] = keep[b - first] = 1;
        stack.emplace_back(a, b);
    }
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        // The squared distance of each point to the segment a–b, in the scaled units.
        const double ua = x[a] * scaleX, va = y[a] * scaleY;
        const double du = x[b] * scaleX - ua, dv = y[b] * scaleY - va;
        const double length2 = du * du + dv * dv;
        double worst = tolerance2;
        std::size_t worstIndex = 0;
        for (std::size_t i = a + 1; i < b; ++i) {
            const double pu = x[i] * scaleX - ua, pv = y[i] * scaleY - va;
            const double t = length2 > 0.0 ? std::clamp((pu * du + pv * dv) / length2, 0.0, 1.0) : 0.0;
            const double eu = pu - t * du, ev = pv - t * dv;
            const double d2 = eu * eu + ev * ev;
            // NaN never compares greater: a point without a position is dropped, not kept.
            if (d2 > worst) {
                worst = d2;
                worstIndex = i;
            }
        }
        if (worstIndex == 0)
            continue;
        keep[worstIndex - first] = 1;
        if (worstIndex - a > 1)
            stack.emplace_back(a, worstIndex);
        if (b - worstIndex > 1)
            stack.emplace_back(worstIndex, b);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (keep[i])
            out.push_back(first + i);
}

std::vector<std::size_t> douglasPeucker(
    const double *x, const double *y, std::size_t first, std::size_t end, double tolerance)
{
    std::vector<std::size_t> out;
    DouglasPeuckerScratch scratch;
    douglasPeucker(x, y, first, end, tolerance, out, scratch);
    return out;
}

} // namespace skytrace
