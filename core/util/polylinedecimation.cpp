#include "util/polylinedecimation.h"

#include "util/douglaspeucker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>

namespace skytrace {

namespace {

void appendBreak(std::vector<std::size_t> &out)
{
    if (!out.empty() && out.back() != kPolylineBreak)
        out.push_back(kPolylineBreak);
}

void dropTrailingBreak(std::vector<std::size_t> &out)
{
    if (!out.empty() && out.back() == kPolylineBreak)
        out.pop_back();
}

} // namespace

std::vector<std::size_t> decimateSeries(std::span<const double> keys, std::span<const double> values,
    double keyLower, double keyUpper, int columns)
{
    const std::size_t n = std::min(keys.size(), values.size());
    std::vector<std::size_t> out;
    columns = std::max(1, columns);
    const bool ranged = std::isfinite(keyLower) && std::isfinite(keyUpper) && keyUpper > keyLower;
    const double scale = ranged ? columns / (keyUpper - keyLower) : 0.0;
    // -1: left of the range, `columns`: right of it.
    const auto columnOf = [&](double key) -> long long {
        if (!ranged)
            return 0;
        if (key < keyLower)
            return -1;
        if (key > keyUpper)
            return columns;
        return std::min<long long>(columns - 1, static_cast<long long>((key - keyLower) * scale));
    };

    bool open = false; // a column of the current run is being collected
    long long column = 0;
    std::size_t first = 0, last = 0, lowest = 0, highest = 0;
    const auto flush = [&] {
        if (!open)
            return;
        std::array<std::size_t, 4> kept { first, lowest, highest, last };
        std::sort(kept.begin(), kept.end());
        const auto end = std::unique(kept.begin(), kept.end());
        out.insert(out.end(), kept.begin(), end);
        open = false;
    };
    for (std::size_t i = 0; i < n; ++i) {
        const double k = keys[i];
        const double v = values[i];
        if (!std::isfinite(k) || !std::isfinite(v)) {
            flush();
            appendBreak(out);
            continue;
        }
        const long long c = columnOf(k);
        if (!open || c != column) {
            flush();
            open = true;
            column = c;
            first = last = lowest = highest = i;
            continue;
        }
        last = i;
        if (v < values[lowest])
            lowest = i;
        if (v > values[highest])
            highest = i;
    }
    flush();
    dropTrailingBreak(out);
    return out;
}

namespace {

// The state of one decimatePath call.
class PathWalker
{
public:
    PathWalker(std::span<const double> x, std::span<const double> y, const PathGrid &grid)
        : m_x(x)
        , m_y(y)
        , m_g(grid)
    {
        m_skip = grid.skipCoveredCells;
        const double nx = std::ceil((grid.xUpper - grid.xLower) / grid.cellX);
        const double ny = std::ceil((grid.yUpper - grid.yLower) / grid.cellY);
        m_nx = std::max(1.0, nx);
        m_ny = std::max(1.0, ny);
        // 2^27 cells are a 16 MiB bitmap (a 6,000 × 5,500 px plot at half-pixel cells); finer grids
        // only keep the cell rule.
        constexpr double kMaxCells = double(1 << 27);
        if (m_nx * m_ny > kMaxCells)
            m_skip = false;
        // calloc, not a zero-filled vector: a large block comes as fresh zero pages, so that a short
        // curve on a fine grid (each panel of a segment-grid page is first decimated on the whole
        // page's grid) costs the pages it touches, not a clear of the whole bitmap (that clear was
        // 12 % of a one-hour segment grid's PNG export).
        if (m_skip) {
            m_covered.reset(static_cast<std::uint64_t *>(
                std::calloc(std::size_t((m_nx * m_ny + 63) / 64), sizeof(std::uint64_t))));
            if (!m_covered)
                m_skip = false; // no memory for the bitmap: only the cell rule
        }
    }

    static bool valid(const PathGrid &g)
    {
        return std::isfinite(g.xLower) && std::isfinite(g.xUpper) && std::isfinite(g.yLower)
            && std::isfinite(g.yUpper) && g.xUpper > g.xLower && g.yUpper > g.yLower && std::isfinite(g.cellX)
            && std::isfinite(g.cellY) && g.cellX > 0 && g.cellY > 0;
    }

