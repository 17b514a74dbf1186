// Clock-offset estimation (analysis/offsetestimator): an offset injected into the demo's estimates
// and into estimates simulated for the real DJI flight is recovered within 0.05 s (the latter through
// the whole headless path: "offset_s": "auto" in the project, the applied value and its confidence in
// report.json); logs that do not overlap and a flat objective give "no clear optimum", not a number;
// the objectives themselves are checked against a median and a trimmed RMS computed here.

#include "analysis/analysisrun.h"
#include "analysis/offsetestimator.h"
#include "export/reportjson.h"
#include "io/trackreader.h"
#include "sim/truthrfsimulation.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;

namespace {

QString demoProject() { return QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"); }
QString flightCsv() { return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv"); }

AnalysisRun demoRun()
{
    auto project = loadProject(demoProject());
    if (!project)
        qFatal("%s", qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    if (!run)
        qFatal("%s", qPrintable(run.error().toString()));
    return std::move(run).value();
}

std::vector<LocalSample> shifted(std::vector<LocalSample> samples, double seconds)
{
    for (LocalSample &s : samples)
        s.t += secondsToNs(seconds);
    return samples;
}

QString describe(const OffsetEstimate &e)
{
    return e.clear ? QStringLiteral("%1 s ± %2 s [%3, %4], median %5 m")
                         .arg(e.offsetS)
                         .arg(e.confidenceS)
                         .arg(e.lowS)
                         .arg(e.highS)
                         .arg(e.medianErrorM)
                   : e.reason;
}

} // namespace

class TestOffsetEstimator : public QObject
{
    Q_OBJECT

private slots:
    void objectiveIsTheMedianOfThePairs()
    {
        const AnalysisRun run = demoRun();
        AlignmentSettings alignment = run.project.alignment;
        alignment.offsetS = 0.3;
        const AlignmentResult pairs
            = alignEstimatesToTruth(run.data->truthSeries(), run.data->estimatesLocal, alignment);
        std::vector<double> errors;
        for (const PairedPoint &p : pairs.pairs)
            errors.push_back(std::hypot(p.truth.x() - p.estimate.x(), p.truth.y() - p.estimate.y()));
        std::sort(errors.begin(), errors.end());
        const std::size_t n = errors.size();
        const double median = n % 2 ? errors[n / 2] : 0.5 * (errors[n / 2 - 1] + errors[n / 2]);
        int count = 0;
        QCOMPARE(pairingObjective(run.data->truthSeries(), run.data->estimatesLocal, run.project.alignment,
                     0.3, OffsetObjective::Median, 20, &count),
            median);
        QCOMPARE(count, int(n));
        double sum = 0.0;
        int clean = 0;
        for (double v : errors)
            if (v <= 3.0 * median) {
                sum += v * v;
                ++clean;
            }
        const double rms = std::sqrt(sum / clean);
        QVERIFY(std::abs(pairingObjective(run.data->truthSeries(), run.data->estimatesLocal,
                             run.project.alignment, 0.3, OffsetObjective::TrimmedRms, 20)
                    - rms)
            < 1e-9 * rms);
        QVERIFY(std::isnan(pairingObjective(run.data->truthSeries(), run.data->estimatesLocal,
            run.project.alignment, 0.3, OffsetObjective::Median, int(n) + 1)));
    }

    void recoversAnInjectedOffsetOnTheDemo_data()
    {
        QTest::addColumn<double>("injected");
        QTest::newRow("none") << 0.0;
        QTest::newRow("0.7 s") << 0.7;
        QTest::newRow("-0.7 s") << -0.7;
        QTest::newRow("3.2 s") << 3.2;
    }
    void recoversAnInjectedOffsetOnTheDemo()
    {
        QFETCH(double, injected);
        const AnalysisRun run = demoRun();
        // The RF clock runs `injected` seconds behind: +injected brings the estimates back.
        const OffsetEstimate e = estimateClockOffset(
            run.data->truthSeries(), shifted(run.data->estimatesLocal, -injected), run.project.alignment);
        qInfo("demo, %g s injected: %s", injected, qPrintable(describe(e)));
        QVERIFY2(e.clear, qPrintable(describe(e)));
        QVERIFY2(std::abs(e.offsetS - injected) < 0.05, qPrintable(describe(e)));
        QVERIFY2(e.lowS <= e.offsetS && e.offsetS <= e.highS, qPrintable(describe(e)));
        QVERIFY2(e.confidenceS > 0.0 && e.confidenceS < 0.2, qPrintable(describe(e)));
        QCOMPARE(int(e.gridOffsetsS.size()), 101);
        // The objective at the estimate is no worse than at the grid's points around it.
        for (double d : { -0.2, 0.2 })
            QVERIFY(e.objectiveM <= pairingObjective(run.data->truthSeries(),
                        shifted(run.data->estimatesLocal, -injected), run.project.alignment, e.offsetS + d,
                        OffsetObjective::TrimmedRms, 20));
    }

    void logsThatDoNotOverlapHaveNoOptimum()
    {
        const AnalysisRun run = demoRun();
        const OffsetEstimate e = estimateClockOffset(
            run.data->truthSeries(), shifted(run.data->estimatesLocal, 2000.0), run.project.alignment);
        QVERIFY(!e.clear);
        QVERIFY(std::isnan(e.offsetS));
        QVERIFY2(e.reason.contains(QStringLiteral("do not overlap")), qPrintable(e.reason));
        // An offset beyond the search range: the best grid point is at its edge, not an answer.
        const OffsetEstimate edge = estimateClockOffset(
            run.data->truthSeries(), shifted(run.data->estimatesLocal, -8.0), run.project.alignment);
        QVERIFY(!edge.clear);
        QVERIFY2(edge.reason.contains(QStringLiteral("edge")), qPrintable(edge.reason));
        OffsetSearchSettings wide;
        wide.searchS = 10.0;
        const OffsetEstimate found = estimateClockOffset(
            run.data->truthSeries(), shifted(run.data->estimatesLocal, -8.0), run.project.alignment, wide);
        QVERIFY2(found.clear && std::abs(found.offsetS - 8.0) < 0.05, qPrintable(describe(found)));
    }

    void aHoveringUavHasNoOptimum()
    {
        // Truth standing still: every offset pairs the same positions, the objective is flat.
        std::vector<LocalSample> truth, estimates;
        for (int i = 0; i < 3000; ++i)
            truth.push_back({ secondsToNs(0.1 * i), Eigen::Vector2d(10.0, -5.0) });
        for (int i = 0; i < 280; ++i)
            estimates.push_back({ secondsToNs(10.0 + i),
                Eigen::Vector2d(10.0 + 6.0 * std::sin(1.3 * i), -5.0 + 6.0 * std::cos(0.7 * i)) });
        const OffsetEstimate e = estimateClockOffset(truth, estimates, AlignmentSettings {});
        QVERIFY(!e.clear);
        QVERIFY2(e.reason.contains(QStringLiteral("hardly changes")), qPrintable(e.reason));
    }

    void recoversAnInjectedOffsetOnTheRealFlightHeadless()
    {
        auto truth = readTrack(flightCsv(), InputRole::Truth);
        QVERIFY(truth);
        sim::TruthRfSettings settings;
        settings.seed = 11;
        auto simulated = sim::simulateRfForTruth(*truth, sim::squareLayout(*truth, 300.0), settings);
        QVERIFY(simulated);
        // The RF system's clock 0.7 s behind the drone's: its estimates carry times 0.7 s early.
        for (sim::SimulatedEstimate &e : simulated->estimates)
            e.fix.t -= secondsToNs(0.7);
        QTemporaryDir dir;
        const auto files = sim::rfSimulationFiles(dir.path(), QStringLiteral("air2s"), false);
        QVERIFY(sim::writeRfSimulation(*simulated, files));
        InputSpec truthSpec;
        truthSpec.path = flightCsv();
        Project project = sim::projectForRfSimulation(truthSpec, *truth, files);
        project.alignment.offsetAuto = true;
        const QString path = dir.filePath(QStringLiteral("air2s.skytrace.json"));
        QVERIFY(saveProject(project, path));
        auto loaded = loadProject(path);
        QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
        QVERIFY(loaded->alignment.offsetAuto);
        QCOMPARE(loaded->alignment.searchS, 5.0);
        auto run = runAnalysis(*loaded);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        QVERIFY(run->data->offsetEstimate);
        qInfo("real flight, 0.7 s injected: %s", qPrintable(describe(*run->data->offsetEstimate)));
        if (qEnvironmentVariableIsSet("SKYTRACE_OFFSET_PROFILE"))
            for (std::size_t i = 0; i < run->data->offsetEstimate->gridOffsetsS.size(); ++i)
                qInfo("%g %g", run->data->offsetEstimate->gridOffsetsS[i],
                    run->data->offsetEstimate->gridMedianM[i]);
        QVERIFY2(std::abs(run->data->offsetS - 0.7) < 0.05, qPrintable(describe(*run->data->offsetEstimate)));
        const QJsonObject report = buildReportJson(run->project, *run->experiment, *run->data, run->result);
        const QJsonObject alignment = report.value(QStringLiteral("alignment")).toObject();
        QCOMPARE(alignment.value(QStringLiteral("offset_s")).toDouble(), run->data->offsetS);
        QCOMPARE(alignment.value(QStringLiteral("offset_confidence_s")).toDouble(),
            run->data->offsetEstimate->confidenceS);
        QVERIFY(alignment.value(QStringLiteral("offset_auto")).toBool());
        QCOMPARE(alignment.value(QStringLiteral("offset_interval_s")).toArray().size(), 2);

        // The same logs 2000 s apart: a project error naming the verdict, not a number.
        for (sim::SimulatedEstimate &e : simulated->estimates)
            e.fix.t += secondsToNs(2000.0);
        const auto far = sim::rfSimulationFiles(dir.path(), QStringLiteral("far"), false);
        QVERIFY(sim::writeRfSimulation(*simulated, far));
        loaded->estimates.path = far.estimates;
        auto failed = runAnalysis(*loaded);
        QVERIFY(!failed);
        QVERIFY2(failed.error().message.contains(QStringLiteral("no clear optimum")),
            qPrintable(failed.error().toString()));
    }

    void projectFileReadsAndWritesAuto()
    {
        const QByteArray json = R"({"skytrace": 1, "truth": "t.csv",
            "alignment": {"offset_s": "auto", "search_s": 8}})";
        auto p = parseProject(json, QStringLiteral("/tmp/x.skytrace.json"));
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QVERIFY(p->alignment.offsetAuto);
        QCOMPARE(p->alignment.searchS, 8.0);
        QVERIFY(serializeProject(*p, QStringLiteral("/tmp/x.skytrace.json")).contains("\"auto\""));
        auto bad = parseProject(R"({"skytrace": 1, "truth": "t.csv", "alignment": {"offset_s": "soon"}})",
            QStringLiteral("/tmp/x.skytrace.json"));
        QVERIFY(!bad);
        QVERIFY2(bad.error().message.contains(QStringLiteral("alignment.offset_s")),
            qPrintable(bad.error().toString()));
        auto negative = parseProject(R"({"skytrace": 1, "truth": "t.csv", "alignment": {"search_s": -1}})",
            QStringLiteral("/tmp/x.skytrace.json"));
        QVERIFY(!negative);
    }
};

QTEST_GUILESS_MAIN(TestOffsetEstimator)
#include "tst_offsetestimator.moc"
