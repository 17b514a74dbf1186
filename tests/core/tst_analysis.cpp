// analyze(): the per-segment truth kinematics against closed forms, and the runs it makes — the
// paper's EKF raw / EKF clean never gate, and enabling gating adds a third, NIS-gated run on the raw
// data without changing the paper's numbers.

#include "analysis/analysis.h"
#include "analysis/analysisrun.h"
#include "analysis/plausibility.h"
#include "project/project.h"
#include "testfiles.h"

#include <QtTest>

#include <numbers>

#include <cmath>

using namespace skytrace;

namespace {

const QString kDemoProject = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

// Truth along x at 10 Hz with x(t) = v0 t + a t²/2, no RF estimates.
PreparedData constantAccelerationTruth(double v0, double a, double duration)
{
    PreparedData data;
    for (int i = 0; i * 0.1 <= duration + 1e-9; ++i) {
        const double t = i * 0.1;
        data.truthT.push_back(t);
        data.truthX.push_back(v0 * t + 0.5 * a * t * t);
        data.truthY.push_back(0.0);
        data.truthAlt.push_back(0.0);
    }
    return data;
}

AnalysisRun demoRun(bool gating, bool imm = false)
{
    Expected<Project> project = loadProject(kDemoProject);
    if (!project)
        qFatal("%s", qPrintable(project.error().toString()));
    project->filter.gating.enabled = gating;
    project->filter.imm.enabled = imm;
    Expected<AnalysisRun> run = runAnalysis(*project);
    if (!run)
        qFatal("%s", qPrintable(run.error().toString()));
    return std::move(*run);
}

// A straight 60 s flight east along 35.77°N at 10 m/s (truth 10 Hz) and its RF estimates at 1 Hz,
// 0.0001° (11.1 m) north of it, with the estimate's lat/lon made by `fault` (as read, if none).
Track flightTruth()
{
    Track t;
    t.sourcePath = QStringLiteral("/data/gps.csv");
    for (int i = 0; i <= 600; ++i)
        t.fixes.push_back({ secondsToNs(1.7e9 + i * 0.1), 35.77, -78.66 + i * 0.1 * 10.0 / 90000.0 });
    return t;
}
template<typename Fault>
Track flightEstimates(Fault fault)
{
    Track t;
    t.sourcePath = QStringLiteral("/data/rf.csv");
    for (int i = 1; i < 60; ++i) {
        GeoFix f { secondsToNs(1.7e9 + i + 0.05), 35.7701, -78.66 + (i + 0.05) * 10.0 / 90000.0 };
        fault(f);
        t.fixes.push_back(f);
    }
    return t;
}
Experiment flight(Track estimates)
{
    Experiment e;
    e.truth = flightTruth();
    e.estimates = std::move(estimates);
    return e;
}
Project flightProject()
{
    Project p;
    p.filePath = QStringLiteral("/data/p.skytrace.json");
    p.truth.path = QStringLiteral("/data/gps.csv");
    p.estimates.path = QStringLiteral("/data/rf.csv");
    return p;
}

} // namespace

class TestAnalysis : public QObject
{
    Q_OBJECT

private slots:
    void truthKinematicsOfConstantAcceleration();
    void gatingOffMakesNoGatedRun();
    void gatingAddsARunAndKeepsThePapersRuns();
    void immRunsOverTheWholeFlight();
    void gatedRunIsNoWorseThanRawAtItsWorst();
    void sensorsAcrossTheAntimeridianCentreTheFrame();
    void implausibleSensorsAreDropped();
    void inlineSensorAtNullIslandIsDroppedByLoadExperiment();
    void farEstimatesAreRefusedWithTheirLikelyCause_data();
    void farEstimatesAreRefusedWithTheirLikelyCause();
    void estimatesThatAreTheTruthAreRefused();
};

