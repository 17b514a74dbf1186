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
#include "tracking/immfilter.h"

#include <Eigen/Cholesky>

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

// The 50 simulated flights of fiftySimulatedFlights (seeds 1–50, 240 s), simulated once.
const std::vector<RfFlight> &fiftyFlights()
{
    static const std::vector<RfFlight> flights = [] {
        std::vector<RfFlight> out;
        for (quint64 seed = 1; seed <= 50; ++seed)
            out.push_back(simulateRf(seed, 240.0));
        return out;
    }();
    return flights;
}

struct LegAgreement
{
    double recall = 0, precision = 0, labels = 0; // means over the flights, against the legs, 3 s
};

LegAgreement agreementWithLegs(const RfSegmentSettings &settings, const ImmSettings &imm)
{
    LegAgreement out;
    const std::vector<RfFlight> &flights = fiftyFlights();
    for (const RfFlight &f : flights) {
        const RfSegmentation rf = autoSegmentFromRf(f.estimates, settings, imm);
        const SegmentationAgreement a = compareSegmentations(legsAsSegments(f.trajectory), rf.segments, 3.0);
        out.recall += a.boundaryRecall / double(flights.size());
        out.precision += a.boundaryPrecision / double(flights.size());
        out.labels += a.labelAgreement / double(flights.size());
    }
    return out;
}

