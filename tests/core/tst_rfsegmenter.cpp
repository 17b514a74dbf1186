// Automatic segmentation from the RF estimates alone (analysis/rfsegmenter): on 50 simulated flights
// with known CV/CA/CT/hover legs and the demo's RF system (1 Hz, 10 % glitches from another emitter,
// multipath), the outlier screen finds the glitches, R comes out near the simulated noise, and the
// segmentation agrees with the truth's legs and with the truth-based segmentation (autoSegment) to
// the levels docs/autosegmentation.md §6 reports; the project's "source": "rf" is what runAnalysis
// uses; the agreement measure itself is checked on hand-made cases.

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/prepareddata.h"
#include "analysis/rfsegmenter.h"
#include "project/project.h"
#include "sim/experimentsimulator.h"
#include "sim/randomflight.h"
#include "sim/trajectory.h"

#include <QFile>
#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

struct RfFlight
{
    std::vector<double> t, x, y; // truth (10 Hz), for the truth-based reference
    std::vector<Measurement> estimates;
    std::vector<char> glitch; // per estimate, as simulated
    std::vector<Eigen::Vector2d> error; // per estimate: estimate − where the UAV was
    sim::Trajectory trajectory { Eigen::Vector2d::Zero(), 0.0, 0.0, {} };
};

RfFlight simulateRf(quint64 seed, double durationS)
{
    sim::Scenario scenario = sim::randomFlightScenario(seed, durationS);
    scenario.rf = sim::RfOptions {}; // the demo's RF system: 1 Hz, 10 % glitches, multipath
    auto result = sim::ExperimentSimulator::run(scenario);
    if (!result)
        qFatal("%s", qPrintable(result.error().toString()));
    RfFlight f;
    const TimeNs t0 = result->truth.fixes.front().t;
    for (const sim::SimulatedEstimate &e : result->estimates) {
        f.estimates.push_back({ nsToSeconds(e.fix.t - t0), e.local });
        f.glitch.push_back(e.glitch ? 1 : 0);
        f.error.push_back(e.local - e.truthLocal);
    }
    // The truth in the simulation frame: the estimates' truthLocal are on it; the 10 Hz log is
    // rebuilt from the trajectory (the truth-based reference only needs its shape).
    f.trajectory = sim::Trajectory(Eigen::Vector2d::Zero(), 0.0, scenario.startHeadingDeg, scenario.legs);
    for (double t = 0.0; t <= f.trajectory.duration(); t += 0.1) {
        const Eigen::Vector2d p = f.trajectory.stateAt(t).position;
        f.t.push_back(t);
        f.x.push_back(p.x());
        f.y.push_back(p.y());
    }
    return f;
}

std::vector<Segment> legsAsSegments(const sim::Trajectory &trajectory)
{
    std::vector<Segment> out;
    for (int i = 0; i < trajectory.legCount(); ++i) {
        Segment s;
        s.startS = trajectory.legStart(i);
        s.endS = i + 1 < trajectory.legCount() ? trajectory.legStart(i + 1) - 0.001 : trajectory.duration();
        const auto model = parseSegmentModel(sim::legModelName(trajectory.leg(i)));
        s.model = model.value_or(SegmentModel::Excluded);
        out.push_back(s);
    }
    return out;
}

Segment segment(double start, double end, SegmentModel model)
{
    Segment s;
    s.startS = start;
    s.endS = end;
    s.model = model;
    return s;
}

} // namespace

class TestRfSegmenter : public QObject
{
    Q_OBJECT

private slots:
    void agreementMeasureOnHandMadeCases()
    {
        const std::vector<Segment> a { segment(0, 9.999, MotionModel::CV), segment(10, 20, MotionModel::CT) };
        const std::vector<Segment> b { segment(0, 11.999, MotionModel::CV),
            segment(12, 20, MotionModel::CT) };
        const SegmentationAgreement within = compareSegmentations(a, b, 3.0);
        QCOMPARE(within.boundaryRecall, 1.0);
        QCOMPARE(within.boundaryPrecision, 1.0);
        // 10.0 … 11.9 differ: 20 of 201 samples.
        QVERIFY2(std::abs(within.labelAgreement - 181.0 / 201.0) < 1e-9,
            qPrintable(QString::number(within.labelAgreement)));
        const SegmentationAgreement tight = compareSegmentations(a, b, 1.0);
        QCOMPARE(tight.boundaryRecall, 0.0);
        const std::vector<Segment> c { segment(0, 4.999, MotionModel::CV), segment(5, 9.999, MotionModel::CV),
            segment(10, 20, MotionModel::CT) };
        const SegmentationAgreement extra = compareSegmentations(a, c, 1.0);
        QCOMPARE(extra.boundaryRecall, 1.0);
        QCOMPARE(extra.boundaryPrecision, 0.5);
        QCOMPARE(extra.labelAgreement, 1.0);
    }

