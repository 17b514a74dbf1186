#pragma once

// Douglas–Peucker line simplification in a metric frame: the indices of the points kept so that every
// point of [first, last) lies within `tolerance` (metres, point-to-segment distance) of the polyline
// through the kept points. First and last are always kept; tolerance <= 0 keeps every point.
// Iterative (an explicit stack), so a 1 M-point line cannot overflow the call stack. The line is
// simplified in runs of at most 4,096 points whose ends are kept (a few more points than one pass
// over the whole line, the same tolerance), so the cost is O(n log 4096) on ordinary tracks and
// O(4096 n) at worst, never O(n²) in the line's length.

#include <vector>

namespace skytrace {

std::vector<int> douglasPeucker(const double *x, const double *y, int first, int last, double tolerance);

} // namespace skytrace
