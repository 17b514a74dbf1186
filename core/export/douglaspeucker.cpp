#include "export/douglaspeucker.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace skytrace {

namespace {

// Squared distance from (px, py) to the segment a–b.
double squaredDistanceToSegment(double px, double py, double ax, double ay, double bx, double by)
{
    const double dx = bx - ax;
    const double dy = by - ay;
    const double length2 = dx * dx + dy * dy;
    double t = length2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / length2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double ex = px - (ax + t * dx);
    const double ey = py - (ay + t * dy);
    return ex * ex + ey * ey;
}

constexpr int kMaxRun = 4096;

} // namespace

std::vector<int> douglasPeucker(const double *x, const double *y, int first, int last, double tolerance)
{
    std::vector<int> kept;
    const int n = last - first;
    if (n <= 0)
        return kept;
    if (!(tolerance > 0.0) || n <= 2) {
        kept.resize(std::size_t(n));
        for (int i = 0; i < n; ++i)
            kept[std::size_t(i)] = first + i;
        return kept;
    }
    const double tolerance2 = tolerance * tolerance;
    std::vector<char> keep(std::size_t(n), 0);
    // Runs of at most kMaxRun points with shared, kept ends: a line that loops over itself (a
    // racetrack flown for days) split far from balanced and made the plain algorithm quadratic (a
    // 17.9 M-point truth did not finish in minutes); within runs the cost is bounded by the run length.
    std::vector<std::pair<int, int>> stack;
    for (int a = first; a < last - 1; a += kMaxRun - 1) {
        const int b = std::min(a + kMaxRun - 1, last - 1);
        keep[std::size_t(a - first)] = keep[std::size_t(b - first)] = 1;
        stack.emplace_back(a, b);
    }
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = tolerance2;
        int worstIndex = -1;
        for (int i = a + 1; i < b; ++i) {
            const double d = squaredDistanceToSegment(x[i], y[i], x[a], y[a], x[b], y[b]);
            // NaN never compares greater: a point without a position is dropped, not kept.
            if (d > worst) {
                worst = d;
                worstIndex = i;
            }
        }
        if (worstIndex < 0)
            continue;
        keep[std::size_t(worstIndex - first)] = 1;
        if (worstIndex - a > 1)
            stack.emplace_back(a, worstIndex);
        if (b - worstIndex > 1)
            stack.emplace_back(worstIndex, b);
    }
    for (int i = 0; i < n; ++i)
        if (keep[std::size_t(i)])
            kept.push_back(first + i);
    return kept;
}

} // namespace skytrace
