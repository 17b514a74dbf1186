// Tests of StatisticsModel: one row per filtered segment plus the overall rows, the numbers of each
// cell against the ErrorStatistics they come from, the "lower value" flag against a direct
// comparison, and the model contract through resets and in-place updates.

#include "tablemodels/statisticsmodel.h"

#include <QAbstractItemModelTester>
#include <QtTest>

#include <cmath>

using namespace skytrace;

namespace {

ErrorStatistics stats(int n, double min, double max, double mean, double std, double rmse)
{
    ErrorStatistics s;
    s.n = n;
    s.min = min;
    s.max = max;
    s.mean = mean;
    s.std = std;
    s.rmse = rmse;
    return s;
}

SegmentResult segment(const QString &name, SegmentModel model, int n, ErrorStatistics rf, ErrorStatistics ekf)
{
    SegmentResult sr;
    sr.segment.name = name;
    sr.segment.model = model;
    sr.model = model;
    sr.n = n;
    sr.rfClean = rf;
    sr.statistics(Estimator::EkfClean) = ekf;
    return sr;
}

std::shared_ptr<AnalysisResult> sampleResult()
{
    auto r = std::make_shared<AnalysisResult>();
    r->segments.push_back(segment(QStringLiteral("take-off"), SegmentModel::Excluded, 12, {}, {}));
    r->segments.push_back(segment(
        QStringLiteral("S1"), MotionModel::CT, 20, stats(20, 1, 30, 9, 5, 10), stats(20, 2, 20, 7, 6, 8)));
    r->segments.push_back(segment(QStringLiteral("S2"), MotionModel::CV, 15, stats(15, 0.5, 25, 8, 4, 9),
        stats(15, 0.4, 28, 8.5, 3, 9.5)));
    r->segments.push_back(segment(QStringLiteral("empty"), MotionModel::CV, 0, {}, {}));
    r->rfClean = stats(35, 0.5, 30, 8.6, 4.6, 9.6);
    r->run(Estimator::EkfClean).stats = stats(35, 0.4, 28, 7.6, 4.8, 8.6);
    r->rfRaw = stats(48, 0.5, 170, 22, 32, 37); // every paired point: take-off included
    r->run(Estimator::EkfRaw).stats = stats(40, 0.4, 90, 15, 20, 25);
    // The comparisons over the same points as the EKF.
    Comparison clean;
    clean.id = Estimator::EkfClean;
    clean.key = QStringLiteral("clean");
    clean.rf = r->rfClean;
    clean.estimator = r->run(Estimator::EkfClean).stats;
    Comparison raw;
    raw.id = Estimator::EkfRaw;
    raw.key = QStringLiteral("raw");
    raw.rf = stats(40, 0.5, 150, 20, 30, 35);
    raw.estimator = r->run(Estimator::EkfRaw).stats;
    r->compared = { clean, raw };
    r->rfClean = stats(44, 0.5, 31, 8.8, 4.7, 9.7); // every clean paired point
    return r;
}

} // namespace

class TestStatisticsModel : public QObject
{
    Q_OBJECT

private slots:
    void rowsAreFilteredSegmentsThenOverall()
    {
        StatisticsModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.setResult(sampleResult());
        // S1, S2, overall clean, overall raw (RF and EKF over the same points), then the paper's
        // RF-only rows over every paired point, with no EKF side.
        QCOMPARE(model.rowCount(), 6);
        QCOMPARE(model.data(model.index(0, StatisticsModel::SegmentColumn)).toString(), QStringLiteral("S1"));
        QCOMPARE(model.data(model.index(1, StatisticsModel::ModelColumn)).toString(), QStringLiteral("CV"));
        QCOMPARE(model.data(model.index(0, 0), StatisticsModel::SegmentIndexRole).toInt(), 1);
        QVERIFY(model.data(model.index(2, 0), StatisticsModel::OverallRowRole).toBool());
        QVERIFY(!model.data(model.index(1, 0), StatisticsModel::OverallRowRole).toBool());
        QCOMPARE(model.value(3, StatisticsModel::RfMaxColumn), 150.0);
        QCOMPARE(model.value(3, StatisticsModel::EkfMeanColumn), 15.0);
        QCOMPARE(model.value(3, StatisticsModel::NColumn), 40.0);
        QCOMPARE(model.value(5, StatisticsModel::RfMaxColumn), 170.0);
        QCOMPARE(model.value(5, StatisticsModel::NColumn), 48.0);
        QVERIFY(std::isnan(model.value(5, StatisticsModel::EkfMeanColumn)));
        QVERIFY(
            !model.data(model.index(5, StatisticsModel::RfMeanColumn), StatisticsModel::BetterRole).toBool());
        QCOMPARE(model.value(4, StatisticsModel::NColumn), 44.0);
        QVERIFY(model.data(model.index(4, 0)).toString().contains(QStringLiteral("all paired")));
        QCOMPARE(
            model.data(model.index(0, StatisticsModel::RfMeanColumn)).toString(), QStringLiteral("9.00"));
    }