// Case 1 of issue #29: the sensors' mean longitude across ±180° is 180°, not 0° on the far side of
// the Earth; the flight's errors are the meridian arc of 0.0001° (WGS84 M Δφ) there as anywhere.
void TestAnalysis::sensorsAcrossTheAntimeridianCentreTheFrame()
{
    const auto shifted = [](Track t) {
        for (GeoFix &f : t.fixes)
            f.lon = std::remainder(f.lon + 78.66 + 179.997, 360.0);
        return t;
    };
    Experiment e = flight(shifted(flightEstimates([](GeoFix &) {})));
    e.truth = shifted(e.truth);
    e.sensors = { { QStringLiteral("A"), 35.769, 179.999 }, { QStringLiteral("B"), 35.771, -179.999 } };
    const Expected<PreparedData> data = prepareData(e, flightProject());
    QVERIFY2(data, qPrintable(data ? QString() : data.error().toString()));
    QVERIFY2(std::abs(std::remainder(data->frame->origin().lon - 180.0, 360.0)) < 1e-9,
        qPrintable(QString::number(data->frame->origin().lon, 'f', 9)));
    QCOMPARE(data->alignment.pairs.size(), std::size_t(59));
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
    const double s = std::sin(35.77005 * std::numbers::pi / 180.0);
    const double arc = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5) * 0.0001 * std::numbers::pi / 180.0;
    for (const PairedPoint &p : data->alignment.pairs)
        QVERIFY2(std::abs((p.estimate - p.truth).norm() - arc) < 0.01,
            qPrintable(QStringLiteral("%1 m, not %2 m").arg((p.estimate - p.truth).norm()).arg(arc)));
}

// Case 2: sensors at 0, 0 or more than 100 km from the truth's extent are dropped with one warning;
// the limit is checked against an independent distance (along the meridian, R Δφ on the sphere).
void TestAnalysis::implausibleSensorsAreDropped()
{
    const Track truth = flightTruth();
    const double degreesPerKm = 1.0 / (6371.0088 * std::numbers::pi / 180.0);
    std::vector<Sensor> sensors = { { QStringLiteral("A"), 35.769, -78.661 },
        { QStringLiteral("north 99 km"), 35.77 + 99.0 * degreesPerKm, -78.657 },
        { QStringLiteral("north 101 km"), 35.77 + 101.0 * degreesPerKm, -78.657 },
        { QStringLiteral("Z"), 0.0, 0.0 }, { QStringLiteral("Paris"), 48.85, 2.35 } };
    ReadReport report;
    QCOMPARE(dropImplausibleSensors(sensors, truth, QStringLiteral("/data/sensors.csv"), report), 3);
    QCOMPARE(sensors.size(), std::size_t(2));
    QCOMPARE(sensors[0].name, QStringLiteral("A"));
    QCOMPARE(sensors[1].name, QStringLiteral("north 99 km"));
    QCOMPARE(report.warnings.size(), 1);
    const QString &w = report.warnings.front();
    QVERIFY2(
        w.startsWith(QStringLiteral("/data/sensors.csv: 3 sensors dropped: \"north 101 km\" 101.0 km from "
                                    "the flight, \"Z\" at 0, 0 (no fix), \"Paris\" ")),
        qPrintable(w));
    // Nothing to drop: no warning.
    ReadReport quiet;
    QCOMPARE(dropImplausibleSensors(sensors, truth, QStringLiteral("/data/sensors.csv"), quiet), 0);
    QVERIFY(quiet.warnings.isEmpty());
    QCOMPARE(sensors.size(), std::size_t(2));
    QCOMPARE(sensors[0].name, QStringLiteral("A")); // kept as they were
    QCOMPARE(sensors[1].name, QStringLiteral("north 99 km"));
    // Across ±180° the extent is measured the short way round.
    Track across = truth;
    for (GeoFix &f : across.fixes)
        f.lon = std::remainder(f.lon + 78.66 + 179.999, 360.0);
    std::vector<Sensor> near
        = { { QStringLiteral("E"), 35.77, -179.99 }, { QStringLiteral("W"), 35.77, 179.99 } };
    QCOMPARE(dropImplausibleSensors(near, across, QStringLiteral("s.csv"), quiet), 0);
}

