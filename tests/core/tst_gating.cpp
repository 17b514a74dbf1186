// NIS gating of runSegmentFilter (DESIGN §7 "gating"): the gate rule and the re-initialisation after
// max_consecutive rejected points on constructed data, and detection / false-rejection rates on
// simulated flights with 10 % injected glitches (points 80–400 m away, as from another emitter).

#include "tracking/chisquare.h"
#include "tracking/segmentfilter.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace skytrace;

namespace {

FilterSettings gatedCv(double q, double r)
{
    FilterSettings s;
    s.model = MotionModel::CV;
    s.q = { q, q, 0.01 };
    s.r = { r, r };
    s.gating.enabled = true;
    return s;
}

// A straight, noise-free track at 10 m/s along x, one point per second.
std::vector<Measurement> straightLine(int n)
{
    std::vector<Measurement> m;
    for (int k = 0; k < n; ++k)
        m.push_back({ double(k), Eigen::Vector2d(10.0 * k, 0) });
    return m;
}

} // namespace

class TestGating : public QObject
{
    Q_OBJECT
private slots:
    void threshold()
    {
        // χ²₂(p) = −2 ln(1−p): the gate of the design (p = 0.99 → 9.21).
        QVERIFY(std::abs(chiSquareQuantile(2, 0.99) - 9.21034) < 1e-5);
    }

    // One outlier: gated, the output is the prediction (not pulled towards it), and the next good point
    // passes again. The NIS of the gated point is the one that failed the gate.
    void singleOutlier()
    {
        std::vector<Measurement> m = straightLine(30);
        m[20].z.y() += 200;
        std::vector<FilterPoint> gated, plain;
        runSegmentFilter(m, gatedCv(0.1, 4), gated, nullptr);
        FilterSettings off = gatedCv(0.1, 4);
        off.gating.enabled = false;
        runSegmentFilter(m, off, plain, nullptr);
        for (int k = 0; k < 30; ++k) {
            QCOMPARE(gated[k].gated, k == 20);
            QVERIFY(!gated[k].reinitialized);
        }
        QVERIFY(gated[20].nis > chiSquareQuantile(2, 0.99));
        QVERIFY(std::abs(gated[20].position().y()) < 1.0); // prediction of the straight line
        QVERIFY(plain[20].position().y() > 50.0); // what the ungated filter did
        // Before the outlier both runs are identical.
        QCOMPARE(gated[19].state, plain[19].state);
    }

    void maxConsecutive_data()
    {
        QTest::addColumn<int>("maxConsecutive");
        QTest::newRow("0: restart at once") << 0;
        QTest::newRow("1") << 1;
        QTest::newRow("3 (default)") << 3;
        QTest::newRow("5") << 5;
    }

