#pragma once

// Douglas–Peucker line simplification, the one implementation (issue #30: the track export and the
// plots' path decimation each had their own). Over [first, end) of the points (x[i]·scaleX,
// y[i]·scaleY), it keeps the points so that every point lies within `tolerance` (in the scaled units:
// metres for the track export, cells for the decimation) of the polyline through the kept ones;
// first and end − 1 are always kept. Iterative (an explicit stack: a 1 M-point line cannot overflow
// the call stack) and in chunks of at most `chunk` steps whose ends are kept (a few more points than
// one pass over the whole line, the same tolerance), so the cost is O(n log chunk) on ordinary tracks
// and O(chunk · n) at worst, never O(n²) in the line's length (a racetrack flown for days split far
// from balanced: a 17.9 M-point truth did not finish in minutes). A point with a NaN coordinate is
// never the farthest one: it is dropped, not kept. Standard library only (the fuzz library globs
// core/util).

#include <cstddef>
#include <utility>
#include <vector>

namespace skytrace {

// Buffers a caller that simplifies many runs keeps, so that only the first runs allocate.
struct DouglasPeuckerScratch
{
    std::vector<unsigned char> keep;
    std::vector<std::pair<std::size_t, std::size_t>> stack;
};

// Appends the kept indices of [first, end), ascending, to `out`. tolerance <= 0 (or NaN) keeps every
// point; fewer than 3 points are kept as they are.
void douglasPeucker(const double *x, const double *y, std::size_t first, std::size_t end, double tolerance,
    std::vector<std::size_t> &out, DouglasPeuckerScratch &scratch, double scaleX = 1.0, double scaleY = 1.0,
    std::size_t chunk = 4095);

// The same, returning the indices.
std::vector<std::size_t> douglasPeucker(
    const double *x, const double *y, std::size_t first, std::size_t end, double tolerance);

} // namespace skytrace
