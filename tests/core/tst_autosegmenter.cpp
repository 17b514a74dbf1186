// Automatic segmentation from the truth (analysis/autosegmenter): on 50 simulated flights with known
// CV/CA/CT/hover legs (sim/randomflight), the proposed boundaries fall within 1 s of the true switches
// for ≥ 90 % of them (and few boundaries are proposed where nothing switched), and the labels are
// right for ≥ 80 % of the flown time; gaps become excluded segments; the penalty and the minimum
// duration act as documented; the project's "segmentation": {"mode": "auto"} fills report.json's
// segments like hand-made ones.

#include "analysis/analysisrun.h"
#include "analysis/autosegmenter.h"
#include "analysis/rfsegmenter.h"
#include "export/reportjson.h"
#include "geo/localframe.h"
#include "io/trackreader.h"
#include "sim/experimentsimulator.h"
#include "sim/randomflight.h"
#include "sim/simulationwriter.h"
#include "sim/trajectory.h"
#include "sim/truthrfsimulation.h"
#include "tracking/modelregistry.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

struct Flight
{
    std::vector<double> t, x, y;
    sim::Trajectory trajectory { Eigen::Vector2d::Zero(), 0.0, 0.0, {} };
};

Flight simulate(const sim::Scenario &scenario)
{
    auto result = sim::ExperimentSimulator::run(scenario);
    if (!result)
        qFatal("%s", qPrintable(result.error().toString()));
    double lat = 0, lon = 0;
    for (const Sensor &s : result->sensors) {
        lat += s.lat / double(result->sensors.size());
        lon += s.lon / double(result->sensors.size());
    }
    auto frame = LocalFrame::create(FrameSpec {}, lat, lon);
    Flight f;
    const TimeNs t0 = result->truth.fixes.front().t;
    for (const GeoFix &fix : result->truth.fixes) {
        const Eigen::Vector2d p = frame->toLocal(fix.lat, fix.lon);
        f.t.push_back(nsToSeconds(fix.t - t0));
        f.x.push_back(p.x());
        f.y.push_back(p.y());
    }
    f.trajectory = sim::Trajectory(Eigen::Vector2d::Zero(), 0.0, scenario.startHeadingDeg, scenario.legs);
    return f;
}

const Segment *segmentAt(const std::vector<Segment> &segments, double t)
{
    for (const Segment &s : segments)
        if (s.contains(t))
            return &s;
    return nullptr;
}

} // namespace

class TestAutoSegmenter : public QObject
{
    Q_OBJECT

private slots:
    void findsTheLegsOfFiftySimulatedFlights()
    {
        int switches = 0, found = 0, proposed = 0, spurious = 0;
        double flown = 0.0, right = 0.0;
        QMap<QString, double> confusion; // seconds flown, true model → label
        for (quint64 seed = 1; seed <= 50; ++seed) {
            const sim::Scenario scenario = sim::randomFlightScenario(seed, 240.0);
            const Flight f = simulate(scenario);
            const std::vector<Segment> segments = autoSegment(f.t, f.x, f.y);
            QVERIFY(!segments.empty());
            Project check;
            check.segments = segments;
            QVERIFY2(!check.validateSegments(), qPrintable(check.validateSegments().value_or(QString())));
            std::vector<double> truthSwitches;
            for (int i = 1; i < f.trajectory.legCount(); ++i)
                truthSwitches.push_back(f.trajectory.legStart(i));
            std::vector<double> boundaries;
            for (std::size_t i = 1; i < segments.size(); ++i)
                boundaries.push_back(segments[i].startS);
            const auto near = [](const std::vector<double> &set, double t) {
                return std::any_of(set.begin(), set.end(), [t](double s) { return std::abs(s - t) <= 1.0; });
            };
            for (double s : truthSwitches) {
                ++switches;
                found += near(boundaries, s) ? 1 : 0;
            }
            for (double b : boundaries) {
                ++proposed;
                spurious += near(truthSwitches, b) ? 0 : 1;
            }
            for (double t : f.t) {
                const int leg = f.trajectory.legAt(t);
                const Segment *s = segmentAt(segments, t);
                flown += 1.0;
                const QString truthModel = sim::legModelName(f.trajectory.leg(leg));
                const QString label = s ? segmentModelName(s->model) : QStringLiteral("none");
                if (label == truthModel)
                    right += 1.0;
                confusion[truthModel + QStringLiteral("→") + label] += 0.1;
            }
        }
        const double recall = double(found) / switches;
        const double labels = right / flown;
        const QString summary = QStringLiteral("%1 of %2 switches found (%3 %), %4 of %5 boundaries "
                                               "spurious, labels right for %6 % of the time")
                                    .arg(found)
                                    .arg(switches)
                                    .arg(100.0 * recall, 0, 'f', 1)
                                    .arg(spurious)
                                    .arg(proposed)
                                    .arg(100.0 * labels, 0, 'f', 1);
        qInfo("%s", qPrintable(summary));
        for (auto it = confusion.begin(); it != confusion.end(); ++it)
            qInfo("  %s: %.0f s", qPrintable(it.key()), it.value());
        QVERIFY2(recall >= 0.9, qPrintable(summary));
        QVERIFY2(labels >= 0.8, qPrintable(summary));
        // Not by cutting everywhere: most proposed boundaries are true switches.
        QVERIFY2(double(spurious) / proposed <= 0.25, qPrintable(summary));
    }