// Inline sensors are dropped alike, the warning naming the project file (in the sensors' report).
void TestAnalysis::inlineSensorAtNullIslandIsDroppedByLoadExperiment()
{
    QTemporaryDir dir;
    QByteArray csv = "time,lat,lon\n";
    for (const GeoFix &f : flightTruth().fixes)
        csv += QByteArray::number(double(f.t) / 1e9, 'f', 3) + ",35.77," + QByteArray::number(f.lon, 'f', 9)
            + '\n';
    Project project = flightProject();
    project.filePath = dir.filePath(QStringLiteral("p.skytrace.json"));
    project.truth.path = test::writeTestFile(dir, QStringLiteral("gps.csv"), csv);
    project.truth.timeFormat = QStringLiteral("epoch_s");
    project.estimates.path.clear();
    project.sensorsInline = true;
    project.inlineSensors = { { QStringLiteral("A"), 35.769, -78.661 }, { QStringLiteral("Z"), 0.0, 0.0 } };
    const Expected<Experiment> e = loadExperiment(project);
    QVERIFY2(e, qPrintable(e ? QString() : e.error().toString()));
    QCOMPARE(e->sensors.size(), std::size_t(1));
    QCOMPARE(e->sensorsReport.warnings,
        QStringList { project.filePath + QStringLiteral(": sensor \"Z\" at 0, 0 (no fix): dropped") });
    QCOMPARE(project.inlineSensors.size(), std::size_t(2)); // the project keeps what the user wrote
}

// Case 4: estimates thousands of km from the truth are refused, naming the estimates file, the median
// distance and the hypothesis that brings them back.
void TestAnalysis::farEstimatesAreRefusedWithTheirLikelyCause_data()
{
    QTest::addColumn<int>("fault");
    QTest::addColumn<double>("offsetS"); // added to every estimate's time
    QTest::addColumn<QString>("problem");
    QTest::newRow("swapped") << 0 << 0.0
                             << QStringLiteral("lat and lon look swapped (swapped back, they are 11.1 m");
    QTest::newRow("lon negated") << 1 << 0.0 << QStringLiteral("the longitude's sign looks wrong");
    QTest::newRow("lat negated") << 2 << 0.0 << QStringLiteral("the latitude's sign looks wrong");
    QTest::newRow("lat in both") << 3 << 0.0 << QStringLiteral("lat equals lon in every row");
    QTest::newRow("near 0, 0") << 4 << 0.0 << QStringLiteral("near 0°, 0°: degrees read as metres");
    QTest::newRow("elsewhere") << 5 << 0.0 << QStringLiteral("check the columns or the CRS");
    QTest::newRow("swapped, a day later")
        << 0 << 86400.0 << QStringLiteral("(median positions) and pair with none of it in time");
    QTest::newRow("10.5 km north") << 6 << 0.0
                                   << QStringLiteral("a median 10.5 km from the truth at the same times");
}
void TestAnalysis::farEstimatesAreRefusedWithTheirLikelyCause()
{
    QFETCH(int, fault);
    QFETCH(double, offsetS);
    QFETCH(QString, problem);
    const Experiment e = flight(flightEstimates([&](GeoFix &f) {
        f.t += secondsToNs(offsetS);
        switch (fault) {
        case 0:
            std::swap(f.lat, f.lon);
            break;
        case 1:
            f.lon = -f.lon;
            break;
        case 2:
            f.lat = -f.lat;
            break;
        case 3:
            f.lon = f.lat;
            break;
        case 4: // EPSG:3857 metres that were degrees, back in degrees
            f.lat = f.lat / 6378137.0 * 180.0 / std::numbers::pi;
            f.lon = f.lon / 6378137.0 * 180.0 / std::numbers::pi;
            break;
        case 5:
            f.lat = -33.9;
            f.lon = 151.2;
            break;
        case 6:
            f.lat += 10.5 / 6371.0088 * 180.0 / std::numbers::pi;
            break;
        }
    }));
    const Expected<PreparedData> data = prepareData(e, flightProject());
    QVERIFY(!data);
    QCOMPARE(data.error().file, QStringLiteral("/data/rf.csv"));
    QVERIFY2(data.error().message.contains(problem), qPrintable(data.error().message));
    QVERIFY2(data.error().message.contains(QStringLiteral("not estimates of this flight")),
        qPrintable(data.error().message));

    // 9.5 km north is an RF system on a bad day, not another place.
    const Experiment near
        = flight(flightEstimates([](GeoFix &f) { f.lat += 9.5 / 6371.0088 * 180.0 / std::numbers::pi; }));
    QVERIFY(prepareData(near, flightProject()));
}

