// Innovation-adaptive R (filter.adaptive_r, docs/adaptive-r.md): on simulated straight and turning
// flights measured with known white noise, R started 16× too high or 25× too low converges to the
// simulated R within 20 % (mean over the second half, five seeds each); the window is the one asked
// for (R stays put until half of it is filled); without the option R never moves; glitches refused
// by the gate never enter the window; the project file keeps the option and refuses a bad window;
// the demo's report gives each segment's adapted R.

#include "analysis/analysisrun.h"
#include "tracking/segmentfilter.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <random>

using namespace skytrace;

namespace {

// A CV flight at (8, 3) m/s, or a constant turn, sampled every second with N(0, sigma²) per axis.
std::vector<Measurement> simulate(quint64 seed, double sigma, bool turn, int n = 600)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    std::vector<Measurement> out;
    for (int k = 0; k < n; ++k) {
        const double t = double(k);
        Eigen::Vector2d p = turn ? Eigen::Vector2d(200.0 * std::cos(0.05 * t), 200.0 * std::sin(0.05 * t))
                                 : Eigen::Vector2d(8.0 * t, 3.0 * t);
        out.push_back({ t, p + Eigen::Vector2d(noise(rng), noise(rng)) });
    }
    return out;
}

FilterSettings settings(MotionModel model, double startR, bool adaptive)
{
    FilterSettings s;
    s.model = model;
    s.q = model == MotionModel::CT ? ProcessNoise { 0.01, 0.01, 1e-6 } : ProcessNoise { 0.01, 0.01, 0.0 };
    s.r = { startR, startR };
    s.adaptiveR.enabled = adaptive;
    s.adaptiveR.window = 30;
    return s;
}

// Mean of the R the second half of the run used, per axis averaged.
double meanLateR(const std::vector<FilterPoint> &points)
{
    double sum = 0;
    int n = 0;
    for (std::size_t k = points.size() / 2; k < points.size(); ++k, ++n)
        sum += 0.5 * (points[k].r.rx + points[k].r.ry);
    return sum / n;
}

} // namespace

class TestAdaptiveR : public QObject
{
    Q_OBJECT

private slots:
    void convergesToTheSimulatedR_data()
    {
        QTest::addColumn<int>("model");
        QTest::addColumn<bool>("turn");
        QTest::addColumn<double>("startR");
        QTest::newRow("CV, 16x too high") << int(MotionModel::CV) << false << 400.0;
        QTest::newRow("CV, 25x too low") << int(MotionModel::CV) << false << 1.0;
        QTest::newRow("CT, 16x too high") << int(MotionModel::CT) << true << 400.0;
        QTest::newRow("CA, 25x too low") << int(MotionModel::CA) << false << 1.0;
    }

    void convergesToTheSimulatedR()
    {
        QFETCH(int, model);
        QFETCH(bool, turn);
        QFETCH(double, startR);
        const double sigma = 5.0, simulated = sigma * sigma;
        std::vector<FilterPoint> out;
        for (quint64 seed = 1; seed <= 5; ++seed) {
            const auto z = simulate(seed, sigma, turn);
            runSegmentFilter(z, settings(MotionModel(model), startR, true), out, nullptr);
            const double r = meanLateR(out);
            QVERIFY2(std::abs(r / simulated - 1.0) <= 0.2,
                qPrintable(QStringLiteral("seed %1: R %2 against %3").arg(seed).arg(r).arg(simulated)));
            QVERIFY(std::isfinite(out.back().position().x()));
        }
    }

    void waitsForHalfTheWindowAndStaysPutWithoutTheOption()
    {
        const auto z = simulate(3, 5.0, false, 100);
        std::vector<FilterPoint> out;
        runSegmentFilter(z, settings(MotionModel::CV, 400.0, true), out, nullptr);
        // The first update is at k = 1; 15 updates fill half of a 30 window: k = 1 … 15 use the start R.
        for (int k = 0; k <= 15; ++k)
            QCOMPARE(out[std::size_t(k)].r.rx, 400.0);
        QVERIFY(out[16].r.rx != 400.0);
        runSegmentFilter(z, settings(MotionModel::CV, 400.0, false), out, nullptr);
        for (const FilterPoint &p : out)
            QCOMPARE(p.r.rx, 400.0);
    }

    void refusedGlitchesDoNotEnterTheWindow()
    {
        auto z = simulate(4, 5.0, false);
        for (std::size_t k = 40; k < z.size(); k += 10)
            z[k].z += Eigen::Vector2d(250.0, -150.0); // another emitter, now and then
        FilterSettings s = settings(MotionModel::CV, 25.0, true);
        s.gating.enabled = true;
        std::vector<FilterPoint> out;
        runSegmentFilter(z, s, out, nullptr);
        int gated = 0;
        for (const FilterPoint &p : out)
            gated += p.gated ? 1 : 0;
        QVERIFY2(gated >= 50, qPrintable(QString::number(gated)));
        const double r = meanLateR(out);
        QVERIFY2(std::abs(r / 25.0 - 1.0) <= 0.2, qPrintable(QString::number(r)));
    }

    void projectFileAndReport()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        QVERIFY(!project->filter.adaptiveR.enabled);
        Project adaptive = *project;
        adaptive.filter.adaptiveR.enabled = true;
        adaptive.filter.adaptiveR.window = 12;
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.skytrace.json"));
        QVERIFY(saveProject(adaptive, path));
        auto reloaded = loadProject(path);
        QVERIFY(reloaded);
        QCOMPARE(reloaded->filter.adaptiveR, adaptive.filter.adaptiveR);
        auto run = runAnalysis(*reloaded);
        QVERIFY(run);
        auto plain = runAnalysis(*project);
        QVERIFY(plain);
        int adapted = 0;
        for (const SegmentResult &s : run->result.segments)
            if (s.filtered() && s.nClean >= 8) {
                QVERIFY(s.rAdapted);
                QVERIFY(s.rAdapted->rx >= 0.25 && std::isfinite(s.rAdapted->rx));
                ++adapted;
            }
        QVERIFY(adapted > 0);
        Project defaults = *project;
        defaults.filter.adaptiveR.enabled = true;
        const double meanDefault = analyze(*plain->data, defaults).run(Estimator::EkfClean).stats.mean;
        qInfo("demo EKF clean mean: %.3f m with the segments' r (from the truth), %.3f m with adaptive R "
              "(window 12), %.3f m (window 30)",
            plain->result.run(Estimator::EkfClean).stats.mean,
            run->result.run(Estimator::EkfClean).stats.mean, meanDefault);
        // A window the filter cannot use is refused, naming the key.
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray text = file.readAll();
        file.close();
        text.replace("\"window\": 12", "\"window\": 2");
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text);
        file.close();
        const auto bad = loadProject(path);
        QVERIFY(!bad);
        QVERIFY2(bad.error().message.contains(QStringLiteral("adaptive_r")), qPrintable(bad.error().message));
    }
};

QTEST_GUILESS_MAIN(TestAdaptiveR)
#include "tst_adaptiver.moc"
