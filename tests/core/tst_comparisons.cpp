// Fair comparisons (issue #10): every RF-vs-estimator pair that the analysis, the report, the overall
// table and the statistics model show is over exactly the same points — walked on the demo (with its
// excluded take-off and gaps) and on a project whose segments exclude more of the flight — and the
// numbers are checked against an independent computation from the points.

#include "analysis/analysis.h"
#include "analysis/analysisrun.h"
#include "export/reportjson.h"
#include "export/tableexport.h"
#include "project/project.h"
#include "tablemodels/statisticsmodel.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace skytrace;

namespace {

const QString kDemoProject = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

AnalysisRun demoRun(bool everything, bool moreExcluded)
{
    Expected<Project> project = loadProject(kDemoProject);
    if (!project)
        qFatal("%s", qPrintable(project.error().toString()));
    if (everything) {
        project->filter.gating.enabled = true;
        project->filter.smoother = true;
        project->filter.imm.enabled = true;
    }
    if (moreExcluded) // every other filtered segment excluded
        for (std::size_t i = 1; i < project->segments.size(); i += 2)
            project->segments[i].model = SegmentModel::Excluded;
    Expected<AnalysisRun> run = runAnalysis(*project);
    if (!run)
        qFatal("%s", qPrintable(run.error().toString()));
    return std::move(*run);
}

double mean(const std::vector<double> &v)
{
    return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

} // namespace

class TestComparisons : public QObject
{
    Q_OBJECT

private slots:
    void cases_data()
    {
        QTest::addColumn<bool>("everything");
        QTest::addColumn<bool>("moreExcluded");
        QTest::newRow("demo") << false << false;
        QTest::newRow("demo, gating + smoother + IMM") << true << false;
        QTest::newRow("demo, half the segments excluded") << true << true;
    }

    void analysisPairsHaveEqualN_data() { cases_data(); }
    void analysisPairsHaveEqualN()
    {
        QFETCH(bool, everything);
        QFETCH(bool, moreExcluded);
        const AnalysisRun run = demoRun(everything, moreExcluded);
        const AnalysisResult &r = run.result;
        QCOMPARE(int(r.compared.size()), everything ? 7 : 2);
        for (const Comparison &c : r.compared) {
            QVERIFY2(c.rf.n == c.estimator.n, qPrintable(c.key));
            QCOMPARE(int(c.cdfRf.x.size()), c.n());
            QCOMPARE(int(c.cdfEstimator.x.size()), c.n());
            QVERIFY2(c.n() > 0, qPrintable(c.key));
        }
        // Independent: RF and EKF means over the points that have an EKF-raw / EKF-clean output.
        std::vector<double> rfRaw, ekfRaw, rfClean, ekfClean;
        for (const PointResult &p : r.points) {
            if (p.output(Estimator::EkfRaw)) {
                rfRaw.push_back(p.rfError);
                ekfRaw.push_back(p.error(Estimator::EkfRaw));
            }
            if (p.output(Estimator::EkfClean)) {
                QVERIFY(p.clean);
                rfClean.push_back(p.rfError);
                ekfClean.push_back(p.error(Estimator::EkfClean));
            }
        }
        const Comparison *raw = r.comparison(QStringLiteral("raw"));
        const Comparison *clean = r.comparison(QStringLiteral("clean"));
        QVERIFY(raw && clean);
        QCOMPARE(raw->n(), int(rfRaw.size()));
        QVERIFY(std::abs(raw->rf.mean - mean(rfRaw)) < 1e-9);
        QVERIFY(std::abs(raw->estimator.mean - mean(ekfRaw)) < 1e-9);
        QCOMPARE(clean->n(), int(rfClean.size()));
        QVERIFY(std::abs(clean->rf.mean - mean(rfClean)) < 1e-9);
        QVERIFY(std::abs(clean->estimator.mean - mean(ekfClean)) < 1e-9);
        // The paper's RF-only sets are over every paired point: larger than what the EKF filtered.
        QCOMPARE(r.rfRaw.n, r.paired);
        QVERIFY(r.rfRaw.n > raw->n());
        QVERIFY(r.rfClean.n > clean->n());
        // Per segment, RF and EKF of each run over the same points wherever the run exists.
        for (const SegmentResult &s : r.segments) {
            if (s.statistics(Estimator::EkfClean).n > 0)
                QCOMPARE(s.rfClean.n, s.statistics(Estimator::EkfClean).n);
            if (s.statistics(Estimator::EkfRaw).n > 0)
                QCOMPARE(s.rfRaw.n, s.statistics(Estimator::EkfRaw).n);
        }
    }

    // Segment boundaries are written as the short decimals they stand for: a segment ending 1 ms
    // before 26.101 s ends at 26.1 in report.json, not at 26.099999999999998 (issue #27).
    void segmentBoundariesAreShortDecimals()
    {
        Expected<Project> project = loadProject(kDemoProject);
        QVERIFY(project);
        project->segments[0].endS = 26.101 - 0.001;
        project->segments[1].startS = 26.101;
        QVERIFY(project->segments[0].endS != 26.1);
        Expected<AnalysisRun> run = runAnalysis(*project);
        QVERIFY(run);
        const QByteArray json
            = QJsonDocument(buildReportJson(run->project, *run->experiment, *run->data, run->result))
                  .toJson();
        const QString text = QString::fromUtf8(json);
        QVERIFY(text.contains(QRegularExpression(QStringLiteral("\"end_s\": 26\\.1[,\n]"))));
        QVERIFY(text.contains(QRegularExpression(QStringLiteral("\"start_s\": 26\\.101[,\n]"))));
        QVERIFY(!json.contains("26.099999999999998"));
    }

