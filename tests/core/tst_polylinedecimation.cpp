// Decimation of polylines to the output's resolution (util/polylinedecimation, issue #13), checked
// against brute force: decimateSeries keeps the first, last, lowest and highest sample of every
// column (columns and extremes found here independently, per run between gaps), never joins across
// a gap and stays within 4 samples a column; decimatePath leaves no sample inside the visible
// rectangle farther than half a cell plus a cell diagonal from the line it draws, draws nothing farther than
// that from the original path (the line is clipped right where the path leaves and re-enters), never draws
// across a gap, keeps every vertex of a zig-zag coarser than a cell and collapses a racetrack flown fifty
// times to about one lap; degenerate inputs (no, one or two samples, all NaN, constant, an empty range or
// grid) give what is drawn without decimation.

#include "util/polylinedecimation.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace skytrace;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The lines drawn from decimated indices: each pair of consecutive indices without a break between.
std::vector<std::pair<std::size_t, std::size_t>> drawnSegments(const std::vector<std::size_t> &kept)
{
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t k = 1; k < kept.size(); ++k)
        if (kept[k - 1] != kPolylineBreak && kept[k] != kPolylineBreak)
            out.emplace_back(kept[k - 1], kept[k]);
    return out;
}

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by)
{
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double s = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (ax + s * dx), py - (ay + s * dy));
}

// Indices are increasing, breaks never doubled, first or last.
void checkWellFormed(const std::vector<std::size_t> &kept, std::size_t n)
{
    if (kept.empty())
        return;
    QVERIFY(kept.front() != kPolylineBreak);
    QVERIFY(kept.back() != kPolylineBreak);
    std::size_t previous = 0;
    bool any = false;
    for (std::size_t k = 0; k < kept.size(); ++k) {
        if (kept[k] == kPolylineBreak) {
            QVERIFY(kept[k - 1] != kPolylineBreak);
            continue;
        }
        QVERIFY(kept[k] < n);
        if (any)
            QVERIFY2(kept[k] > previous, "indices in input order");
        previous = kept[k];
        any = true;
    }
}

// A random walk at 10 Hz with spikes (glitches) and NaN gaps.
struct Series
{
    std::vector<double> t, v;
};

Series walkWithGlitches(std::size_t n, unsigned seed, bool gaps)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> step(0.0, 0.3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Series s;
    double v = 15;
    for (std::size_t i = 0; i < n; ++i) {
        s.t.push_back(0.1 * double(i));
        v += step(rng);
        double value = v;
        if (u(rng) < 0.002)
            value += u(rng) < 0.5 ? 40 : -40; // a one-sample glitch
        if (gaps && u(rng) < 0.001)
            value = kNaN;
        s.v.push_back(value);
    }
    return s;
}

// Samples [a, b] of a run (no NaN inside) all kept?
bool containsIndex(const std::vector<std::size_t> &kept, std::size_t i)
{
    return std::binary_search(kept.begin(), kept.end(), i, [](std::size_t x, std::size_t y) {
        // Breaks (the largest value) never compare below a real index.
        return x < y;
    });
}

} // namespace

class TestPolylineDecimation : public QObject
{
    Q_OBJECT

private slots:
    void seriesKeepsEveryColumnExtreme_data();
    void seriesKeepsEveryColumnExtreme();
    void seriesDegenerateInputs();
    void pathStaysWithinOneCell_data();
    void pathStaysWithinOneCell();
    void pathKeepsZigZagVertices();
    void pathCollapsesRepeatedLaps();
    void pathDegenerateInputs();
};

void TestPolylineDecimation::seriesKeepsEveryColumnExtreme_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<double>("lower");
    QTest::addColumn<double>("upper");
    QTest::addColumn<int>("columns");
    QTest::addColumn<bool>("gaps");
    QTest::newRow("whole, 800 columns") << 100000 << 0.0 << 9999.9 << 800 << false;
    QTest::newRow("whole with gaps") << 100000 << 0.0 << 9999.9 << 800 << true;
    QTest::newRow("zoomed in") << 100000 << 1234.5 << 1300.0 << 1000 << true;
    QTest::newRow("more columns than samples") << 500 << 0.0 << 49.9 << 2000 << true;
    QTest::newRow("one column") << 20000 << 0.0 << 1999.9 << 1 << true;
}

