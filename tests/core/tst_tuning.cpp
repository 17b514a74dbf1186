// Covariance tuning (issue #15): the innovation likelihood recovers a simulated q (and r) within a
// factor of 2 from a start 30× off; the likelihood of the filter equals an independent Kalman
// filter's, computed here from P⁻ and R directly; the oracle lowers the demo's EKF clean mean error;
// bounds, too few points (fewer than 2 + 5 per fitted value) and excluded segments are handled.

#include "analysis/analysisrun.h"
#include "analysis/tuning.h"

#include <QTest>

#include <Eigen/Dense>

#include <cmath>
#include <random>

using namespace skytrace;

namespace {

// A CV flight at 1 Hz with continuous white-acceleration noise of PSD q per axis (L&J eq. 17:
// Q = q [T³/3 T²/2; T²/2 T]), measured with variance r per axis.
std::vector<Measurement> simulateCv(
    double q, double r, int n, unsigned seed, std::vector<Eigen::Vector2d> *truth = nullptr)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    const double T = 1.0;
    Eigen::Matrix2d Q;
    Q << T * T * T / 3, T * T / 2, T * T / 2, T;
    const Eigen::Matrix2d L = Eigen::Matrix2d(q * Q).llt().matrixL();
    Eigen::Vector2d sx(0.0, 8.0), sy(0.0, -3.0); // (position, velocity) per axis
    Eigen::Matrix2d F;
    F << 1, T, 0, 1;
    std::vector<Measurement> z;
    for (int k = 0; k < n; ++k) {
        if (k > 0) {
            sx = F * sx + L * Eigen::Vector2d(unit(rng), unit(rng));
            sy = F * sy + L * Eigen::Vector2d(unit(rng), unit(rng));
        }
        z.push_back(
            { k * T, Eigen::Vector2d(sx(0) + std::sqrt(r) * unit(rng), sy(0) + std::sqrt(r) * unit(rng)) });
        if (truth)
            truth->push_back(Eigen::Vector2d(sx(0), sy(0)));
    }
    return z;
}

FilterSettings cvSettings(double q, double r)
{
    FilterSettings s;
    s.model = MotionModel::CV;
    s.q = { q, q, 0.01 };
    s.r = { r, r };
    return s;
}

// ½ Σ (νᵀS⁻¹ν + ln det S) of a plain linear CV Kalman filter written out here (x then y, 4 states),
// skipping the first `burnIn` updates: the reference for the filter's reconstructed likelihood.
double referenceNll(std::span<const Measurement> z, const FilterSettings &s, int burnIn)
{
    Eigen::Vector4d x(z[0].z.x(), z[0].z.y(), 0, 0);
    const Eigen::Matrix2d R = Eigen::Vector2d(s.r.rx, s.r.ry).asDiagonal();
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    P(0, 0) = s.r.rx;
    P(1, 1) = s.r.ry;
    P(2, 2) = P(3, 3) = s.init.sigmaV * s.init.sigmaV;
    double nll = 0.0;
    for (std::size_t k = 1; k < z.size(); ++k) {
        const double T = z[k].t - z[k - 1].t;
        Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
        F(0, 2) = F(1, 3) = T;
        Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
        const double qs[2] = { s.q.qx, s.q.qy };
        for (int a = 0; a < 2; ++a) {
            Q(a, a) = qs[a] * T * T * T / 3;
            Q(a, a + 2) = Q(a + 2, a) = qs[a] * T * T / 2;
            Q(a + 2, a + 2) = qs[a] * T;
        }
        x = F * x;
        P = F * P * F.transpose() + Q;
        const Eigen::Vector2d nu = z[k].z - x.head<2>();
        const Eigen::Matrix2d S = P.topLeftCorner<2, 2>() + R;
        if (int(k) > burnIn)
            nll += 0.5 * (nu.dot(S.ldlt().solve(nu)) + std::log(S.determinant()));
        const Eigen::Matrix<double, 4, 2> K = P.leftCols<2>() * S.inverse();
        x += K * nu;
        P = P - K * P.topRows<2>();
    }
    return nll;
}

} // namespace