// Case 5: the truth as the estimates: the same file (by name or link) is refused before reading, a
// copy when ≥ 90 % of the pairs are within 5 cm; a GPS track 0.5 m off gets only a warning.
void TestAnalysis::estimatesThatAreTheTruthAreRefused()
{
    QTemporaryDir dir;
    const QString truth = test::writeTestFile(dir, QStringLiteral("gps.csv"), "time,lat,lon\n");
    QVERIFY(isSameFile(truth, truth));
    QVERIFY(isSameFile(truth, dir.filePath(QStringLiteral("./gps.csv"))));
    QVERIFY(QFile::link(truth, dir.filePath(QStringLiteral("link.csv"))));
    QVERIFY(isSameFile(truth, dir.filePath(QStringLiteral("link.csv"))));
    const QString copy = test::writeTestFile(dir, QStringLiteral("copy.csv"), "time,lat,lon\n");
    QVERIFY(!isSameFile(truth, copy));
    QVERIFY(!isSameFile(truth, QString()) && !isSameFile(truth, dir.filePath(QStringLiteral("missing.csv"))));
    QVERIFY(estimatesAreTruthFileProblem(truth, dir.filePath(QStringLiteral("link.csv"))));
    QVERIFY(!estimatesAreTruthFileProblem(truth, copy));

    // A copy of the truth's fixes: every error 0.
    Experiment e = flight(Track {});
    e.estimates = e.truth;
    e.estimates.sourcePath = QStringLiteral("/data/rf.csv");
    const Expected<PreparedData> copied = prepareData(e, flightProject());
    QVERIFY(!copied);
    QCOMPARE(copied.error().file, QStringLiteral("/data/rf.csv"));
    QVERIFY2(
        copied.error().message.startsWith(QStringLiteral("the estimates coincide with the truth (601 of 601 "
                                                         "paired points within 5 cm, median error 0.000 m)")),
        qPrintable(copied.error().message));
    QVERIFY(gpsLikeEstimatesWarning(e.estimates));

    // Another receiver's track, 0.5 m north: accepted (looksLikeGpsTrack warns when it is read).
    for (GeoFix &f : e.estimates.fixes)
        f.lat += 0.5 / 111'000.0;
    QVERIFY(prepareData(e, flightProject()));
    const std::optional<QString> warning = gpsLikeEstimatesWarning(e.estimates);
    QVERIFY(warning
        && warning->startsWith(QStringLiteral("/data/rf.csv: the estimates look like a GPS track (10 Hz")));
    // The 1 Hz RF estimates are not GPS-like.
    QVERIFY(!gpsLikeEstimatesWarning(flightEstimates([](GeoFix &) {})));
}

// The NIS-gated run restarted at the point that failed the gate, which could be a glitch itself: on
// the demo its max error was 222.6 m against the ungated raw run's 195.3 m. Restarting at the median
// of the refused points, it must not be worse than the raw run at its worst.
void TestAnalysis::gatedRunIsNoWorseThanRawAtItsWorst()
{
    const AnalysisRun run = demoRun(true);
    const AnalysisResult &r = run.result;
    qInfo("demo max error: EKF raw %.1f m, EKF gated %.1f m (mean %.2f / %.2f m)",
        r.run(Estimator::EkfRaw).stats.max, r.run(Estimator::EkfGated).stats.max,
        r.run(Estimator::EkfRaw).stats.mean, r.run(Estimator::EkfGated).stats.mean);
    QCOMPARE(r.run(Estimator::EkfGated).stats.n, r.run(Estimator::EkfRaw).stats.n);
    QVERIFY(r.run(Estimator::EkfGated).stats.max <= r.run(Estimator::EkfRaw).stats.max);
}

