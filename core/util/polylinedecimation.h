#pragma once

// Decimation of long polylines to the resolution they are drawn at (issue #13): what a plot hands to
// its renderer is bounded by the output's pixels, not by the number of samples, and the drawn result
// is the same to within a fraction of a pixel.
//   - decimateSeries: a time series y(t) with sorted keys (speed over time, a CDF). Per column of the
//     visible key range it keeps the first, last, minimum and maximum sample (the M4 algorithm of
//     Jugel et al., VLDB 2014): with one column per pixel the rasterised line is the same as that of
//     all samples, every extreme and every glitch included.
//   - decimatePath: a planar path x(t), y(t) (the trajectory; monotonic in neither axis) on a grid of
//     cells over the visible rectangle. Samples within half a cell of the line through their
//     neighbours go first (Douglas–Peucker in cell units, in chunks of 2,048 samples); of the rest a
//     sample is kept when it leaves the cell of the last kept one; a stretch that only passes through
//     cells the kept line already crossed (a racetrack flown for ten hours) is left out with a line
//     break; outside the rectangle only the samples that enter or leave it are kept. Every sample
//     lies within half a cell plus one cell diagonal (≈ 1.9 cells; with half-pixel cells about one
//     pixel) of the line that is drawn.
// Both return indices into the input in input order, with kPolylineBreak where the line is broken
// (a NaN sample, a time gap, or a left-out stretch); the caller writes NaN there. Pure functions of
// their arguments (standard library only: the fuzz library globs core/util).

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace skytrace {

// The index the decimators return where the drawn line has a gap.
inline constexpr std::size_t kPolylineBreak = std::numeric_limits<std::size_t>::max();

// keys sorted ascending (NaN keys or values are gaps), values the same length. The visible range
// [keyLower, keyUpper] is cut into `columns` columns (at least one); samples left or right of it
// share one column on each side, so the line into the visible range keeps its slope. An empty or
// non-finite range is one column. Output: at most 4 indices per column and run between gaps, plus
// one break per gap.
std::vector<std::size_t> decimateSeries(std::span<const double> keys, std::span<const double> values,
    double keyLower, double keyUpper, int columns);

struct PathGrid
{
    // The visible rectangle in data units.
    double xLower = 0, xUpper = 1, yLower = 0, yUpper = 1;
    // A cell's size in data units (e.g. half a device pixel); both > 0.
    double cellX = 1, cellY = 1;
    // Leave out stretches whose cells are all crossed by the kept line already. Right for an opaque
    // pen; a translucent one would draw overlaps darker, so leave it off there.
    bool skipCoveredCells = true;
};

// x, y the same length (NaN in either: a gap); optional times t of the same length with maxStepS:
// a step longer than maxStepS is a gap too (a GPS dropout is not a straight flight). Output is
// bounded by three entries per distinct cell the drawn line enters (with skipCoveredCells) plus three
// per run between gaps. A grid without area or with cells that are not positive keeps every sample.
std::vector<std::size_t> decimatePath(std::span<const double> x, std::span<const double> y,
    const PathGrid &grid, std::span<const double> t = {},
    double maxStepS = std::numeric_limits<double>::infinity());

} // namespace skytrace