    void fiftySimulatedFlights()
    {
        int glitches = 0, flagged = 0, flaggedGlitches = 0;
        double legRecall = 0, legPrecision = 0, legLabels = 0, truthRecall = 0, truthLabels = 0;
        double rRatio = 0;
        QMap<QString, double> flownByModel; // seconds flown per true label (for the baseline)
        double flown = 0;
        int flights = 0;
        for (quint64 seed = 1; seed <= 50; ++seed) {
            const RfFlight f = simulateRf(seed, 240.0);
            const RfSegmentation rf = autoSegmentFromRf(f.estimates);
            QVERIFY(!rf.segments.empty());
            Project check;
            check.segments = rf.segments;
            QVERIFY2(!check.validateSegments(), qPrintable(check.validateSegments().value_or(QString())));
            // The segments cover the estimates' time span.
            QCOMPARE(rf.segments.front().startS, f.estimates.front().t);
            for (std::size_t i = 0; i < f.glitch.size(); ++i) {
                glitches += f.glitch[i];
                flagged += rf.outlier[i];
                flaggedGlitches += f.glitch[i] && rf.outlier[i] ? 1 : 0;
            }
            const std::vector<Segment> legs = legsAsSegments(f.trajectory);
            const SegmentationAgreement a = compareSegmentations(legs, rf.segments, 3.0);
            const SegmentationAgreement b
                = compareSegmentations(autoSegment(f.t, f.x, f.y), rf.segments, 3.0);
            legRecall += a.boundaryRecall;
            legPrecision += a.boundaryPrecision;
            legLabels += a.labelAgreement;
            truthRecall += b.boundaryRecall;
            truthLabels += b.labelAgreement;
            for (const Segment &s : legs) {
                flownByModel[segmentModelName(s.model)] += s.endS - s.startS;
                flown += s.endS - s.startS;
            }
            // R against the robust spread (1.4826 MAD per axis) of the simulated errors of the
            // estimates that are not glitches (multipath makes their plain variance heavy-tailed).
            std::vector<double> e;
            for (std::size_t i = 0; i < f.glitch.size(); ++i)
                if (!f.glitch[i]) {
                    e.push_back(std::abs(f.error[i].x()));
                    e.push_back(std::abs(f.error[i].y()));
                }
            std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(e.size() / 2), e.end());
            const double sigma = 1.4826 * e[e.size() / 2];
            rRatio += std::sqrt(0.5 * (rf.r.rx + rf.r.ry)) / sigma;
            ++flights;
        }
        double baseline = 0; // the best constant labelling: everything the most flown model
        for (double seconds : flownByModel)
            baseline = std::max(baseline, seconds / flown);
        const double recall = double(flaggedGlitches) / glitches,
                     precision = double(flaggedGlitches) / flagged;
        const QString summary = QStringLiteral(
            "glitches: %1, screened out %2, recall %3, precision %4; against the legs: boundaries within 3 s "
            "%5 (precision %6), labels %7 (a constant label: %8); against the truth-based segmentation: "
            "boundaries %9, labels %10; R / simulated robust sigma %11")
                                    .arg(glitches)
                                    .arg(flagged)
                                    .arg(recall, 0, 'f', 3)
                                    .arg(precision, 0, 'f', 3)
                                    .arg(legRecall / flights, 0, 'f', 3)
                                    .arg(legPrecision / flights, 0, 'f', 3)
                                    .arg(legLabels / flights, 0, 'f', 3)
                                    .arg(baseline, 0, 'f', 3)
                                    .arg(truthRecall / flights, 0, 'f', 3)
                                    .arg(truthLabels / flights, 0, 'f', 3)
                                    .arg(rRatio / flights, 0, 'f', 2);
        qInfo("%s", qPrintable(summary));
        // The screen finds the glitches and little else.
        QVERIFY2(recall >= 0.9 && precision >= 0.9, qPrintable(summary));
        // σ of R within 25 % of the simulated robust spread.
        QVERIFY2(std::abs(rRatio / flights - 1.0) <= 0.25, qPrintable(summary));
        // The IMM's modes carry information the constant answer does not (docs/autosegmentation.md
        // §6 has the figures and why they are far below the truth-based ones: 1 Hz, metres of noise,
        // legs of 3–20 s).
        QVERIFY2(legLabels / flights >= baseline + 0.08, qPrintable(summary));
        QVERIFY2(legRecall / flights >= 0.3, qPrintable(summary));
    }

    void excludedHoverAndGaps()
    {
        const RfFlight f = simulateRf(11, 180.0);
        // A 30 s hole in the estimates becomes an excluded gap.
        std::vector<Measurement> holed;
        for (const Measurement &m : f.estimates)
            if (m.t < 80.0 || m.t > 110.0)
                holed.push_back(m);
        const RfSegmentation rf = autoSegmentFromRf(holed);
        bool gap = false;
        for (const Segment &s : rf.segments)
            if (s.name.startsWith(QStringLiteral("gap"))) {
                gap = true;
                QCOMPARE(s.model, SegmentModel(SegmentModel::Excluded));
                QVERIFY(s.startS < 81.0 && s.endS > 109.0);
            }
        QVERIFY(gap);
        // The take-off hover (6–10 s at the start) is excluded.
        QCOMPARE(rf.segments.front().model, SegmentModel(SegmentModel::Excluded));
        // Too few estimates: nothing, never a crash.
        QVERIFY(autoSegmentFromRf(std::span<const Measurement>(holed).first(4)).segments.empty());
        QVERIFY(autoSegmentFromRf({}).segments.empty());
    }

    void projectSourceRfIsWhatTheAnalysisUses()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        Project automatic = *project;
        automatic.segments.clear();
        automatic.segmentation.automatic = true;
        automatic.segmentation.source = SegmentationSource::Rf;
        automatic.segmentation.rf.minDurationS = 7.0;
        // The project file keeps the source and its settings.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("rf.skytrace.json"));
        QVERIFY(saveProject(automatic, path));
        auto reloaded = loadProject(path);
        QVERIFY2(reloaded, reloaded ? "" : qPrintable(reloaded.error().toString()));
        QCOMPARE(reloaded->segmentation.source, SegmentationSource::Rf);
        QCOMPARE(reloaded->segmentation.rf.minDurationS, 7.0);
        QCOMPARE(reloaded->segmentation.settings.minDurationS, AutoSegmentSettings {}.minDurationS);
        auto run = runAnalysis(*reloaded);
        QVERIFY(run);
        const RfSegmentation expected
            = autoSegmentFromRf(rfMeasurements(*run->data), reloaded->segmentation.rf);
        QCOMPARE(run->project.segments, expected.segments);
        QCOMPARE(int(run->result.segments.size()), int(expected.segments.size()));
    }

    // The demo (reported in docs/autosegmentation.md §6): the RF-only segmentation against the
    // hand-made one and the truth-based one, and the EKF clean mean error with each.
    void demoAgainstTheHandMadeSegmentation()
    {
        auto manual = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(manual);
        auto run = runAnalysis(*manual);
        QVERIFY(run);
        const RfSegmentation rf = autoSegmentFromRf(rfMeasurements(*run->data));
        const std::vector<Segment> truth = autoSegment(
            run->data->truthT, run->data->truthX, run->data->truthY, manual->segmentation.settings);
        const SegmentationAgreement hand = compareSegmentations(manual->segments, rf.segments, 3.0);
        const SegmentationAgreement truthBased = compareSegmentations(truth, rf.segments, 3.0);
        const SegmentationAgreement truthVsHand = compareSegmentations(manual->segments, truth, 3.0);
        Project withRf = *manual;
        withRf.segments = rf.segments;
        const double meanRf = analyze(*run->data, withRf).run(Estimator::EkfClean).stats.mean;
        const double meanHand = run->result.run(Estimator::EkfClean).stats.mean;
        int outliers = 0;
        for (char o : rf.outlier)
            outliers += o;
        qInfo(
            "demo: %zu RF segments (%d estimates screened out, %d glitches over the threshold); against the "
            "hand-made: boundaries %.2f, labels %.2f; against the truth-based: boundaries %.2f, labels %.2f "
            "(truth-based against hand-made: %.2f, %.2f); EKF clean mean %.3f m (hand-made %.3f m)",
            rf.segments.size(), outliers, run->result.cleanedAway, hand.boundaryRecall, hand.labelAgreement,
            truthBased.boundaryRecall, truthBased.labelAgreement, truthVsHand.boundaryRecall,
            truthVsHand.labelAgreement, meanRf, meanHand);
        QVERIFY(hand.labelAgreement > 0.4);
        QVERIFY(meanRf < 1.5 * meanHand);
    }

    void badSourceIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.skytrace.json"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"skytrace": 1, "truth": {"path": "t.csv"}, "segments": [],
            "segmentation": {"mode": "auto", "source": "radar"}})");
        file.close();
        const auto loaded = loadProject(path);
        QVERIFY(!loaded);
        QVERIFY2(loaded.error().message.contains(QStringLiteral("segmentation.source")),
            qPrintable(loaded.error().message));
    }
};

QTEST_GUILESS_MAIN(TestRfSegmenter)
#include "tst_rfsegmenter.moc"
