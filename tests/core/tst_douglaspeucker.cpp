// Douglas–Peucker thinning (core/util/douglaspeucker.*, used by the track export and the path
// decimation): every point of the
// line lies within the tolerance of the kept polyline (checked by brute force, independently of the
// algorithm), the ends are kept, and a line that loops over itself for a long time — the shape that
// made the unchunked algorithm quadratic — is thinned correctly too.

#include "util/douglaspeucker.h"

#include <QTest>

#include <cmath>
#include <random>
#include <vector>

using namespace skytrace;

namespace {

double distanceToSegment(double px, double py, double ax, double ay, double bx, double by)
{
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

// The largest distance of any point to the polyline through the kept points, segment by segment.
double worstDeviation(
    const std::vector<double> &x, const std::vector<double> &y, const std::vector<std::size_t> &kept)
{
    double worst = 0;
    for (std::size_t j = 0; j + 1 < kept.size(); ++j)
        for (std::size_t i = kept[j] + 1; i < kept[j + 1]; ++i)
            worst = std::max(
                worst, distanceToSegment(x[i], y[i], x[kept[j]], y[kept[j]], x[kept[j + 1]], y[kept[j + 1]]));
    return worst;
}

} // namespace

class TestDouglasPeucker : public QObject
{
    Q_OBJECT
private slots:
    void randomWalkWithinTolerance()
    {
        std::mt19937 rng(13);
        std::normal_distribution<double> step(0.0, 0.3);
        std::vector<double> x { 0.0 }, y { 0.0 };
        for (int i = 1; i < 20000; ++i) {
            x.push_back(x.back() + 1.0 + step(rng));
            y.push_back(y.back() + step(rng));
        }
        for (const double tolerance : { 0.05, 0.1, 1.0, 5.0 }) {
            const std::vector<std::size_t> kept = douglasPeucker(x.data(), y.data(), 0, x.size(), tolerance);
            QCOMPARE(kept.front(), std::size_t(0));
            QCOMPARE(kept.back(), x.size() - 1);
            QVERIFY(std::is_sorted(kept.begin(), kept.end()));
            QVERIFY2(worstDeviation(x, y, kept) <= tolerance * (1 + 1e-12),
                qPrintable(QString::number(tolerance)));
            QVERIFY(kept.size() < x.size());
        }
    }

    // 1,000 laps of a 420-sample racetrack (30 s legs, 12 s half turns at 10 Hz), 2 cm of noise.
    void loopingLineWithinTolerance()
    {
        std::mt19937 rng(14);
        std::normal_distribution<double> noise(0.0, 0.02);
        std::vector<double> x, y;
        const double radius = 120.0 / M_PI;
        for (int i = 0; i < 420000; ++i) {
            const double u = std::fmod(i * 0.1, 84.0);
            double px, py;
            if (u < 30) {
                px = -150 + 10 * u, py = -radius;
            } else if (u < 42) {
                const double a = -M_PI / 2 + M_PI * (u - 30) / 12;
                px = 150 + radius * std::cos(a), py = radius * std::sin(a);
            } else if (u < 72) {
                px = 150 - 10 * (u - 42), py = radius;
            } else {
                const double a = M_PI / 2 + M_PI * (u - 72) / 12;
                px = -150 + radius * std::cos(a), py = radius * std::sin(a);
            }
            x.push_back(px + noise(rng));
            y.push_back(py + noise(rng));
        }
        const std::vector<std::size_t> kept = douglasPeucker(x.data(), y.data(), 0, x.size(), 0.1);
        QCOMPARE(kept.front(), std::size_t(0));
        QCOMPARE(kept.back(), x.size() - 1);
        QVERIFY(worstDeviation(x, y, kept) <= 0.1 * (1 + 1e-12));
        QVERIFY2(kept.size() < x.size() / 2, qPrintable(QString::number(kept.size())));
    }

    void degenerateInputs()
    {
        const std::vector<double> x { 0, 1, 2 }, y { 0, 0, 0 };
        QVERIFY(douglasPeucker(x.data(), y.data(), 0, 0, 1.0).empty());
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 1, 1.0), std::vector<std::size_t> { 0 });
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 3, 1.0), (std::vector<std::size_t> { 0, 2 }));
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 3, 0.0), (std::vector<std::size_t> { 0, 1, 2 }));
        // A point without a position is dropped, not kept.
        const std::vector<double> xn { 0, NAN, 2 }, yn { 0, 5, 0 };
        QCOMPARE(douglasPeucker(xn.data(), yn.data(), 0, 3, 1.0), (std::vector<std::size_t> { 0, 2 }));
    }

    // The decimation's use: distances in scaled units (cells of 0.5 × 2 m here), in chunks.
    void scaledUnitsAndChunks()
    {
        const std::vector<double> x { 0, 10, 20 }, y { 0, 0.8, 0 };
        std::vector<std::size_t> kept;
        DouglasPeuckerScratch scratch;
        douglasPeucker(x.data(), y.data(), 0, 3, 1.0, kept, scratch, 1.0, 1.0);
        QCOMPARE(kept, (std::vector<std::size_t> { 0, 2 })); // 0.8 m < 1
        kept.clear();
        douglasPeucker(x.data(), y.data(), 0, 3, 1.0, kept, scratch, 0.5, 2.0);
        QCOMPARE(kept, (std::vector<std::size_t> { 0, 1, 2 })); // 1.6 cells > 1
        // A straight line in chunks of 3 steps keeps exactly the chunk ends.
        std::vector<double> lx(10), ly(10, 0.0);
        for (std::size_t i = 0; i < lx.size(); ++i)
            lx[i] = double(i);
        kept.clear();
        douglasPeucker(lx.data(), ly.data(), 0, lx.size(), 0.1, kept, scratch, 1.0, 1.0, 3);
        QCOMPARE(kept, (std::vector<std::size_t> { 0, 3, 6, 9 }));
    }
};

QTEST_GUILESS_MAIN(TestDouglasPeucker)
#include "tst_douglaspeucker.moc"