    void divergedRunsAreMarked()
    {
        auto result = sampleResult();
        RunConsistency diverged;
        diverged.ran = true;
        diverged.lostTrack = { DivergenceReason::Speed, 33, 34, 46.2, 40 };
        diverged.outliers = 2;
        RunConsistency fine;
        fine.ran = true;
        fine.nisMean = 1.5;
        fine.nisOutside95 = 0.1;
        result->segments[1].consistencyClean = diverged; // S1: the run its row shows
        result->segments[1].consistencyRaw = fine;
        result->segments[2].consistencyRaw = diverged; // S2: only the raw run
        result->segments[2].consistencyClean = fine;
        result->divergedClean = 1;
        result->divergedRaw = 1;
        StatisticsModel model;
        model.setResult(result);
        using D = StatisticsModel::Divergence;
        const auto mark = [&](int row) {
            return D(model.data(model.index(row, 0), StatisticsModel::DivergedRole).toInt());
        };
        QCOMPARE(mark(0), D::ShownRun);
        QCOMPARE(mark(1), D::OtherRun);
        QCOMPARE(mark(2), D::ShownRun); // overall clean: one segment's clean run diverged
        QCOMPARE(mark(4), D::None); // RF only
        const QString tip = model.data(model.index(0, 3), Qt::ToolTipRole).toString();
        QVERIFY2(
            tip.contains(QStringLiteral("LOST TRACK — speed above 40 m/s from k = 34")), qPrintable(tip));
        QVERIFY(tip.contains(QStringLiteral("mean NIS 1.50")));
        QVERIFY(tip.contains(QStringLiteral("2 outlier")));
        // An inconsistent run is said so, and is not marked as lost.
        RunConsistency inconsistent = fine;
        inconsistent.inconsistent = { DivergenceReason::NisMeanHigh, -1, -1, 3.1, 2.4 };
        result->segments[2].consistencyClean = inconsistent;
        model.setResult(result);
        QCOMPARE(mark(1), D::OtherRun);
        const QString tip2 = model.data(model.index(1, 3), Qt::ToolTipRole).toString();
        QVERIFY2(tip2.contains(QStringLiteral("Clean run: inconsistent — mean NIS 3.10 > 2.40")),
            qPrintable(tip2));
        // The name stays the name: selection and lookups by name keep working.
        QCOMPARE(model.data(model.index(0, 0)).toString(), QStringLiteral("S1"));
    }

    void lowerValueIsFlagged()
    {
        StatisticsModel model;
        const auto result = sampleResult();
        model.setResult(result);
        const struct
        {
            int rfColumn;
            double ErrorStatistics::*member;
        } pairs[] = { { StatisticsModel::RfMinColumn, &ErrorStatistics::min },
            { StatisticsModel::RfMaxColumn, &ErrorStatistics::max },
            { StatisticsModel::RfMeanColumn, &ErrorStatistics::mean },
            { StatisticsModel::RfStdColumn, &ErrorStatistics::std },
            { StatisticsModel::RfRmseColumn, &ErrorStatistics::rmse } };
        const SegmentResult *rows[] = { &result->segments[1], &result->segments[2] };
        for (int row = 0; row < 2; ++row) {
            for (const auto &pair : pairs) {
                const double rf = rows[row]->rfClean.*pair.member;
                const double ekf = rows[row]->statistics(Estimator::EkfClean).*pair.member;
                QCOMPARE(model.value(row, pair.rfColumn), rf);
                QCOMPARE(model.value(row, pair.rfColumn + 1), ekf);
                QCOMPARE(model.data(model.index(row, pair.rfColumn), StatisticsModel::BetterRole).toBool(),
                    rf < ekf);
                QCOMPARE(
                    model.data(model.index(row, pair.rfColumn + 1), StatisticsModel::BetterRole).toBool(),
                    ekf < rf);
            }
        }
        QVERIFY(!model.data(model.index(0, StatisticsModel::SegmentColumn), StatisticsModel::BetterRole)
                     .toBool());
    }

    void updatesInPlaceOrResets()
    {
        StatisticsModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        auto result = sampleResult();
        model.setResult(result);
        QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        auto changedResult = std::make_shared<AnalysisResult>(*result);
        changedResult->segments[1].statistics(Estimator::EkfClean).mean = 1.0;
        model.setResult(changedResult);
        QCOMPARE(reset.size(), 0);
        QCOMPARE(changed.size(), 1);
        QCOMPARE(model.value(0, StatisticsModel::EkfMeanColumn), 1.0);
        changedResult = std::make_shared<AnalysisResult>(*changedResult);
        changedResult->segments.erase(changedResult->segments.begin() + 2);
        model.setResult(changedResult);
        QCOMPARE(reset.size(), 1);
        QCOMPARE(model.rowCount(), 5);
        model.setResult(nullptr);
        QCOMPARE(model.rowCount(), 0);
        QVERIFY(std::isnan(model.value(0, StatisticsModel::RfMinColumn)));
    }

    void missingStatisticsShowADash()
    {
        StatisticsModel model;
        auto result = sampleResult();
        result->segments[2].statistics(Estimator::EkfClean) = {}; // not filtered
        model.setResult(result);
        QCOMPARE(model.data(model.index(1, StatisticsModel::EkfMeanColumn)).toString(), QStringLiteral("–"));
        QVERIFY(
            !model.data(model.index(1, StatisticsModel::RfMeanColumn), StatisticsModel::BetterRole).toBool());
    }
};

QTEST_GUILESS_MAIN(TestStatisticsModel)
#include "tst_statisticsmodel.moc"
