// Simulated RF estimates for a real flight (sim::simulateRfForTruth) on the shared DJI Air 2S log:
// the square layout, noise-free detections that multilaterate back onto the flight (the estimates
// come from solved TDoA, not from noise added to positions), reproducibility, and the written files
// and project analysed by the normal pipeline giving the simulator's own errors.

#include "analysis/analysisrun.h"
#include "geo/localframe.h"
#include "io/trackreader.h"
#include "sim/truthrfsimulation.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;

namespace {

QString flightCsv() { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv"); }

Track readFlight()
{
    auto track = readTrack(flightCsv(), InputRole::Truth);
    if (!track)
        qFatal("cannot read the test flight: %s", qPrintable(track.error().toString()));
    return *track;
}

// Truth position at t (seconds from the first fix) by linear interpolation, in `frame`.
Eigen::Vector2d truthAt(const Track &truth, const LocalFrame &frame, TimeNs t)
{
    const auto hi = std::lower_bound(
        truth.fixes.begin(), truth.fixes.end(), t, [](const GeoFix &f, TimeNs value) { return f.t < value; });
    if (hi == truth.fixes.begin())
        return frame.toLocal(hi->lat, hi->lon);
    const auto lo = hi - 1;
    const double f = double(t - lo->t) / double(hi->t - lo->t);
    return (1.0 - f) * frame.toLocal(lo->lat, lo->lon) + f * frame.toLocal(hi->lat, hi->lon);
}

} // namespace

class TestTruthRfSimulation : public QObject
{
    Q_OBJECT

private slots:
    void squareLayoutIsCentredOnTheFlight()
    {
        const Track truth = readFlight();
        auto sensors = sim::sensorLayout(QStringLiteral("square:300"), truth);
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(int(sensors->size()), 4);
        double lat = 0, lon = 0;
        for (const GeoFix &f : truth.fixes) {
            lat += f.lat;
            lon += f.lon;
        }
        lat /= double(truth.fixes.size());
        lon /= double(truth.fixes.size());
        auto frame = LocalFrame::create(FrameSpec {}, lat, lon);
        QVERIFY(frame);
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        std::vector<Eigen::Vector2d> corners;
        for (const Sensor &s : *sensors) {
            corners.push_back(frame->toLocal(s.lat, s.lon));
            centre += corners.back() / 4.0;
            QVERIFY(std::isfinite(s.alt));
        }
        QVERIFY2(centre.norm() < 0.01, qPrintable(QString::number(centre.norm())));
        for (int i = 0; i < 4; ++i)
            QVERIFY(std::abs((corners[size_t(i)] - corners[size_t((i + 1) % 4)]).norm() - 300.0) < 0.05);
        QVERIFY(!sim::sensorLayout(QStringLiteral("circle:300"), truth));
        QVERIFY(!sim::sensorLayout(QStringLiteral("square:abc"), truth));
    }

    void noiseFreeDetectionsLandOnTheFlight()
    {
        const Track truth = readFlight();
        sim::TruthRfSettings settings;
        settings.timingSigmaNs = 0.0;
        settings.glitchRate = 0.0;
        settings.multipathRate = 0.0;
        const auto sensors = sim::squareLayout(truth, 300.0);
        auto result = sim::simulateRfForTruth(truth, sensors, settings);
        QVERIFY2(result, qPrintable(result ? QString() : result.error().toString()));
        const double duration = nsToSeconds(truth.fixes.back().t - truth.fixes.front().t);
        QVERIFY(result->estimates.size() > size_t(0.9 * duration));
        // An independent check: the estimate, back in WGS84, against the log interpolated here.
        double lat = 0, lon = 0;
        for (const Sensor &s : sensors) {
            lat += s.lat / 4.0;
            lon += s.lon / 4.0;
        }
        auto frame = LocalFrame::create(FrameSpec {}, lat, lon);
        double worst = 0.0;
        for (const sim::SimulatedEstimate &e : result->estimates) {
            const Eigen::Vector2d p = frame->toLocal(e.fix.lat, e.fix.lon);
            worst = std::max(worst, (p - truthAt(truth, *frame, e.fix.t)).norm());
            QVERIFY(e.fix.t >= truth.fixes.front().t && e.fix.t <= truth.fixes.back().t);
        }
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
    }