void TestAnalysis::truthKinematicsOfConstantAcceleration()
{
    // Finite differences of a quadratic are exact at the midpoints: speed v0 + a τ at τ = t + 0.05,
    // and the differences of consecutive speeds give exactly a.
    const double v0 = 2.0, a = 0.5;
    const PreparedData data = constantAccelerationTruth(v0, a, 20.0);
    Project project;
    Segment s;
    s.name = QStringLiteral("S1");
    s.startS = 4.0;
    s.endS = 14.0;
    s.model = MotionModel::CA;
    project.segments.push_back(s);
    const AnalysisResult r = analyze(data, project);
    QCOMPARE(r.segments.size(), std::size_t(1));
    const SegmentResult &sr = r.segments.front();
    // Samples 4.0 … 14.0 s: 100 intervals, midpoints τ = 4.05 … 13.95, speeds v0 + a τ.
    double sum = 0, sumSq = 0;
    const int n = 100;
    for (int i = 0; i < n; ++i) {
        const double v = v0 + a * (4.05 + 0.1 * i);
        sum += v;
        sumSq += v * v;
    }
    const double mean = sum / n;
    const double std = std::sqrt((sumSq - n * mean * mean) / (n - 1));
    QVERIFY(std::abs(sr.meanSpeed - mean) < 1e-9);
    QVERIFY(std::abs(sr.stdSpeed - std) < 1e-9);
    QVERIFY(std::abs(sr.meanAccel - a) < 1e-9);
    QVERIFY(sr.stdAccel < 1e-9);
    // No RF point inside: nothing filtered, a warning, no NaN statistics count.
    QCOMPARE(sr.n, 0);
    QVERIFY(!sr.warning.isEmpty());
}

void TestAnalysis::gatingOffMakesNoGatedRun()
{
    const AnalysisRun run = demoRun(false);
    const AnalysisResult &r = run.result;
    QCOMPARE(r.gatedCount, 0);
    QCOMPARE(r.run(Estimator::EkfGated).stats.n, 0);
    QVERIFY(r.run(Estimator::EkfGated).cdf.x.empty());
    for (const PointResult &p : r.points) {
        QVERIFY(!p.output(Estimator::EkfGated));
        QVERIFY(!p.gated);
    }
}

void TestAnalysis::gatingAddsARunAndKeepsThePapersRuns()
{
    const AnalysisRun off = demoRun(false);
    const AnalysisRun on = demoRun(true);
    const AnalysisResult &a = off.result;
    const AnalysisResult &b = on.result;
    QCOMPARE(b.points.size(), a.points.size());
    // The paper's runs are the same numbers with and without the gated run.
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        QCOMPARE(bool(b.points[i].output(Estimator::EkfRaw)), bool(a.points[i].output(Estimator::EkfRaw)));
        if (a.points[i].output(Estimator::EkfRaw)) {
            QCOMPARE(*b.points[i].output(Estimator::EkfRaw), *a.points[i].output(Estimator::EkfRaw));
            QCOMPARE(b.points[i].nisRaw, a.points[i].nisRaw);
        }
        if (a.points[i].output(Estimator::EkfClean))
            QCOMPARE(*b.points[i].output(Estimator::EkfClean), *a.points[i].output(Estimator::EkfClean));
    }
    QCOMPARE(b.run(Estimator::EkfRaw).stats.mean, a.run(Estimator::EkfRaw).stats.mean);
    QCOMPARE(b.run(Estimator::EkfClean).stats.mean, a.run(Estimator::EkfClean).stats.mean);

    // The gated run covers exactly the points the raw run covers.
    int filtered = 0, gated = 0, glitchesGated = 0, glitches = 0;
    for (const PointResult &p : b.points) {
        QCOMPARE(bool(p.output(Estimator::EkfGated)), bool(p.output(Estimator::EkfRaw)));
        filtered += p.output(Estimator::EkfGated) ? 1 : 0;
        gated += p.gated ? 1 : 0;
        if (p.output(Estimator::EkfGated) && !p.clean) {
            ++glitches;
            glitchesGated += p.gated ? 1 : 0;
        }
    }
    QCOMPARE(b.gatedCount, gated);
    QCOMPARE(b.run(Estimator::EkfGated).stats.n, filtered);
    QCOMPARE(int(b.run(Estimator::EkfGated).cdf.x.size()), filtered);
    QVERIFY(glitches > 10);
    // The demo's glitches are 60–200 m away: the gate finds most of them and the gated EKF beats the
    // ungated one on the raw data (it does not know the truth; the clean run does).
    QVERIFY2(glitchesGated * 10 >= glitches * 7,
        qPrintable(QStringLiteral("%1 of %2").arg(glitchesGated).arg(glitches)));
    QVERIFY2(b.run(Estimator::EkfGated).stats.mean < b.run(Estimator::EkfRaw).stats.mean,
        qPrintable(QStringLiteral("gated %1 raw %2")
                       .arg(b.run(Estimator::EkfGated).stats.mean)
                       .arg(b.run(Estimator::EkfRaw).stats.mean)));
    // Per segment, the gated statistics cover the segment's filtered points.
    for (const SegmentResult &s : b.segments)
        if (s.filtered())
            QCOMPARE(s.statistics(Estimator::EkfGated).n, s.n);
}