class TestTuning : public QObject
{
    Q_OBJECT

private slots:
    void likelihoodMatchesAnIndependentFilter()
    {
        const auto z = simulateCv(0.5, 25.0, 300, 3);
        for (double q : { 0.05, 0.5, 5.0 }) {
            const FilterSettings s = cvSettings(q, 25.0);
            const double ours = tuningObjective(TuningObjective::InnovationLikelihood, z, {}, s);
            const double reference = referenceNll(z, s, 2);
            QVERIFY2(std::abs(ours - reference) <= 1e-6 * std::abs(reference),
                qPrintable(QStringLiteral("q %1: %2 vs %3")
                               .arg(q)
                               .arg(ours, 0, 'g', 12)
                               .arg(reference, 0, 'g', 12)));
        }
    }

    void likelihoodRecoversTheSimulatedQ_data()
    {
        QTest::addColumn<unsigned>("seed");
        QTest::addColumn<double>("startFactor");
        for (unsigned seed = 1; seed <= 6; ++seed)
            QTest::addRow("seed %u, start 30x", seed) << seed << (seed % 2 ? 30.0 : 1.0 / 30.0);
    }

    void likelihoodRecoversTheSimulatedQ()
    {
        QFETCH(unsigned, seed);
        QFETCH(double, startFactor);
        const double q = 0.5, r = 25.0;
        const auto z = simulateCv(q, r, 2000, seed);
        TuningOptions options;
        options.objective = TuningObjective::InnovationLikelihood;
        const SegmentTuning fit = tuneFilter(z, {}, cvSettings(q * startFactor, r), options);
        QVERIFY2(fit.tuned(), qPrintable(fit.problem));
        QVERIFY(fit.after < fit.before);
        for (double fitted : { fit.q.qx, fit.q.qy })
            QVERIFY2(fitted > q / 2 && fitted < q * 2,
                qPrintable(QStringLiteral("q %1 fitted, %2 simulated").arg(fitted).arg(q)));
        QCOMPARE(fit.r.rx, r); // not tuned
    }

    void likelihoodRecoversQAndRTogether()
    {
        const double q = 2.0, r = 16.0;
        const auto z = simulateCv(q, r, 3000, 11);
        TuningOptions options;
        options.objective = TuningObjective::InnovationLikelihood;
        options.tuneR = true;
        const SegmentTuning fit = tuneFilter(z, {}, cvSettings(q * 30, r / 4), options);
        QVERIFY2(fit.tuned(), qPrintable(fit.problem));
        for (double fitted : { fit.q.qx, fit.q.qy })
            QVERIFY2(fitted > q / 2 && fitted < q * 2, qPrintable(QString::number(fitted)));
        for (double fitted : { fit.r.rx, fit.r.ry })
            QVERIFY2(fitted > r / 2 && fitted < r * 2, qPrintable(QString::number(fitted)));
    }