    // From k = 20 the target hovers 500 m away, its points scattered ±15 m (no two in a row agree),
    // until k = 20 + maxConsecutive: exactly maxConsecutive points are gated
    // (predictions), the next one re-initialises the filter at the component-wise median of the refused
    // points and itself, and the track then follows the new position.
    void maxConsecutive()
    {
        QFETCH(int, maxConsecutive);
        std::vector<Measurement> m = straightLine(40);
        const int restart = 20 + maxConsecutive;
        for (int k = 20; k < 40; ++k) {
            // Hovering at (200, 500); before the restart ±15 m apart, 30 m from one point to the next:
            // more than the 10 m/s · 1 s + 3σ = 18.5 m within which two refusals agree.
            m[k].z = Eigen::Vector2d(200.0 + (k < restart ? ((k % 2) ? 15.0 : -15.0) : 0.0), 500.0);
        }
        FilterSettings s = gatedCv(0.1, 4);
        s.gating.maxConsecutive = maxConsecutive;
        QVERIFY(!validate(s));
        std::vector<FilterPoint> out;
        runSegmentFilter(m, s, out, nullptr);
        for (int k = 0; k < 40; ++k) {
            QCOMPARE(out[k].gated, k >= 20 && k < restart);
            QCOMPARE(out[k].reinitialized, k == restart);
        }
        // The median, computed independently: sort each coordinate of m[20..restart].
        std::vector<double> xs, ys;
        for (int k = 20; k <= restart; ++k) {
            xs.push_back(m[k].z.x());
            ys.push_back(m[k].z.y());
        }
        const auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            const std::size_t n = v.size();
            return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
        };
        QCOMPARE(out[restart].position(), Eigen::Vector2d(median(xs), median(ys)));
        QVERIFY(std::isfinite(out[restart].nis));
        QVERIFY((out[39].position() - m[39].z).norm() < 5.0);
    }

    // A permanent 500 m jump at k = 20 (the target is elsewhere): the second refused point agrees with
    // the first (they are as far apart as the track moves), so the filter restarts there, after one
    // prediction, whatever maxConsecutive allows.
    void twoAgreeingRefusalsRestart()
    {
        std::vector<Measurement> m = straightLine(40);
        for (int k = 20; k < 40; ++k)
            m[k].z.y() += 500;
        FilterSettings s = gatedCv(0.1, 4);
        std::vector<FilterPoint> out;
        runSegmentFilter(m, s, out, nullptr);
        QVERIFY(out[20].gated);
        QVERIFY(out[21].reinitialized);
        QCOMPARE(out[21].position(), 0.5 * (m[20].z + m[21].z));
        for (int k = 22; k < 40; ++k)
            QVERIFY(!out[k].gated && !out[k].reinitialized);
        QVERIFY((out[39].position() - m[39].z).norm() < 5.0);
    }

    // A hovering target whose points scatter ±20 m around (0, 500) after k = 20 (too far apart to agree
    // at σ = 2 m), and the point that triggers the restart is a glitch at (300, 800): the filter restarts
    // at the median of the refused points and that point, (0, 500), not at the glitch.
    void restartIsNotAtAGlitch()
    {
        std::vector<Measurement> m;
        for (int k = 0; k < 30; ++k)
            m.push_back({ double(k), Eigen::Vector2d(0, k < 20 ? 0.0 : 500.0) });
        m[20].z.x() = -20;
        m[21].z.x() = 20;
        m[22].z.x() = -20;
        m[23].z = Eigen::Vector2d(300, 800);
        FilterSettings s = gatedCv(0.01, 4);
        std::vector<FilterPoint> out;
        runSegmentFilter(m, s, out, nullptr);
        QVERIFY(out[20].gated && out[21].gated && out[22].gated);
        QVERIFY(out[23].reinitialized);
        QCOMPARE(out[23].position(), Eigen::Vector2d(0, 500));
    }

    // A restart on a glitch is refuted by the next point, which restarts the filter there: one
    // unconfirmed point is no track.
    void unconfirmedStartIsReplaced()
    {
        std::vector<Measurement> m = straightLine(30);
        m[0].z.y() += 200; // the segment starts on a glitch
        FilterSettings s = gatedCv(0.1, 4);
        std::vector<FilterPoint> out;
        runSegmentFilter(m, s, out, nullptr);
        QVERIFY(out[1].reinitialized);
        QCOMPARE(out[1].position(), m[1].z);
        QVERIFY((out[29].position() - m[29].z).norm() < 5.0);
    }

    // Simulated flights (CV with white-acceleration noise, 1 Hz, σ = 7 m RF noise) where 10 % of the
    // measurements are replaced by glitches 80–400 m from the truth. Detection = share of the points with
    // error > 60 m that are gated; false rejection = share of the other points that are gated.
    void glitchDetection()
    {
        std::mt19937_64 rng(314159);
        std::normal_distribution<double> g(0, 1);
        std::uniform_real_distribution<double> u(0, 1), dist(80, 400), angle(0, 2 * std::numbers::pi);
        const double q = 0.3, r = 50;
        const FilterSettings settings = gatedCv(q, r);
        int glitches = 0, detected = 0, good = 0, rejected = 0, reinits = 0;
        std::vector<FilterPoint> out;
        for (int flight = 0; flight < 20; ++flight) {
            std::vector<Measurement> m;
            std::vector<bool> isGlitch;
            double x = 0, y = 0, vx = 15 * std::cos(flight), vy = 15 * std::sin(flight);
            for (int k = 0; k < 300; ++k) {
                if (k > 0) {
                    // Exact discretisation of white acceleration over T = 1 s (Q = q[[1/3, 1/2], [1/2, 1]]).
                    const double a1 = g(rng), a2 = g(rng), b1 = g(rng), b2 = g(rng);
                    const double dvx = std::sqrt(q) * a1, dvy = std::sqrt(q) * b1;
                    const double dpx = std::sqrt(q) * (a1 / 2 + a2 / std::sqrt(12.0));
                    const double dpy = std::sqrt(q) * (b1 / 2 + b2 / std::sqrt(12.0));
                    x += vx + dpx;
                    y += vy + dpy;
                    vx += dvx;
                    vy += dvy;
                }
                // Never the first point of a flight: it initialises the filter.
                const bool glitch = k > 0 && u(rng) < 0.10;
                Eigen::Vector2d z(x + std::sqrt(r) * g(rng), y + std::sqrt(r) * g(rng));
                if (glitch) {
                    const double d = dist(rng), a = angle(rng);
                    z = Eigen::Vector2d(x + d * std::cos(a), y + d * std::sin(a));
                }
                m.push_back({ double(k), z });
                isGlitch.push_back((z - Eigen::Vector2d(x, y)).norm() > 60);
            }
            runSegmentFilter(m, settings, out, nullptr);
            for (std::size_t k = 1; k < m.size(); ++k) {
                reinits += out[k].reinitialized;
                if (isGlitch[k]) {
                    ++glitches;
                    detected += out[k].gated;
                } else {
                    ++good;
                    rejected += out[k].gated;
                }
            }
        }
        const double detection = double(detected) / glitches, falseRejection = double(rejected) / good;
        qInfo("gating p=0.99: %d glitches, detected %d (%.1f %%); %d good points, rejected %d (%.2f %%); "
              "%d re-initialisations",
            glitches, detected, 100 * detection, good, rejected, 100 * falseRejection, reinits);
        QVERIFY(glitches > 400);
        QVERIFY(detection >= 0.90);
        QVERIFY(falseRejection < 0.05);
    }
};

QTEST_GUILESS_MAIN(TestGating)
#include "tst_gating.moc"