    // One run [a, end) of finite samples without a gap.
    void run(std::size_t a, std::size_t end)
    {
        // Samples within half a cell of the line through their neighbours go first (the straight
        // legs of a flight hold many samples per pixel of their width, not of their length).
        simplify(a, end);
        const std::vector<std::size_t> &v = m_simplified;
        std::size_t cur = a;
        bool drew = false;
        for (std::size_t k = 1; k < v.size(); ++k) {
            const std::size_t i = v[k];
            const bool lastOfRun = k + 1 == v.size();
            if (inside(cur) && inside(i) && sameCell(cur, i)) {
                // Within the kept sample's cell: left out, except where the drawn line ends.
                if (lastOfRun && m_lastEmitted == cur)
                    emit(i);
                continue;
            }
            if (segment(cur, i)) {
                if (m_lastEmitted != cur) {
                    appendBreak(m_out);
                    emit(cur);
                }
                emit(i);
                drew = true;
            }
            cur = i;
        }
        // A run that never left its first cell (a hover) is a dot of the pen's width.
        if (!drew && cur == a && end - a >= 2 && inside(a)) {
            const bool fresh = m_skip ? mark(cellIndex(m_x[a], m_y[a])) : true;
            if (fresh) {
                appendBreak(m_out);
                emit(a);
                emit(end - 1);
            }
        }
    }

    std::vector<std::size_t> take()
    {
        dropTrailingBreak(m_out);
        return std::move(m_out);
    }

private:
    bool inside(std::size_t i) const
    {
        return m_x[i] >= m_g.xLower && m_x[i] <= m_g.xUpper && m_y[i] >= m_g.yLower && m_y[i] <= m_g.yUpper;
    }
    double cellU(double x) const
    {
        return std::clamp(std::floor((x - m_g.xLower) / m_g.cellX), 0.0, m_nx - 1);
    }
    double cellV(double y) const
    {
        return std::clamp(std::floor((y - m_g.yLower) / m_g.cellY), 0.0, m_ny - 1);
    }
    bool sameCell(std::size_t a, std::size_t b) const
    {
        return cellU(m_x[a]) == cellU(m_x[b]) && cellV(m_y[a]) == cellV(m_y[b]);
    }
    std::uint64_t cellIndex(double x, double y) const
    {
        return std::uint64_t(cellV(y)) * std::uint64_t(m_nx) + std::uint64_t(cellU(x));
    }
    // Marks a cell covered; true if it was not.
    bool mark(std::uint64_t cell)
    {
        std::uint64_t &word = m_covered[cell / 64];
        const std::uint64_t bit = std::uint64_t(1) << (cell % 64);
        const bool fresh = !(word & bit);
        word |= bit;
        return fresh;
    }
    void emit(std::size_t i)
    {
        m_out.push_back(i);
        m_lastEmitted = i;
    }

    // Douglas–Peucker (util/douglaspeucker.h) of the run [a, end) in cell units with a tolerance of
    // half a cell, in chunks of 2,048 samples so that no input makes it quadratic in the run's length.
    // Leaves the kept indices, a and end - 1 included, in m_simplified.
    void simplify(std::size_t a, std::size_t end)
    {
        constexpr std::size_t kChunk = 2048;
        constexpr double kTolerance = 0.5; // cells
        m_simplified.clear();
        douglasPeucker(m_x.data(), m_y.data(), a, end, kTolerance, m_simplified, m_scratch, 1.0 / m_g.cellX,
            1.0 / m_g.cellY, kChunk);
    }

