// analyze(): the per-segment truth kinematics against closed forms, and the runs it makes — the
// paper's EKF raw / EKF clean never gate, and enabling gating adds a third, NIS-gated run on the raw
// data without changing the paper's numbers.

#include "analysis/analysis.h"
#include "analysis/analysisrun.h"
#include "project/project.h"

#include <QtTest>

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
};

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