    void noisyDetectionsBehaveLikeAnRfNetwork()
    {
        const Track truth = readFlight();
        sim::TruthRfSettings settings;
        settings.seed = 7;
        const auto sensors = sim::squareLayout(truth, 300.0);
        auto a = sim::simulateRfForTruth(truth, sensors, settings);
        auto b = sim::simulateRfForTruth(truth, sensors, settings);
        QVERIFY(a && b);
        QCOMPARE(a->estimates.size(), b->estimates.size());
        int glitches = 0, far = 0;
        double cleanSum = 0;
        int clean = 0;
        for (size_t i = 0; i < a->estimates.size(); ++i) {
            QCOMPARE(a->estimates[i].fix.lat, b->estimates[i].fix.lat);
            glitches += a->estimates[i].glitch ? 1 : 0;
            if (a->estimates[i].errorM > 60.0)
                ++far;
            else if (!a->estimates[i].glitch) {
                cleanSum += a->estimates[i].errorM;
                ++clean;
            }
        }
        const double share = double(glitches) / double(a->estimates.size());
        QVERIFY2(share > 0.06 && share < 0.14, qPrintable(QString::number(share)));
        QVERIFY(far > 0);
        const double mean = cleanSum / clean;
        QVERIFY2(mean > 0.5 && mean < 25.0, qPrintable(QString::number(mean)));
        settings.seed = 8;
        auto c = sim::simulateRfForTruth(truth, sensors, settings);
        QVERIFY(c
            && (c->estimates.size() != a->estimates.size()
                || c->estimates.front().fix.lat != a->estimates.front().fix.lat));
        QVERIFY(!sim::simulateRfForTruth(truth, { sensors[0], sensors[1] }, settings));
    }

    void writtenFilesAnalyseToTheSimulatorsErrors()
    {
        const Track truth = readFlight();
        sim::TruthRfSettings settings;
        settings.seed = 3;
        auto result = sim::simulateRfForTruth(truth, sim::squareLayout(truth, 300.0), settings);
        QVERIFY(result);
        QTemporaryDir dir;
        const auto files = sim::rfSimulationFiles(dir.path(), QStringLiteral("air2s"), true);
        QVERIFY(sim::writeRfSimulation(*result, files));
        // A second simulation never overwrites the first one's files.
        const auto again = sim::rfSimulationFiles(dir.path(), QStringLiteral("air2s"), true);
        QVERIFY(again.estimates != files.estimates
            && again.estimates.endsWith(QStringLiteral("air2s-2-rf-estimates.csv")));
        InputSpec truthSpec;
        truthSpec.path = flightCsv();
        const Project project = sim::projectForRfSimulation(truthSpec, truth, files);
        const QString projectPath = dir.filePath(QStringLiteral("air2s.skytrace.json"));
        QVERIFY(saveProject(project, projectPath));
        auto loaded = loadProject(projectPath);
        QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
        QCOMPARE(loaded->estimates.path, files.estimates);
        QCOMPARE(int(loaded->segments.size()), 1);
        auto run = runAnalysis(*loaded);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        QCOMPARE(run->result.estimates, int(result->estimates.size()));
        QVERIFY(run->result.paired >= int(0.98 * double(result->estimates.size())));
        std::vector<double> simErrors;
        for (const auto &e : result->estimates)
            if (e.errorM <= 60.0)
                simErrors.push_back(e.errorM);
        double simMean = 0;
        for (double e : simErrors)
            simMean += e / double(simErrors.size());
        QVERIFY2(std::abs(run->result.rfClean.mean - simMean) < 0.05 * simMean,
            qPrintable(QStringLiteral("%1 vs %2").arg(run->result.rfClean.mean).arg(simMean)));
        QVERIFY(run->result.segments.front().filtered());
    }
};

QTEST_GUILESS_MAIN(TestTruthRfSimulation)
#include "tst_truthrfsimulation.moc"
