// Estimators as data (issue #12): every row of the estimator table (analysis/estimator.h) reaches
// every place that lists runs — its outputs on the points, its statistics per segment and overall
// (checked against an independent computation from the points), its comparison, report.json,
// points.csv, the CDF curves and the hover read-out — and a disabled one reaches none of them.
// A new estimator that one of these leaves out fails here.

#include "analysis/analysisrun.h"
#include "analysis/estimator.h"
#include "export/pointscsv.h"
#include "export/reportjson.h"
#include "plots/cdfplot.h"
#include "project/project.h"
#include "views/pointtooltip.h"

#include <QJsonArray>
#include <QSet>
#include <QtTest>

#include <cmath>

using namespace skytrace;

namespace {

const QString kDemoProject = QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json");

AnalysisRun demoRun(bool everything)
{
    Expected<Project> project = loadProject(kDemoProject);
    if (!project)
        qFatal("%s", qPrintable(project.error().toString()));
    project->filter.gating.enabled = everything;
    project->filter.smoother = everything;
    project->filter.imm.enabled = everything;
    Expected<AnalysisRun> run = runAnalysis(*project);
    if (!run)
        qFatal("%s", qPrintable(run.error().toString()));
    return std::move(*run);
}

QStringList csvHeader(const QByteArray &csv)
{
    return QString::fromUtf8(csv.left(csv.indexOf('\n'))).split(QLatin1Char(','));
}

bool hasCurve(const std::vector<CdfCurve> &curves, const char *name)
{
    return std::any_of(
        curves.begin(), curves.end(), [&](const CdfCurve &c) { return c.name == QLatin1String(name); });
}

} // namespace

class TestEstimators : public QObject
{
    Q_OBJECT

private slots:
    void theTableIsConsistent()
    {
        QCOMPARE(int(estimators().size()), kEstimatorCount);
        QSet<QString> keys, curves, labels, comparisons;
        for (std::size_t i = 0; i < estimators().size(); ++i) {
            const EstimatorInfo &e = estimators()[i];
            QCOMPARE(index(e.id), i);
            QCOMPARE(&estimatorInfo(e.id), &e);
            keys.insert(QLatin1String(e.key));
            curves.insert(QLatin1String(e.curveName));
            labels.insert(QLatin1String(e.label));
            comparisons.insert(QLatin1String(e.comparisonKey));
            QVERIFY(!estimatorDashPattern(e.id).empty()); // estimators are dashed, RF is solid
            // The point set follows the input: a clean estimator is compared over clean points.
            QCOMPARE(QLatin1String(e.pointsKey).endsWith(QLatin1String("clean")),
                e.input == EstimatorInput::Clean);
            QCOMPARE(QLatin1String(e.pointsKey).startsWith(QLatin1String("all")), !e.segmentwise);
        }
        for (const QSet<QString> &set : { keys, curves, labels, comparisons })
            QCOMPARE(int(set.size()), kEstimatorCount);
        // RF's own names are never an estimator's.
        QVERIFY(!keys.contains(QStringLiteral("rf_raw")) && !curves.contains(QStringLiteral("rfRaw")));
    }