    void gapsAreExcludedAndSegmentsTileTheTruth()
    {
        sim::Scenario scenario = sim::randomFlightScenario(7, 180.0);
        scenario.truth.gaps = { { 60.0, 63.0 } };
        const Flight f = simulate(scenario);
        const std::vector<Segment> segments = autoSegment(f.t, f.x, f.y);
        const Segment *gap = segmentAt(segments, 61.5);
        QVERIFY(gap);
        QCOMPARE(gap->model, SegmentModel(SegmentModel::Excluded));
        QVERIFY(gap->name.startsWith(QStringLiteral("gap")));
        // Every truth sample is in exactly one segment; neighbours are 1 ms apart.
        for (double t : f.t)
            QVERIFY2(segmentAt(segments, t), qPrintable(QString::number(t)));
        for (std::size_t i = 1; i < segments.size(); ++i)
            QVERIFY(std::abs(segments[i].startS - segments[i - 1].endS - 0.001) < 1e-9);
        // The take-off hover is excluded.
        QCOMPARE(segments.front().model, SegmentModel(SegmentModel::Excluded));
    }

    void penaltyAndMinimumDurationAct()
    {
        const Flight f = simulate(sim::randomFlightScenario(3, 240.0));
        AutoSegmentSettings loose, strict, longMin;
        loose.penalty = 0.2;
        strict.penalty = 20.0;
        longMin.minDurationS = 30.0;
        const auto few = autoSegment(f.t, f.x, f.y, strict);
        const auto many = autoSegment(f.t, f.x, f.y, loose);
        QVERIFY2(
            few.size() < many.size(), qPrintable(QStringLiteral("%1 %2").arg(few.size()).arg(many.size())));
        for (const Segment &s : autoSegment(f.t, f.x, f.y, longMin))
            QVERIFY2(
                s.endS - s.startS >= 29.0 || s.name.startsWith(QStringLiteral("gap")), qPrintable(s.name));
    }

    void labelsComeFromTheRegistry()
    {
        // A pure constant turn: labelled CT, and only registry models (or excluded) are ever used.
        sim::Scenario scenario = sim::randomFlightScenario(1, 60.0);
        scenario.legs = { sim::Leg::cv(5.0, 12.0, 0.0), sim::Leg::ct(40.0, 12.0) };
        const Flight f = simulate(scenario);
        AutoSegmentSettings one;
        one.penalty = 1e3;
        const auto segments = autoSegment(f.t, f.x, f.y);
        const Segment *turn = segmentAt(segments, 30.0);
        QVERIFY(turn);
        QCOMPARE(segmentModelName(turn->model), QStringLiteral("CT"));
        for (const Segment &s : segments)
            QVERIFY(s.model == SegmentModel::Excluded || modelInfo(s.model));
    }

