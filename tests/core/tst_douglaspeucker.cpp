// Douglas–Peucker thinning of the track export (core/export/douglaspeucker.*): every point of the
// line lies within the tolerance of the kept polyline (checked by brute force, independently of the
// algorithm), the ends are kept, and a line that loops over itself for a long time — the shape that
// made the unchunked algorithm quadratic — is thinned correctly too.

#include "export/douglaspeucker.h"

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
    const std::vector<double> &x, const std::vector<double> &y, const std::vector<int> &kept)
{
    double worst = 0;
    for (std::size_t j = 0; j + 1 < kept.size(); ++j)
        for (int i = kept[j] + 1; i < kept[j + 1]; ++i)
            worst = std::max(worst,
                distanceToSegment(x[std::size_t(i)], y[std::size_t(i)], x[std::size_t(kept[j])],
                    y[std::size_t(kept[j])], x[std::size_t(kept[j + 1])], y[std::size_t(kept[j + 1])]));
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
            const std::vector<int> kept = douglasPeucker(x.data(), y.data(), 0, int(x.size()), tolerance);
            QCOMPARE(kept.front(), 0);
            QCOMPARE(kept.back(), int(x.size()) - 1);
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
        const std::vector<int> kept = douglasPeucker(x.data(), y.data(), 0, int(x.size()), 0.1);
        QCOMPARE(kept.front(), 0);
        QCOMPARE(kept.back(), int(x.size()) - 1);
        QVERIFY(worstDeviation(x, y, kept) <= 0.1 * (1 + 1e-12));
        QVERIFY2(kept.size() < x.size() / 2, qPrintable(QString::number(kept.size())));
    }

    void degenerateInputs()
    {
        const std::vector<double> x { 0, 1, 2 }, y { 0, 0, 0 };
        QVERIFY(douglasPeucker(x.data(), y.data(), 0, 0, 1.0).empty());
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 1, 1.0), std::vector<int> { 0 });
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 3, 1.0), (std::vector<int> { 0, 2 }));
        QCOMPARE(douglasPeucker(x.data(), y.data(), 0, 3, 0.0), (std::vector<int> { 0, 1, 2 }));
        // A point without a position is dropped, not kept.
        const std::vector<double> xn { 0, NAN, 2 }, yn { 0, 5, 0 };
        QCOMPARE(douglasPeucker(xn.data(), yn.data(), 0, 3, 1.0), (std::vector<int> { 0, 2 }));
    }
};

QTEST_GUILESS_MAIN(TestDouglasPeucker)
#include "tst_douglaspeucker.moc"