    // One q for many runs (leave-one-flight-out, docs/campaigns.md): three CV runs of one simulated
    // q, of different lengths and starts, fitted together by the likelihood, recover it; the
    // objective reached is the sum of the runs' own likelihoods at the fitted values, computed run by
    // run (and the oracle's is the mean over all their points); a run's own r stays its own.
    void seriesAreFittedTogether()
    {
        const double q = 0.5, r = 25.0;
        std::vector<TuningSeries> series(3);
        const int lengths[] = { 300, 700, 1000 };
        const double starts[] = { 10.0, 0.05, 3.0 }; // each run's own start, far from q
        for (std::size_t i = 0; i < series.size(); ++i) {
            series[i].z = simulateCv(q, r, lengths[i], unsigned(20 + i), &series[i].truth);
            series[i].start = cvSettings(starts[i], r);
        }
        series[2].start.r = { 2 * r, 2 * r }; // r not tuned: its own
        const std::vector<const TuningSeries *> all { &series[0], &series[1], &series[2] };
        TuningOptions options;
        options.objective = TuningObjective::InnovationLikelihood;
        const SegmentTuning fit = tuneSeries(all, options);
        QVERIFY2(fit.tuned() && fit.fitted, qPrintable(fit.problem));
        QCOMPARE(fit.points, 2000);
        QCOMPARE(fit.series, 3);
        QCOMPARE(fit.parameters, 2);
        for (double fitted : { fit.q.qx, fit.q.qy })
            QVERIFY2(fitted > q / 2 && fitted < q * 2, qPrintable(QString::number(fitted)));
        double sumAfter = 0.0, sumBefore = 0.0;
        for (const TuningSeries &s : series) {
            FilterSettings at = s.start;
            at.q = fit.q;
            sumAfter += referenceNll(s.z, at, kTuningBurnIn);
            sumBefore += referenceNll(s.z, s.start, kTuningBurnIn);
        }
        QVERIFY2(std::abs(fit.after - sumAfter) <= 1e-6 * std::abs(sumAfter),
            qPrintable(QStringLiteral("%1 vs %2").arg(fit.after, 0, 'g', 12).arg(sumAfter, 0, 'g', 12)));
        QVERIFY(std::abs(fit.before - sumBefore) <= 1e-6 * std::abs(sumBefore));
        QVERIFY(fit.after < fit.before);

        // The oracle: the mean error over all 2000 points, not the mean of the runs' means.
        options.objective = TuningObjective::Oracle;
        const SegmentTuning oracle = tuneSeries(all, options);
        QVERIFY2(oracle.tuned() && oracle.fitted, qPrintable(oracle.problem));
        double errors = 0.0;
        for (const TuningSeries &s : series) {
            FilterSettings at = s.start;
            at.q = oracle.q;
            errors += double(s.z.size()) * tuningObjective(TuningObjective::Oracle, s.z, s.truth, at);
        }
        QVERIFY(std::abs(oracle.after - errors / 2000.0) <= 1e-9 * oracle.after);

        // Too few points over all the runs: the reason, nothing fitted; an empty list likewise.
        std::vector<TuningSeries> shortOnes(2);
        for (std::size_t i = 0; i < 2; ++i) {
            shortOnes[i].z = simulateCv(q, r, 5, unsigned(40 + i), &shortOnes[i].truth);
            shortOnes[i].start = cvSettings(q, r);
        }
        const std::vector<const TuningSeries *> few { &shortOnes[0], &shortOnes[1] };
        const SegmentTuning none = tuneSeries(few, options);
        QVERIFY(!none.tuned() && !none.fitted);
        QVERIFY2(none.problem.contains(QStringLiteral("10 points; at least 12")), qPrintable(none.problem));
        QVERIFY(!tuneSeries({}, options).tuned());
    }

    void oracleBeatsAWrongStartAndStaysInBounds()
    {
        std::vector<Eigen::Vector2d> truth;
        const auto z = simulateCv(0.5, 25.0, 400, 5, &truth);
        TuningOptions options;
        options.rangeDecades = 1.0;
        const FilterSettings start = cvSettings(500.0, 25.0); // far too loose: follows the noise
        const SegmentTuning fit = tuneFilter(z, truth, start, options);
        QVERIFY2(fit.tuned(), qPrintable(fit.problem));
        QVERIFY2(fit.after < 0.9 * fit.before,
            qPrintable(QStringLiteral("%1 -> %2").arg(fit.before).arg(fit.after)));
        FilterSettings fitted = start;
        fitted.q = fit.q;
        const double check
            = tuningObjective(TuningObjective::Oracle, z, truth, fitted); // what "after" claims
        QVERIFY(std::abs(check - fit.after) <= 1e-12 * fit.after);
        for (double fitted : { fit.q.qx, fit.q.qy })
            QVERIFY(fitted >= 50.0 * (1 - 1e-9) && fitted <= 5000.0 * (1 + 1e-9)); // one decade around 500
    }