// The IMM the segmentation ran with before the fixed-rate turn modes (docs/imm.md).
ImmSettings nestedImm()
{
    ImmSettings imm;
    imm.modeSet = ImmModeSet::Nested;
    imm.q = defaultImmProcessNoise(ImmModeSet::Nested);
    return imm;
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
        QVERIFY2(legLabels / flights >= baseline + 0.17, qPrintable(summary));
        QVERIFY2(legRecall / flights >= 0.37, qPrintable(summary));
        // The nested {CV, CA, CT} IMM in the same segmentation (forward–backward included), for
        // docs/imm.md: on these flights the mode set hardly matters (labels 0.533 against 0.534); the
        // forward–backward combination is what moved them from 0.49.
        const LegAgreement nested = agreementWithLegs(RfSegmentSettings {}, nestedImm());
        qInfo("with the nested IMM: boundaries within 3 s %.3f (precision %.3f), labels %.3f", nested.recall,
            nested.precision, nested.labels);
        QVERIFY(legLabels / flights > nested.labels - 0.01);
        QVERIFY(legRecall / flights > nested.recall - 0.01);
    }

    // The grid of docs/imm.md for the segmentation (slow-ish; runs only with SKYTRACE_RF_GRID=1): one
    // line per point, "grid" then mode set, p_stay, smoothing, hysteresis, min duration, recall,
    // precision, labels.
    void grid()
    {
        if (qEnvironmentVariableIntValue("SKYTRACE_RF_GRID") == 0)
            QSKIP("set SKYTRACE_RF_GRID=1 to run the grid of docs/imm.md");
        const std::vector<std::vector<double>> rates { { 0.2 }, { 0.3 }, { 0.15, 0.3 } };
        for (const auto &w : rates)
            for (double qCa : { 1.0, 3.0, 10.0, 30.0 })
                for (double qTurn : { 0.001, 0.01 })
                    for (double pStay : { 0.95, 0.99 })
                        for (double minDuration : { 3.0, 5.0 }) {
                            RfSegmentSettings s;
                            s.pStay = pStay;
                            s.minDurationS = minDuration;
                            ImmSettings imm;
                            imm.turnRates = w;
                            imm.q[int(MotionModel::CA)] = { qCa, qCa, 0 };
                            imm.q[int(MotionModel::CT)] = { qTurn, qTurn, 1e-3 };
                            const LegAgreement a = agreementWithLegs(s, imm);
                            QString ws;
                            for (double x : w)
                                ws += QString::number(x) + QLatin1Char('/');
                            qInfo("grid %s %g %g %g %g  %.3f %.3f %.3f", qPrintable(ws), qCa, qTurn, pStay,
                                minDuration, a.recall, a.precision, a.labels);
                        }
    }

    // The computation of docs/imm.md for the segmentation (runs with SKYTRACE_RF_GRID=1): how far each
    // leg of the 50 flights is from the best straight line at constant speed through its estimate times
    // (the leg's boundaries known), in units of the estimated R: ‖P⊥ p‖² / (2σ²) with P⊥ removing a
    // constant and a linear term per axis from the true positions p. That is the expected log-likelihood
    // ratio between the leg's true motion and CV after the whole leg, a bound on what any IMM can gather
    // (it knows neither the boundaries nor the parameters, and pays for its process noise). Also the
    // time labelled per (true, given) label, CV CA CT - excluded.
    void separability()
    {
        if (qEnvironmentVariableIntValue("SKYTRACE_RF_GRID") == 0)
            QSKIP("set SKYTRACE_RF_GRID=1 to run the computation of docs/imm.md");
        double m[5][5] {};
        const auto idx
            = [](const Segment *x) { return x ? (x->model.isExcluded() ? 4 : x->model.index()) : -1; };
        const auto at = [](const std::vector<Segment> &v, double t) -> const Segment * {
            for (const Segment &x : v)
                if (x.contains(t))
                    return &x;
            return nullptr;
        };
        QMap<QString, std::vector<std::pair<int, double>>> legsByModel; // (samples, LLR)
        for (const RfFlight &f : fiftyFlights()) {
            const RfSegmentation rf = autoSegmentFromRf(f.estimates);
            const auto legs = legsAsSegments(f.trajectory);
            for (double t = 0; t < 240; t += 0.5) {
                const int a = idx(at(legs, t)), b = idx(at(rf.segments, t));
                if (a >= 0 && b >= 0)
                    m[a][b] += 0.5;
            }
            const double sigma2 = 0.5 * (rf.r.rx + rf.r.ry);
            for (const Segment &leg : legs) {
                if (leg.model.isExcluded())
                    continue;
                std::vector<double> ts;
                for (const Measurement &e : f.estimates)
                    if (leg.contains(e.t))
                        ts.push_back(e.t);
                const int n = int(ts.size());
                if (n < 3)
                    continue;
                Eigen::MatrixXd A(n, 2), P(n, 2);
                for (int i = 0; i < n; ++i) {
                    A(i, 0) = 1.0;
                    A(i, 1) = ts[std::size_t(i)] - ts[0];
                    P.row(i) = f.trajectory.stateAt(ts[std::size_t(i)]).position.transpose();
                }
                const Eigen::MatrixXd residual = P - A * (A.transpose() * A).ldlt().solve(A.transpose() * P);
                legsByModel[segmentModelName(leg.model)].push_back(
                    { n, residual.squaredNorm() / (2.0 * sigma2) });
            }
        }
        for (auto it = legsByModel.cbegin(); it != legsByModel.cend(); ++it) {
            double samples = 0, llr = 0, perSample = 0;
            int below = 0;
            std::vector<double> all;
            for (auto [n, l] : it.value()) {
                samples += n;
                llr += l;
                perSample += l / n;
                below += l < std::log(4.0) ? 1 : 0;
                all.push_back(l);
            }
            const double k = double(it.value().size());
            std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(all.size() / 2), all.end());
            qInfo("separability %s: %zu legs, mean %.1f samples, LLR against CV after the leg: mean %.1f, "
                  "median %.2f nats (%.2f per sample); below ln 4 (P < 0.8 with even odds): %.0f %%",
                qPrintable(it.key()), it.value().size(), samples / k, llr / k, all[all.size() / 2],
                perSample / k, 100.0 * below / k);
        }
        for (int i = 0; i < 5; ++i)
            qInfo("labelled time, true %d: %.0f %.0f %.0f %.0f %.0f s", i, m[i][0], m[i][1], m[i][2], m[i][3],
                m[i][4]);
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
        // With the minimum duration raised to what the estimates' rate needs for tuning (issue #28).
        const SegmentationSettings used = withMinimumPoints(
            reloaded->segmentation, *run->data, reloaded->maxErrorM, minimumAutoSegmentPoints(*reloaded));
        QVERIFY(used.rf.minDurationS > 7.0);
        const RfSegmentation expected = autoSegmentFromRf(rfMeasurements(*run->data), used.rf);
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