    void everyEnabledEstimatorReachesEveryOutput()
    {
        const AnalysisRun run = demoRun(true);
        const AnalysisResult &r = run.result;
        QCOMPARE(int(r.enabledEstimators().size()), kEstimatorCount);
        const QJsonObject report = buildReportJson(run.project, *run.experiment, *run.data, r);
        const QJsonObject overall = report.value(QStringLiteral("overall")).toObject();
        const QJsonArray segments = report.value(QStringLiteral("segments")).toArray();
        const QByteArray csv = pointsCsv(r);
        const QStringList header = csvHeader(csv);
        const QList<QByteArray> rows = csv.split('\n');
        const std::vector<CdfCurve> curves = cdfCurves(r, cdfOptionsFor(run.project));

        for (const EstimatorInfo &e : estimators()) {
            const QString key = QLatin1String(e.key);
            // Outputs, and the overall statistics recomputed from them.
            std::vector<double> errors;
            int firstWithOutput = -1;
            for (std::size_t i = 0; i < r.points.size(); ++i) {
                const PointResult &p = r.points[i];
                if (const OptionalPoint &o = p.output(e.id)) {
                    errors.push_back(std::hypot(o->x() - p.truth.x(), o->y() - p.truth.y()));
                    if (e.input == EstimatorInput::Clean)
                        QVERIFY2(p.clean, qPrintable(key)); // a clean run never sees a glitch
                    if (e.segmentwise)
                        QVERIFY2(p.segment >= 0, qPrintable(key));
                    if (firstWithOutput < 0)
                        firstWithOutput = int(i);
                }
            }
            QVERIFY2(errors.size() > 50, qPrintable(key));
            const RunOutput &out = r.run(e.id);
            QVERIFY(out.enabled);
            QCOMPARE(out.estimator, e.id);
            QCOMPARE(out.stats.n, int(errors.size()));
            QCOMPARE(int(out.cdf.x.size()), int(errors.size()));
            double sum = 0;
            for (double x : errors)
                sum += x;
            QVERIFY2(std::abs(out.stats.mean - sum / double(errors.size())) < 1e-9, qPrintable(key));
            QVERIFY(std::abs(out.stats.max - *std::max_element(errors.begin(), errors.end())) < 1e-9);

            // Per segment: the segment's points with an output.
            int segmentTotal = 0;
            for (const SegmentResult &s : r.segments) {
                int n = 0;
                for (int i = s.firstPoint; s.firstPoint >= 0 && i <= s.lastPoint; ++i)
                    n += r.points[std::size_t(i)].output(e.id) ? 1 : 0;
                QCOMPARE(s.statistics(e.id).n, n);
                segmentTotal += n;
            }
            if (e.segmentwise)
                QCOMPARE(segmentTotal, out.stats.n);
            else
                QVERIFY(segmentTotal <= out.stats.n);

            // The comparison: RF over exactly the same points.
            const Comparison *c = r.comparison(QLatin1String(e.comparisonKey));
            QVERIFY2(c, qPrintable(key));
            QCOMPARE(c->id, e.id);
            QCOMPARE(c->rf.n, out.stats.n);
            QCOMPARE(c->estimator.mean, out.stats.mean);

            // report.json: overall, every segment, and the comparison.
            QCOMPARE(overall.value(key).toObject().value(QStringLiteral("n")).toInt(), out.stats.n);
            for (qsizetype i = 0; e.segmentKey && i < segments.size(); ++i)
                QCOMPARE(segments[i]
                             .toObject()
                             .value(QLatin1String(e.segmentKey))
                             .toObject()
                             .value(QStringLiteral("n"))
                             .toInt(),
                    r.segments[std::size_t(i)].statistics(e.id).n);
            QVERIFY(overall.value(QStringLiteral("compared"))
                        .toObject()
                        .contains(QLatin1String(e.comparisonKey)));

            // points.csv: three columns, filled exactly where there is an output.
            const qsizetype xColumn = header.indexOf(key + QStringLiteral("_x_m"));
            QVERIFY2(xColumn > 0, qPrintable(key));
            QCOMPARE(header[xColumn + 1], key + QStringLiteral("_y_m"));
            QCOMPARE(header[xColumn + 2], key + QStringLiteral("_err_m"));
            int filled = 0;
            for (qsizetype row = 1; row < rows.size(); ++row)
                if (!rows[row].isEmpty() && !rows[row].split(',')[xColumn].isEmpty())
                    ++filled;
            QCOMPARE(filled, out.stats.n);

            // The CDF figure and the hover read-out.
            QVERIFY2(hasCurve(curves, e.curveName), e.curveName);
            QVERIFY2(pointToolTip(run, firstWithOutput).contains(estimatorLabel(e.id)), qPrintable(key));
        }
    }

    void aDisabledEstimatorReachesNone()
    {
        const AnalysisRun run = demoRun(false);
        const AnalysisResult &r = run.result;
        const std::vector<Estimator> enabled { Estimator::EkfRaw, Estimator::EkfClean };
        QCOMPARE(r.enabledEstimators(), enabled);
        const QJsonObject report = buildReportJson(run.project, *run.experiment, *run.data, r);
        const QJsonObject overall = report.value(QStringLiteral("overall")).toObject();
        const QStringList header = csvHeader(pointsCsv(r));
        QCOMPARE(header.size(), 18); // exactly DESIGN §9's columns
        const std::vector<CdfCurve> curves = cdfCurves(r, cdfOptionsFor(run.project));
        for (const EstimatorInfo &e : estimators()) {
            const bool on = estimatorEnabled(e.id, run.project.filter);
            QCOMPARE(on, e.method == EstimatorMethod::Ekf);
            QCOMPARE(r.run(e.id).enabled, on);
            QCOMPARE(overall.contains(QLatin1String(e.key)), on);
            QCOMPARE(bool(r.comparison(QLatin1String(e.comparisonKey))), on);
            QCOMPARE(hasCurve(curves, e.curveName), on);
            QCOMPARE(header.contains(QLatin1String(e.key) + QStringLiteral("_x_m")), on);
            if (!on)
                for (const PointResult &p : r.points)
                    QVERIFY(!p.output(e.id));
        }
    }

    // The stages analyze() is made of, called one by one, give what analyze() gives.
    void theStagesComposeToAnalyze()
    {
        const AnalysisRun run = demoRun(true);
        AnalysisResult staged;
        staged.points = buildPoints(*run.data, run.project);
        for (const PointResult &p : staged.points)
            for (const EstimatorInfo &e : estimators())
                QVERIFY(!p.output(e.id)); // no estimator has run yet
        filterSegments(*run.data, run.project, staged);
        runImmOverFlight(run.project, staged);
        summarize(run.project, staged);
        QCOMPARE(staged.points.size(), run.result.points.size());
        for (const EstimatorInfo &e : estimators()) {
            QCOMPARE(staged.run(e.id).stats.n, run.result.run(e.id).stats.n);
            QCOMPARE(staged.run(e.id).stats.mean, run.result.run(e.id).stats.mean);
        }
        QCOMPARE(staged.compared.size(), run.result.compared.size());
    }
};

QTEST_MAIN(TestEstimators)
#include "tst_estimators.moc"