    // A fit never leaves the ranges the project file accepts (else a tuned project would not load):
    // on a straight flight the oracle wants q ever smaller, from a start already near the floor.
    void fitStaysWithinTheKeyRanges()
    {
        std::vector<Eigen::Vector2d> truth;
        const auto z = simulateCv(1e-16, 25.0, 200, 9, &truth);
        TuningOptions options;
        options.rangeDecades = 3.0;
        const SegmentTuning fit = tuneFilter(z, truth, cvSettings(1e-11, 25.0), options);
        QVERIFY2(fit.tuned(), qPrintable(fit.problem));
        qInfo("fitted q %g, %g", fit.q.qx, fit.q.qy);
        FilterSettings fitted = cvSettings(1.0, 25.0);
        fitted.q = fit.q;
        QVERIFY2(!validate(fitted), qPrintable(validate(fitted).value_or(QString())));
    }

    // The minimum is 2 + 5 per fitted value (tuning.h): one point fewer is refused with the reason,
    // the start values kept; the minimum itself is tuned (issue #28 item 3).
    void tooFewPointsAreRefusedWithTheReason_data()
    {
        QTest::addColumn<int>("model");
        QTest::addColumn<bool>("tuneR");
        QTest::addColumn<int>("parameters");
        QTest::addColumn<int>("minimum");
        QTest::addRow("CV q") << int(MotionModel::CV) << false << 2 << 12;
        QTest::addRow("CV q, r") << int(MotionModel::CV) << true << 4 << 22;
        QTest::addRow("CA q, r") << int(MotionModel::CA) << true << 4 << 22;
        QTest::addRow("CT q") << int(MotionModel::CT) << false << 3 << 17;
        QTest::addRow("CT q, r") << int(MotionModel::CT) << true << 5 << 27;
    }

    void tooFewPointsAreRefusedWithTheReason()
    {
        QFETCH(int, model);
        QFETCH(bool, tuneR);
        QFETCH(int, parameters);
        QFETCH(int, minimum);
        QCOMPARE(tunedParameters(MotionModel(model), tuneR), parameters);
        QCOMPARE(minimumTuningPoints(parameters), minimum);
        FilterSettings start = cvSettings(0.5, 25.0);
        start.model = MotionModel(model);
        for (const TuningObjective objective :
            { TuningObjective::Oracle, TuningObjective::InnovationLikelihood }) {
            TuningOptions options;
            options.objective = objective;
            options.tuneR = tuneR;
            std::vector<Eigen::Vector2d> truth;
            const auto z = simulateCv(0.5, 25.0, minimum, 1, &truth);
            const auto few = std::span(z).first(std::size_t(minimum - 1));
            const SegmentTuning refused
                = tuneFilter(few, std::span(truth).first(std::size_t(minimum - 1)), start, options);
            QVERIFY(!refused.tuned());
            QVERIFY(refused.tooFewPoints());
            QCOMPARE(refused.points, minimum - 1);
            QCOMPARE(refused.parameters, parameters);
            QCOMPARE(refused.problem,
                QStringLiteral("%1 points; at least %2 are needed to tune %3 parameters")
                    .arg(minimum - 1)
                    .arg(minimum)
                    .arg(parameters));
            QCOMPARE(refused.q.qx, 0.5); // the start values
            QCOMPARE(refused.r.rx, 25.0);
            QCOMPARE(refused.evaluations, 0);
            const SegmentTuning fit = tuneFilter(z, truth, start, options);
            QVERIFY2(fit.tuned(), qPrintable(fit.problem));
            QVERIFY(!fit.tooFewPoints());
        }
    }