    void demoAutoSegmentationMatchesTheHandMadeOne()
    {
        auto manual = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(manual);
        Project automatic = *manual;
        automatic.segments.clear();
        automatic.segmentation.automatic = true;
        auto hand = runAnalysis(*manual);
        auto found = runAnalysis(automatic);
        QVERIFY(hand && found);
        const auto table = [](const AnalysisRun &run) {
            QString text;
            for (const SegmentResult &s : run.result.segments)
                if (s.filtered())
                    text += QStringLiteral("  %1 %2 %3–%4 s n=%5 RF %6 m EKF %7 m\n")
                                .arg(s.segment.name, segmentModelName(s.model))
                                .arg(s.segment.startS, 0, 'f', 1)
                                .arg(s.segment.endS, 0, 'f', 1)
                                .arg(s.nClean)
                                .arg(s.rfClean.mean, 0, 'f', 2)
                                .arg(s.statistics(Estimator::EkfClean).mean, 0, 'f', 2);
            return text;
        };
        qInfo("hand-made, EKF clean mean %.2f m over %d points:\n%s",
            hand->result.run(Estimator::EkfClean).stats.mean, hand->result.run(Estimator::EkfClean).stats.n,
            qPrintable(table(*hand)));
        qInfo("automatic, EKF clean mean %.2f m over %d points:\n%s",
            found->result.run(Estimator::EkfClean).stats.mean, found->result.run(Estimator::EkfClean).stats.n,
            qPrintable(table(*found)));
        QVERIFY(found->result.run(Estimator::EkfClean).stats.n > 0);
        // Over the points both segmentations filter: the automatic one within 10 % of the hand-made.
        double handSum = 0, autoSum = 0;
        int both = 0;
        for (std::size_t k = 0; k < hand->result.points.size(); ++k) {
            const double a = hand->result.points[k].error(Estimator::EkfClean),
                         b = found->result.points[k].error(Estimator::EkfClean);
            if (std::isfinite(a) && std::isfinite(b)) {
                handSum += a;
                autoSum += b;
                ++both;
            }
        }
        qInfo("over the %d points both filter: hand-made %.2f m, automatic %.2f m", both, handSum / both,
            autoSum / both);
        QVERIFY(both > 100);
        QVERIFY2(std::abs(autoSum - handSum) <= 0.1 * handSum,
            qPrintable(QStringLiteral("%1 vs %2").arg(autoSum / both).arg(handSum / both)));
    }

    void realFlightWithSimulatedEstimates()
    {
        const QString csv = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv");
        auto truth = readTrack(csv, InputRole::Truth);
        QVERIFY(truth);
        sim::TruthRfSettings rf;
        rf.seed = 3;
        auto simulated = sim::simulateRfForTruth(*truth, sim::squareLayout(*truth, 300.0), rf);
        QVERIFY(simulated);
        // SKYTRACE_AUTOSEG_OUT keeps the project (to look at it: skytrace --headless --project …).
        QTemporaryDir temp;
        const QString dir = qEnvironmentVariable("SKYTRACE_AUTOSEG_OUT", temp.path());
        const auto files = sim::rfSimulationFiles(dir, QStringLiteral("air2s"), false);
        QVERIFY(sim::writeRfSimulation(*simulated, files));
        InputSpec truthSpec;
        truthSpec.path = csv;
        Project project = sim::projectForRfSimulation(truthSpec, *truth, files);
        project.segments.clear();
        project.segmentation.automatic = true;
        QVERIFY(saveProject(project, dir + QStringLiteral("/air2s-auto.skytrace.json")));
        auto run = runAnalysis(project);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        const std::vector<double> speed = [&] {
            std::vector<double> v;
            for (const Segment &s : run->project.segments) {
                double sum = 0;
                int n = 0;
                for (std::size_t i = 1; i < run->data->truthT.size(); ++i)
                    if (s.contains(run->data->truthT[i])) {
                        const double dt = run->data->truthT[i] - run->data->truthT[i - 1];
                        if (dt > 0 && dt < 1.0) {
                            sum += std::hypot(run->data->truthX[i] - run->data->truthX[i - 1],
                                       run->data->truthY[i] - run->data->truthY[i - 1])
                                / dt;
                            ++n;
                        }
                    }
                v.push_back(n ? sum / n : 0.0);
            }
            return v;
        }();
        QString text;
        for (std::size_t i = 0; i < run->project.segments.size(); ++i) {
            const Segment &s = run->project.segments[i];
            text += QStringLiteral("  %1 %2 %3–%4 s (%5 s), mean speed %6 m/s\n")
                        .arg(s.name, segmentModelName(s.model))
                        .arg(s.startS, 0, 'f', 1)
                        .arg(s.endS, 0, 'f', 1)
                        .arg(s.endS - s.startS, 0, 'f', 1)
                        .arg(speed[i], 0, 'f', 1);
        }
        qInfo("real flight, %d segments, EKF clean mean %.2f m (RF %.2f m):\n%s",
            int(run->project.segments.size()), run->result.run(Estimator::EkfClean).stats.mean,
            run->result.rfClean.mean, qPrintable(text));
        // The same flight segmented from its simulated RF estimates alone (docs/autosegmentation.md §6).
        const RfSegmentation rfOnly = autoSegmentFromRf(rfMeasurements(*run->data));
        const SegmentationAgreement agreement
            = compareSegmentations(run->project.segments, rfOnly.segments, 3.0);
        QString rfText;
        for (const Segment &s : rfOnly.segments)
            rfText += QStringLiteral("  %1 %2 %3–%4 s\n")
                          .arg(s.name, segmentModelName(s.model))
                          .arg(s.startS, 0, 'f', 1)
                          .arg(s.endS, 0, 'f', 1);
        qInfo("from the RF estimates alone: %d segments, boundaries within 3 s of the truth-based ones %.0f "
              "%%, "
              "same model %.0f %% of the time:\n%s",
            int(rfOnly.segments.size()), 100.0 * agreement.boundaryRecall, 100.0 * agreement.labelAgreement,
            qPrintable(rfText));
        QVERIFY(!rfOnly.segments.empty());
        QVERIFY(run->project.segments.size() >= 3);
        // The log starts on the ground: the first segment is the take-off, excluded.
        QCOMPARE(run->project.segments.front().model, SegmentModel(SegmentModel::Excluded));
        QVERIFY(run->result.run(Estimator::EkfClean).stats.n > 100);
    }