    // Whether the segment a→b is drawn: it crosses the rectangle and, with skipCoveredCells, enters
    // a cell the drawn line has not crossed yet (the cells it crosses are marked covered).
    bool segment(std::size_t a, std::size_t b)
    {
        double x0 = m_x[a], y0 = m_y[a], x1 = m_x[b], y1 = m_y[b];
        if (!clip(x0, y0, x1, y1))
            return false;
        if (!m_skip)
            return true;
        // Amanatides & Woo's traversal of the grid cells the clipped segment crosses.
        const double u0 = (x0 - m_g.xLower) / m_g.cellX, v0 = (y0 - m_g.yLower) / m_g.cellY;
        const double u1 = (x1 - m_g.xLower) / m_g.cellX, v1 = (y1 - m_g.yLower) / m_g.cellY;
        auto ix = static_cast<long long>(cellU(x0)), iy = static_cast<long long>(cellV(y0));
        const auto jx = static_cast<long long>(cellU(x1)), jy = static_cast<long long>(cellV(y1));
        const double du = u1 - u0, dv = v1 - v0;
        constexpr double inf = std::numeric_limits<double>::infinity();
        const int sx = du > 0 ? 1 : -1, sy = dv > 0 ? 1 : -1;
        const double dtx = du != 0 ? std::abs(1.0 / du) : inf;
        const double dty = dv != 0 ? std::abs(1.0 / dv) : inf;
        double tx = du > 0 ? (double(ix) + 1 - u0) / du : du < 0 ? (u0 - double(ix)) / -du : inf;
        double ty = dv > 0 ? (double(iy) + 1 - v0) / dv : dv < 0 ? (v0 - double(iy)) / -dv : inf;
        const long long nx = static_cast<long long>(m_nx), ny = static_cast<long long>(m_ny);
        const auto markAt = [&](long long cx, long long cy) {
            cx = std::clamp(cx, 0LL, nx - 1);
            cy = std::clamp(cy, 0LL, ny - 1);
            return mark(std::uint64_t(cy) * std::uint64_t(nx) + std::uint64_t(cx));
        };
        bool fresh = markAt(ix, iy);
        for (long long steps = std::llabs(jx - ix) + std::llabs(jy - iy); steps > 0; --steps) {
            if (tx < ty) {
                ix += sx;
                tx += dtx;
            } else {
                iy += sy;
                ty += dty;
            }
            fresh = markAt(ix, iy) || fresh;
        }
        return fresh;
    }

    // Liang–Barsky: clips the segment to the rectangle in place; false if it misses it.
    bool clip(double &x0, double &y0, double &x1, double &y1) const
    {
        double t0 = 0, t1 = 1;
        const double dx = x1 - x0, dy = y1 - y0;
        const double p[4] = { -dx, dx, -dy, dy };
        const double q[4] = { x0 - m_g.xLower, m_g.xUpper - x0, y0 - m_g.yLower, m_g.yUpper - y0 };
        for (int k = 0; k < 4; ++k) {
            if (p[k] == 0) {
                if (q[k] < 0)
                    return false;
                continue;
            }
            const double r = q[k] / p[k];
            if (p[k] < 0)
                t0 = std::max(t0, r);
            else
                t1 = std::min(t1, r);
            if (t0 > t1)
                return false;
        }
        const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
        x1 = x0 + t1 * dx;
        y1 = y0 + t1 * dy;
        x0 = ax;
        y0 = ay;
        return true;
    }

    std::span<const double> m_x, m_y;
    const PathGrid &m_g;
    double m_nx = 1, m_ny = 1;
    bool m_skip = true;
    struct Free
    {
        void operator()(std::uint64_t *p) const { std::free(p); }
    };
    std::unique_ptr<std::uint64_t[], Free> m_covered;
    std::vector<std::size_t> m_out;
    std::vector<std::size_t> m_simplified;
    DouglasPeuckerScratch m_scratch;
    std::size_t m_lastEmitted = kPolylineBreak;
};

} // namespace

std::vector<std::size_t> decimatePath(std::span<const double> x, std::span<const double> y,
    const PathGrid &grid, std::span<const double> t, double maxStepS)
{
    const std::size_t n = std::min(x.size(), y.size());
    const bool timed = t.size() >= n;
    const auto finite = [&](std::size_t i) { return std::isfinite(x[i]) && std::isfinite(y[i]); };
    const auto gapBefore = [&](std::size_t i) { return timed && !(t[i] - t[i - 1] <= maxStepS); };
    // Calls f(begin, end) for each run of finite samples without a time gap.
    const auto forEachRun = [&](auto &&f) {
        for (std::size_t i = 0; i < n;) {
            if (!finite(i)) {
                ++i;
                continue;
            }
            std::size_t end = i + 1;
            while (end < n && finite(end) && !gapBefore(end))
                ++end;
            f(i, end);
            i = end;
        }
    };
    if (!PathWalker::valid(grid)) {
        // No usable grid: nothing left out.
        std::vector<std::size_t> all;
        forEachRun([&](std::size_t begin, std::size_t end) {
            appendBreak(all);
            for (std::size_t k = begin; k < end; ++k)
                all.push_back(k);
        });
        return all;
    }
    PathWalker walker(x, y, grid);
    forEachRun([&](std::size_t begin, std::size_t end) { walker.run(begin, end); });
    return walker.take();
}

} // namespace skytrace