    // Why the minimum: on a handful of points the likelihood with r ran away (r 100× down or q 100×
    // up: the filter follows the points; 69 % of the fits on 4 points before the minimum, tuning.h),
    // on the minimum it does not. Simulated CV at 1 Hz, q 0.5 m²/s³, r 25 m², started 3× off.
    void fewPointsRunAwayTheMinimumDoesNot()
    {
        const double q = 0.5, r = 25.0;
        const auto runaways = [&](int n) {
            int count = 0;
            for (unsigned seed = 1; seed <= 100; ++seed) {
                const auto z = simulateCv(q, r, n, seed);
                TuningOptions options;
                options.objective = TuningObjective::InnovationLikelihood;
                options.tuneR = true;
                const FilterSettings start = cvSettings(q * 3, r / 3);
                const SegmentTuning fit = tuneFilter(z, {}, start, options);
                if (!fit.tuned())
                    return -1;
                const bool away = fit.q.qx > 100 * start.q.qx || fit.q.qy > 100 * start.q.qy
                    || fit.r.rx < start.r.rx / 100 || fit.r.ry < start.r.ry / 100;
                count += away ? 1 : 0;
            }
            return count;
        };
        const int minimum = minimumTuningPoints(tunedParameters(MotionModel::CV, true));
        const int atMinimum = runaways(minimum);
        qInfo("runaway fits of 100: %d on %d points", atMinimum, minimum);
        QVERIFY2(atMinimum >= 0 && atMinimum <= 2, qPrintable(QString::number(atMinimum)));
        QCOMPARE(runaways(4), -1); // refused, not fitted
    }

    // On the demo: every filtered segment with enough clean points tuned by the oracle, applied,
    // rerun. The EKF clean mean over the same points goes down; excluded segments and those with too
    // few points (S3, S4, S6, S10: 4–11 of the 12 or 17 needed) stay untouched, with the reason.
    void oracleLowersTheDemoCleanMean()
    {
        auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
        QVERIFY(project);
        auto run = runAnalysis(*project);
        QVERIFY(run);
        const auto fits = tuneSegments(*run->data, *project, {});
        QCOMPARE(fits.size(), project->segments.size());
        Project tuned = *project;
        int tunedCount = 0, tooFew = 0;
        for (const SegmentTuning &fit : fits) {
            const Segment &seg = project->segments[std::size_t(fit.segment)];
            if (!toMotionModel(seg.model)) {
                QVERIFY(!fit.tuned());
                continue;
            }
            const int needed = minimumTuningPoints(tunedParameters(*toMotionModel(seg.model), false));
            QCOMPARE(fit.tooFewPoints(), fit.points < needed);
            if (fit.points < needed) {
                QVERIFY(!fit.tuned());
                ++tooFew;
                continue;
            }
            QVERIFY2(fit.tuned(), qPrintable(seg.name + QStringLiteral(": ") + fit.problem));
            QVERIFY(fit.after <= fit.before);
            tuned.segments[std::size_t(fit.segment)] = fit.apply(seg, false);
            ++tunedCount;
        }
        QVERIFY(tunedCount > 0);
        QVERIFY(tooFew > 0);
        const AnalysisResult after = analyze(*run->data, tuned);
        const double meanBefore = run->result.run(Estimator::EkfClean).stats.mean;
        const double meanAfter = after.run(Estimator::EkfClean).stats.mean;
        QCOMPARE(after.run(Estimator::EkfClean).stats.n,
            run->result.run(Estimator::EkfClean).stats.n); // the same points
        qInfo("demo EKF clean mean: %.3f m with the defaults, %.3f m tuned (%.1f %%), %d segments "
              "tuned, %d with too few points",
            meanBefore, meanAfter, 100.0 * (meanAfter - meanBefore) / meanBefore, tunedCount, tooFew);
        QVERIFY(meanAfter < meanBefore);
    }
};

QTEST_GUILESS_MAIN(TestTuning)
#include "tst_tuning.moc"