    void headlessAutoModeFillsTheReport()
    {
        const sim::Scenario scenario = sim::randomFlightScenario(5, 120.0);
        auto result = sim::ExperimentSimulator::run(scenario);
        QVERIFY(result);
        QTemporaryDir dir;
        const Status written = sim::SimulationWriter::writeAll(*result, dir.path());
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        auto project = loadProject(dir.filePath(QStringLiteral("demo.skytrace.json")));
        QVERIFY2(project, qPrintable(project ? QString() : project.error().toString()));
        project->segments.clear();
        project->segmentation.automatic = true;
        project->segmentation.settings.penalty = 1.5;
        const QString path = dir.filePath(QStringLiteral("auto.skytrace.json"));
        QVERIFY(saveProject(*project, path));
        auto loaded = loadProject(path);
        QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
        QVERIFY(loaded->segmentation.automatic);
        QCOMPARE(loaded->segmentation.settings.penalty, 1.5);
        QVERIFY(loaded->segments.empty());
        auto run = runAnalysis(*loaded);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        const auto expected = autoSegment(
            run->data->truthT, run->data->truthX, run->data->truthY, loaded->segmentation.settings);
        QCOMPARE(run->project.segments.size(), expected.size());
        const QJsonArray segments = buildReportJson(run->project, *run->experiment, *run->data, run->result)
                                        .value(QStringLiteral("segments"))
                                        .toArray();
        QCOMPARE(segments.size(), qsizetype(expected.size()));
        for (qsizetype i = 0; i < segments.size(); ++i) {
            const QJsonObject s = segments[i].toObject();
            QCOMPARE(s.value(QStringLiteral("name")).toString(), expected[std::size_t(i)].name);
            QCOMPARE(s.value(QStringLiteral("start_s")).toDouble(), expected[std::size_t(i)].startS);
            QCOMPARE(s.value(QStringLiteral("model")).toString(),
                segmentModelName(expected[std::size_t(i)].model));
        }
        // Auto with hand-made segments is refused; a bad mode is named.
        QVERIFY(!parseProject(R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "auto"},
            "segments": [{"start_s": 0, "end_s": 1}]})",
            path));
        auto bad
            = parseProject(R"({"skytrace": 1, "truth": "t.csv", "segmentation": {"mode": "magic"}})", path);
        QVERIFY(!bad && bad.error().message.contains(QStringLiteral("segmentation.mode")));
    }
};

QTEST_GUILESS_MAIN(TestAutoSegmenter)
#include "tst_autosegmenter.moc"