void TestPolylineDecimation::seriesKeepsEveryColumnExtreme()
{
    QFETCH(int, n);
    QFETCH(double, lower);
    QFETCH(double, upper);
    QFETCH(int, columns);
    QFETCH(bool, gaps);
    const Series s = walkWithGlitches(std::size_t(n), 7, gaps);
    const std::vector<std::size_t> kept = decimateSeries(s.t, s.v, lower, upper, columns);
    checkWellFormed(kept, s.t.size());

    std::vector<std::size_t> indices; // without the breaks, for the look-ups
    for (std::size_t i : kept)
        if (i != kPolylineBreak)
            indices.push_back(i);

    // Brute force: a column is [lower + c·w, lower + (c+1)·w), the samples before lower one column,
    // those after upper another; a run ends at a NaN.
    const double w = (upper - lower) / columns;
    const auto columnOf = [&](double t) {
        if (t < lower)
            return -1;
        if (t > upper)
            return columns;
        int c = int(std::floor((t - lower) / w));
        // The boundary sample t == upper belongs to the last column; a sample a rounding error
        // below a boundary may fall on either side, so the brute force follows the same floor.
        return std::min(c, columns - 1);
    };
    int groups = 0;
    std::size_t i = 0;
    while (i < s.t.size()) {
        if (std::isnan(s.v[i])) {
            ++i;
            continue;
        }
        const int c = columnOf(s.t[i]);
        std::size_t j = i;
        std::size_t lo = i, hi = i;
        while (j < s.t.size() && !std::isnan(s.v[j]) && columnOf(s.t[j]) == c) {
            if (s.v[j] < s.v[lo])
                lo = j;
            if (s.v[j] > s.v[hi])
                hi = j;
            ++j;
        }
        ++groups;
        for (std::size_t must : { i, j - 1, lo, hi })
            QVERIFY2(containsIndex(indices, must),
                qPrintable(QStringLiteral("column %1 lost sample %2").arg(c).arg(must)));
        // Nothing else of the group: at most 4.
        const auto from = std::lower_bound(indices.begin(), indices.end(), i);
        const auto to = std::lower_bound(indices.begin(), indices.end(), j);
        QVERIFY(to - from <= 4);
        i = j;
    }
    QVERIFY(indices.size() <= std::size_t(4 * groups));
    // Gaps: a break between two kept samples exactly when a NaN lies between them.
    for (std::size_t k = 1; k < kept.size(); ++k) {
        if (kept[k] == kPolylineBreak)
            continue;
        const bool broken = kept[k - 1] == kPolylineBreak;
        const std::size_t a = broken ? kept[k - 2] : kept[k - 1];
        bool nanBetween = false;
        for (std::size_t m = a + 1; m < kept[k]; ++m)
            nanBetween = nanBetween || std::isnan(s.v[m]);
        QCOMPARE(broken, nanBetween);
    }
    if (!gaps && lower <= s.t.front() && upper >= s.t.back())
        QVERIFY(indices.size() <= std::size_t(4 * columns));
}

void TestPolylineDecimation::seriesDegenerateInputs()
{
    using V = std::vector<double>;
    using I = std::vector<std::size_t>;
    QCOMPARE(decimateSeries(V {}, V {}, 0, 1, 100), I {});
    QCOMPARE(decimateSeries(V { 0.5 }, V { 3 }, 0, 1, 100), I { 0 });
    QCOMPARE(decimateSeries(V { 0.2, 0.7 }, V { 3, 4 }, 0, 1, 100), (I { 0, 1 }));
    QCOMPARE(decimateSeries(V { 0.2, 0.7 }, V { 3, 4 }, 0, 1, 1), (I { 0, 1 }));
    QCOMPARE(decimateSeries(V { 0, 1, 2 }, V { kNaN, kNaN, kNaN }, 0, 2, 10), I {});
    // NaN at either end: no break at the ends; one in the middle: one break.
    QCOMPARE(decimateSeries(V { 0, 1, 2, 3, 4 }, V { kNaN, 1, kNaN, 2, kNaN }, 0, 4, 100),
        (I { 1, kPolylineBreak, 3 }));
    // Mismatched lengths: the common part.
    QCOMPARE(decimateSeries(V { 0, 1, 2 }, V { 5 }, 0, 2, 10), I { 0 });

    // Constant: first and last of each column.
    V t(10000), v(10000, 2.5);
    for (std::size_t i = 0; i < t.size(); ++i)
        t[i] = double(i);
    const I constant = decimateSeries(t, v, 0, 9999, 10);
    QCOMPARE(constant.size(), std::size_t(20));
    QCOMPARE(constant.front(), std::size_t(0));
    QCOMPARE(constant.back(), std::size_t(9999));

    // An empty range (and columns ≤ 0) is one column: first, lowest, highest, last.
    v[1234] = -7;
    v[8765] = 9;
    for (const auto &[lower, upper, columns] :
        { std::tuple { 5.0, 5.0, 100 }, std::tuple { 0.0, 9999.0, 0 }, std::tuple { kNaN, 1.0, 10 } })
        QCOMPARE(decimateSeries(t, v, lower, upper, columns), (I { 0, 1234, 8765, 9999 }));
}

