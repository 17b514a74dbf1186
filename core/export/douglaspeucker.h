#pragma once

// Douglas–Peucker line simplification in a metric frame: the indices of the points kept so that every
// point of [first, last) lies within `tolerance` (metres, point-to-segment distance) of the polyline
// through the kept points. First and last are always kept; tolerance <= 0 keeps every point.
// Iterative (an explicit stack), so a 1 M-point line cannot overflow the call stack; O(n log n) on
// ordinary tracks, O(n²) at worst.

#include <vector>

namespace skytrace {

std::vector<int> douglasPeucker(const double *x, const double *y, int first, int last, double tolerance);

} // namespace skytrace