    void reportPairsHaveEqualN_data() { cases_data(); }
    void reportPairsHaveEqualN()
    {
        QFETCH(bool, everything);
        QFETCH(bool, moreExcluded);
        const AnalysisRun run = demoRun(everything, moreExcluded);
        const QJsonObject report = buildReportJson(run.project, *run.experiment, *run.data, run.result);
        const QJsonObject overall = report.value(QStringLiteral("overall")).toObject();
        // Kept as they were: every paired point.
        QCOMPARE(overall.value(QStringLiteral("rf_raw")).toObject().value(QStringLiteral("n")).toInt(),
            run.result.paired);
        const QJsonObject compared = overall.value(QStringLiteral("compared")).toObject();
        QStringList expected { QStringLiteral("raw"), QStringLiteral("clean") };
        if (everything)
            expected << QStringLiteral("gated") << QStringLiteral("smoother_raw")
                     << QStringLiteral("smoother_clean") << QStringLiteral("imm_raw")
                     << QStringLiteral("imm_clean");
        QStringList keys = compared.keys();
        keys.sort();
        expected.sort();
        QCOMPARE(keys, expected);
        for (const QString &key : keys) {
            const QJsonObject c = compared.value(key).toObject();
            const int n = c.value(QStringLiteral("n")).toInt();
            QVERIFY(n > 0);
            int sides = 0;
            for (auto it = c.begin(); it != c.end(); ++it) {
                if (!it.value().isObject())
                    continue;
                ++sides;
                QVERIFY2(it.value().toObject().value(QStringLiteral("n")).toInt() == n,
                    qPrintable(key + QLatin1Char('.') + it.key()));
            }
            QCOMPARE(sides, 2); // rf and the estimator
        }
        // Segment rows of the paper's table: rf / ekf over the same clean points, rf_raw / ekf_raw
        // over the same points, wherever the EKF ran.
        for (const QJsonValue &v : report.value(QStringLiteral("segments")).toArray()) {
            const QJsonObject s = v.toObject();
            for (const auto &[rf, ekf] : { std::pair { "rf", "ekf" }, std::pair { "rf_raw", "ekf_raw" } }) {
                const int nEkf = s.value(QLatin1String(ekf)).toObject().value(QStringLiteral("n")).toInt();
                if (nEkf > 0)
                    QCOMPARE(s.value(QLatin1String(rf)).toObject().value(QStringLiteral("n")).toInt(), nEkf);
            }
        }
    }

    void overallCsvPairsHaveEqualN()
    {
        const AnalysisRun run = demoRun(true, false);
        const QStringList lines
            = QString::fromUtf8(overallCsv(run.result)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(
            lines.front(), QStringLiteral("set,points,n,min_m,max_m,mean_m,std_m,median_m,p90_m,rmse_m"));
        QMap<QString, int> nOf;
        for (const QString &line : lines.mid(1)) {
            const QStringList f = line.split(QLatin1Char(','));
            nOf.insert(f[0], f[2].toInt());
        }
        QCOMPARE(nOf.value(QStringLiteral("rf_raw")), run.result.paired);
        for (const Comparison &c : run.result.compared) {
            QVERIFY(nOf.contains(c.key + QStringLiteral(".rf")));
            QCOMPARE(nOf.value(c.key + QStringLiteral(".rf")),
                nOf.value(c.key + QLatin1Char('.') + c.estimatorKey));
        }
    }

    void statisticsModelRowsHaveEqualN_data() { cases_data(); }
    void statisticsModelRowsHaveEqualN()
    {
        QFETCH(bool, everything);
        QFETCH(bool, moreExcluded);
        const AnalysisRun run = demoRun(everything, moreExcluded);
        auto result = std::make_shared<AnalysisResult>(run.result);
        StatisticsModel model;
        model.setResult(result);
        int rfOnly = 0, overall = 0;
        for (int row = 0; row < model.rowCount(); ++row) {
            const double ekfMean = model.value(row, StatisticsModel::EkfMeanColumn);
            const int segment = model.data(model.index(row, 0), StatisticsModel::SegmentIndexRole).toInt();
            if (std::isnan(ekfMean)) {
                ++rfOnly;
                continue;
            }
            // The n shown is the n of both sides.
            const int n = int(model.value(row, StatisticsModel::NColumn));
            if (segment >= 0) {
                const SegmentResult &s = result->segments[std::size_t(segment)];
                QCOMPARE(s.rfClean.n, n);
                QCOMPARE(s.statistics(Estimator::EkfClean).n, n);
            } else {
                ++overall;
                bool found = false;
                for (const Comparison &c : result->compared)
                    if (c.rf.n == n && c.estimator.n == n
                        && model.value(row, StatisticsModel::RfMeanColumn) == c.rf.mean
                        && ekfMean == c.estimator.mean)
                        found = true;
                QVERIFY2(found, qPrintable(model.data(model.index(row, 0)).toString()));
            }
        }
        // One Overall row per estimator the project runs: clean, raw (+ gated, RTS raw and clean, IMM
        // raw and clean).
        QCOMPARE(overall, int(result->compared.size()));
        QCOMPARE(overall, everything ? 7 : 2);
        QVERIFY(rfOnly >= 2); // the paper's RF-only rows, with no EKF side to be compared with
    }
};

QTEST_GUILESS_MAIN(TestComparisons)
#include "tst_comparisons.moc"