void TestPolylineDecimation::pathStaysWithinOneCell_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<bool>("skipCovered");
    QTest::addColumn<double>("cell");
    QTest::addColumn<double>("zoom"); // the visible rectangle's half-size
    for (bool skip : { true, false }) {
        const char *tag = skip ? "skip covered" : "all cells";
        QTest::addRow("random walk, %s", tag) << 0 << skip << 0.5 << 60.0;
        QTest::addRow("random walk zoomed, %s", tag) << 0 << skip << 0.05 << 20.0;
        QTest::addRow("racetrack, %s", tag) << 1 << skip << 0.5 << 200.0;
        QTest::addRow("racetrack zoomed into a turn, %s", tag) << 1 << skip << 0.1 << 30.0;
        QTest::addRow("gaps, %s", tag) << 2 << skip << 0.5 << 60.0;
    }
}

void TestPolylineDecimation::pathStaysWithinOneCell()
{
    QFETCH(int, kind);
    QFETCH(bool, skipCovered);
    QFETCH(double, cell);
    QFETCH(double, zoom);
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> x, y, t;
    const std::size_t n = 20000;
    double px = 0, py = 0, heading = 0;
    for (std::size_t i = 0; i < n; ++i) {
        t.push_back(0.1 * double(i));
        if (kind == 1) {
            // 300 m legs and turns of radius 38 m at 10 m/s, GPS noise 0.3 m: laps on top of each other.
            const double s = std::fmod(t.back(), 84.0);
            const double r = 38.2;
            if (s < 30)
                px = -150 + 10 * s, py = 0;
            else if (s < 42)
                px = 150 + r * std::sin((s - 30) / 12 * M_PI), py = r - r * std::cos((s - 30) / 12 * M_PI);
            else if (s < 72)
                px = 150 - 10 * (s - 42), py = 2 * r;
            else
                px = -150 - r * std::sin((s - 72) / 12 * M_PI), py = r + r * std::cos((s - 72) / 12 * M_PI);
            x.push_back(px + 0.3 * noise(rng));
            y.push_back(py + 0.3 * noise(rng));
        } else {
            heading += 0.2 * noise(rng);
            px += 0.8 * std::cos(heading);
            py += 0.8 * std::sin(heading);
            x.push_back(px);
            y.push_back(py);
            if (kind == 2 && u(rng) < 0.003)
                x.back() = kNaN;
            if (kind == 2 && u(rng) < 0.003)
                t.back() += 5; // a dropout before this sample
        }
    }
    const double maxStep = 2.0;
    PathGrid grid;
    // The zoomed racetrack looks into the right turn, the random walk at its middle sample.
    const double cx = kind == 1 ? 170.0 : kind == 0 ? x[n / 2] : 0.0;
    const double cy = kind == 1 ? 38.0 : kind == 0 ? y[n / 2] : 0.0;
    grid.xLower = cx - zoom;
    grid.xUpper = cx + zoom;
    grid.yLower = cy - 0.6 * zoom;
    grid.yUpper = cy + 0.6 * zoom;
    grid.cellX = grid.cellY = cell;
    grid.skipCoveredCells = skipCovered;
    const std::vector<std::size_t> kept = decimatePath(x, y, grid, t, maxStep);
    checkWellFormed(kept, n);
    const auto segments = drawnSegments(kept);
    QVERIFY(!segments.empty());
    // Half a cell (the Douglas–Peucker step) plus a cell diagonal (the cell rule).
    const double tolerance = cell * (0.5 + std::sqrt(2.0)) * (1 + 1e-9);
    const auto inside = [&](double a, double b) {
        return a >= grid.xLower && a <= grid.xUpper && b >= grid.yLower && b <= grid.yUpper;
    };
    const auto gapBefore = [&](std::size_t i) {
        return std::isnan(x[i]) || std::isnan(x[i - 1]) || t[i] - t[i - 1] > maxStep;
    };

    // Every visible sample that is part of a line (has a neighbour in its run) near the drawn line.
    std::size_t checked = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!inside(x[i], y[i]))
            continue;
        const bool lonely = (i == 0 || gapBefore(i)) && (i + 1 == n || gapBefore(i + 1));
        if (lonely)
            continue;
        double best = std::numeric_limits<double>::infinity();
        for (const auto &[a, b] : segments)
            best = std::min(best, distanceToSegment(x[i], y[i], x[a], y[a], x[b], y[b]));
        QVERIFY2(best <= tolerance,
            qPrintable(QStringLiteral("sample %1 is %2 from the drawn line").arg(i).arg(best)));
        ++checked;
    }
    QVERIFY2(checked > 20, qPrintable(QString::number(checked)));

    // The drawn line invents nothing: every drawn segment joins samples of one run, and each of its
    // visible points lies near the original path.
    std::vector<std::pair<std::size_t, std::size_t>> original;
    for (std::size_t i = 1; i < n; ++i)
        if (!gapBefore(i))
            original.emplace_back(i - 1, i);
    for (const auto &[a, b] : segments) {
        for (std::size_t m = a + 1; m <= b; ++m)
            QVERIFY2(!gapBefore(m), "a drawn segment crosses a gap");
        for (int k = 0; k <= 8; ++k) {
            const double s = k / 8.0;
            const double qx = x[a] + s * (x[b] - x[a]), qy = y[a] + s * (y[b] - y[a]);
            if (!inside(qx, qy))
                continue;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t m = a; m < b && best > tolerance; ++m)
                best = std::min(best, distanceToSegment(qx, qy, x[m], y[m], x[m + 1], y[m + 1]));
            QVERIFY2(best <= tolerance,
                qPrintable(
                    QStringLiteral("drawn segment %1–%2 leaves the path by %3").arg(a).arg(b).arg(best)));
        }
    }

    // Bounded by the cells the path crosses: three entries per cell (found here by sampling the
    // original segments at an eighth of a cell) plus three per run.
    std::set<std::pair<long long, long long>> cells;
    std::size_t runs = 1;
    for (std::size_t i = 1; i < n; ++i) {
        if (gapBefore(i)) {
            ++runs;
            continue;
        }
        const double len = std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
        const int steps = std::max(1, int(std::ceil(8 * len / cell)));
        for (int k = 0; k <= steps; ++k) {
            const double s = double(k) / steps;
            const double qx = x[i - 1] + s * (x[i] - x[i - 1]), qy = y[i - 1] + s * (y[i] - y[i - 1]);
            if (inside(qx, qy))
                cells.emplace(std::llround(std::floor((qx - grid.xLower) / cell)),
                    std::llround(std::floor((qy - grid.yLower) / cell)));
        }
    }
    if (skipCovered)
        QVERIFY2(kept.size() <= 3 * cells.size() + 3 * runs,
            qPrintable(QStringLiteral("%1 kept for %2 cells").arg(kept.size()).arg(cells.size())));
    QVERIFY(kept.size() < n);
}