void TestAnalysis::immRunsOverTheWholeFlight()
{
    const AnalysisRun off = demoRun(false);
    const AnalysisRun on = demoRun(false, true);
    const AnalysisResult &a = off.result;
    const AnalysisResult &b = on.result;
    QCOMPARE(a.run(Estimator::ImmClean).stats.n, 0);
    for (const PointResult &p : a.points)
        QVERIFY(!p.output(Estimator::ImmRaw) && !p.output(Estimator::ImmClean)
            && std::isnan(p.immProbability[0]));
    // The segmented runs do not change.
    QCOMPARE(b.run(Estimator::EkfClean).stats.mean, a.run(Estimator::EkfClean).stats.mean);
    QCOMPARE(b.run(Estimator::EkfRaw).stats.mean, a.run(Estimator::EkfRaw).stats.mean);

    // Every paired point in the raw IMM run (no segmentation), every clean one in the clean run.
    QCOMPARE(b.run(Estimator::ImmRaw).stats.n, b.paired);
    QCOMPARE(b.run(Estimator::ImmClean).stats.n, b.paired - b.cleanedAway);
    QCOMPARE(int(b.run(Estimator::ImmClean).cdf.x.size()), b.run(Estimator::ImmClean).stats.n);
    // r from the whole flight's clean errors, as a segment's default: mean of e² per axis.
    double sx = 0, sy = 0;
    int n = 0;
    for (const PointResult &p : b.points)
        if (p.clean) {
            sx += (p.rf.x() - p.truth.x()) * (p.rf.x() - p.truth.x());
            sy += (p.rf.y() - p.truth.y()) * (p.rf.y() - p.truth.y());
            ++n;
        }
    QVERIFY(std::abs(b.immR.rx - sx / n) < 1e-9 * sx / n);
    QVERIFY(std::abs(b.immR.ry - sy / n) < 1e-9 * sy / n);

    // Mode probabilities sum to one; on the demo's turns (the CT segments) P(CT) is higher on average
    // than on its straight legs (CV segments).
    double ctOnTurns = 0, ctOnLegs = 0;
    int turns = 0, legs = 0;
    for (const PointResult &p : b.points) {
        if (!p.clean) {
            QVERIFY(std::isnan(p.immProbability[0]));
            continue;
        }
        QVERIFY(std::abs(p.immProbability[0] + p.immProbability[1] + p.immProbability[2] - 1.0) < 1e-9);
        if (p.segment < 0)
            continue;
        const SegmentModel model = b.segments[std::size_t(p.segment)].model;
        if (model == MotionModel::CT) {
            ctOnTurns += p.immProbability[2];
            ++turns;
        } else if (model == MotionModel::CV) {
            ctOnLegs += p.immProbability[2];
            ++legs;
        }
    }
    QVERIFY(turns > 10 && legs > 10);
    QVERIFY2(ctOnTurns / turns > ctOnLegs / legs,
        qPrintable(QStringLiteral("P(CT) turns %1 legs %2").arg(ctOnTurns / turns).arg(ctOnLegs / legs)));
    // Smoothing through a motion model beats the raw RF positions on the clean data.
    QVERIFY2(b.run(Estimator::ImmClean).stats.mean < b.rfClean.mean,
        qPrintable(
            QStringLiteral("IMM %1 RF %2").arg(b.run(Estimator::ImmClean).stats.mean).arg(b.rfClean.mean)));
}

QTEST_GUILESS_MAIN(TestAnalysis)
#include "tst_analysis.moc"