void TestPolylineDecimation::pathKeepsZigZagVertices()
{
    // A zig-zag of amplitude 2 cells at 1.5 cells a step: every vertex is farther than a cell from
    // its neighbours' line and must be drawn, the first and last included.
    std::vector<double> x, y;
    for (int i = 0; i < 400; ++i) {
        x.push_back(1.5 * i);
        y.push_back(i % 2 ? 2.0 : -2.0);
    }
    PathGrid grid { -10, 610, -50, 50, 1.0, 1.0, true };
    std::vector<std::size_t> all(x.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = i;
    QCOMPARE(decimatePath(x, y, grid), all);
    // Finer than a cell the zig-zag collapses to a line through the cells it crosses.
    std::vector<double> fx(x), fy(y);
    for (std::size_t i = 0; i < fx.size(); ++i) {
        fx[i] *= 0.01;
        fy[i] = 0.5 + 0.01 * fy[i]; // inside one row of cells
    }
    const std::vector<std::size_t> fine = decimatePath(fx, fy, grid);
    QVERIFY2(fine.size() <= 8, qPrintable(QString::number(fine.size()))); // 6 cells along
    QCOMPARE(fine.front(), std::size_t(0));
    QCOMPARE(fine.back(), std::size_t(399));
}

void TestPolylineDecimation::pathCollapsesRepeatedLaps()
{
    // Fifty laps of a 2,000-sample circle of radius 100 cells, each exactly on the last: the covered
    // cells leave about one lap (the first, ~30 vertices after Douglas–Peucker) and a few breaks.
    std::vector<double> x, y;
    const int perLap = 2000;
    for (int i = 0; i < 50 * perLap; ++i) {
        const double a = 2 * M_PI * (i % perLap) / perLap;
        x.push_back(100 * std::cos(a));
        y.push_back(100 * std::sin(a));
    }
    PathGrid grid { -120, 120, -120, 120, 1.0, 1.0, true };
    const std::vector<std::size_t> kept = decimatePath(x, y, grid);
    QVERIFY2(kept.size() < std::size_t(perLap / 10), qPrintable(QString::number(kept.size())));
    // Without skipping covered cells every lap is drawn again.
    grid.skipCoveredCells = false;
    const std::size_t everyLap = decimatePath(x, y, grid).size();
    QVERIFY2(
        everyLap > 15 * kept.size(), qPrintable(QStringLiteral("%1 vs %2").arg(everyLap).arg(kept.size())));
}

void TestPolylineDecimation::pathDegenerateInputs()
{
    using V = std::vector<double>;
    using I = std::vector<std::size_t>;
    const PathGrid grid { 0, 10, 0, 10, 0.5, 0.5, true };
    QCOMPARE(decimatePath(V {}, V {}, grid), I {});
    // One sample draws nothing (QCustomPlot draws no line of one point either); kept as it is.
    QVERIFY(decimatePath(V { 1 }, V { 1 }, grid).size() <= 1);
    QCOMPARE(decimatePath(V { 1, 5 }, V { 1, 5 }, grid), (I { 0, 1 }));
    QCOMPARE(decimatePath(V { kNaN, kNaN }, V { 1, 2 }, grid), I {});
    // A hover inside one cell is a dot: its first and last sample.
    const V still(100, 3.1);
    QCOMPARE(decimatePath(still, still, grid), (I { 0, 99 }));
    // Two samples outside on either side: the line crosses the rectangle and is kept.
    QCOMPARE(decimatePath(V { -5, 15 }, V { 5, 5 }, grid), (I { 0, 1 }));
    // Outside and not crossing: nothing drawn.
    QCOMPARE(decimatePath(V { -5, -3, -4 }, V { 5, 6, 7 }, grid), I {});
    // A gap in time breaks the line.
    QCOMPARE(decimatePath(V { 1, 5, 9 }, V { 1, 5, 9 }, grid, V { 0, 1, 10 }, 2.0), (I { 0, 1 }));
    QCOMPARE(decimatePath(V { 1, 5, 9, 2 }, V { 1, 5, 9, 8 }, grid, V { 0, 1, 10, 11 }, 2.0),
        (I { 0, 1, kPolylineBreak, 2, 3 }));
    // No area or no cell size: every sample.
    for (const PathGrid &bad : { PathGrid { 0, 0, 0, 10, 0.5, 0.5, true },
             PathGrid { 0, 10, 0, 10, 0, 0.5, true }, PathGrid { 0, kNaN, 0, 10, 0.5, 0.5, true } })
        QCOMPARE(decimatePath(V { 1, 1.1, 1.2 }, V { 1, 1.1, 1.2 }, bad), (I { 0, 1, 2 }));
}

QTEST_GUILESS_MAIN(TestPolylineDecimation)
#include "tst_polylinedecimation.moc"
