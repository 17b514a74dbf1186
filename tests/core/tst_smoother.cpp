// The RTS smoother of runSegmentFilter: against the batch maximum-a-posteriori solution of the whole
// segment (one big linear least-squares problem, solved densely here), better than the filter on
// simulated CV data, equal to it at the last point and at the end of each chain before a
// re-initialisation.

#include "tracking/segmentfilter.h"

#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <random>

using namespace skytrace;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

Eigen::Matrix4d cvF(double T)
{
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = F(1, 3) = T;
    return F;
}

// Continuous white-acceleration Q (DESIGN §6), written out independently.
Eigen::Matrix4d cvQ(double T, double qx, double qy)
{
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    const double q[2] = { qx, qy };
    for (int i = 0; i < 2; ++i) {
        Q(i, i) = q[i] * T * T * T / 3;
        Q(i, i + 2) = Q(i + 2, i) = q[i] * T * T / 2;
        Q(i + 2, i + 2) = q[i] * T;
    }
    return Q;
}

struct Run
{
    std::vector<Measurement> meas;
    std::vector<Eigen::Vector4d> truth;
};

// CV truth with process noise drawn from Q(T) itself, measured with R = diag(r, r).
Run simulateCv(std::mt19937_64 &rng, int n, double q, double r)
{
    std::uniform_real_distribution<double> dt(0.5, 1.5);
    std::normal_distribution<double> g(0, 1);
    Run run;
    Eigen::Vector4d s(0, 0, 10 * g(rng), 10 * g(rng));
    double t = 0;
    for (int k = 0; k < n; ++k) {
        if (k > 0) {
            const double T = dt(rng);
            t += T;
            const Eigen::Matrix4d L = cvQ(T, q, q).llt().matrixL();
            s = cvF(T) * s + L * Eigen::Vector4d(g(rng), g(rng), g(rng), g(rng));
        }
        run.truth.push_back(s);
        run.meas.push_back({ t, s.head<2>() + std::sqrt(r) * Eigen::Vector2d(g(rng), g(rng)) });
    }
    return run;
}

} // namespace

class TestSmoother : public QObject
{
    Q_OBJECT
private slots:
    // The smoothed means and covariances are the posterior of all of the segment's data: the solution
    // and the inverse normal matrix of the stacked problem
    //   min |s₀ − m₀|²_P₀⁻¹ + Σ |s_k − F_k s_k−1|²_Q_k⁻¹ + Σ_{k≥1} |z_k − H s_k|²_R⁻¹
    // (m₀ = [z₀, 0, 0]; z₀ enters only as the prior mean, as in the filter's initialisation).
    void matchesBatchSolution()
    {
        std::mt19937_64 rng(99);
        const int n = 40;
        const double q = 0.7, r = 20;
        const Run run = simulateCv(rng, n, q, r);
        FilterSettings settings;
        settings.model = MotionModel::CV;
        settings.q = { q, q, 0.01 };
        settings.r = { r, r };
        settings.smoother = true;
        std::vector<FilterPoint> filtered, smoothed;
        runSegmentFilter(run.meas, settings, filtered, &smoothed);
        QCOMPARE(smoothed.size(), std::size_t(n));

        const int dim = 4 * n;
        MatrixXd J = MatrixXd::Zero(dim, dim);
        VectorXd b = VectorXd::Zero(dim);
        const Eigen::Vector4d P0(r, r, 100, 100);
        const Eigen::Vector4d m0(run.meas[0].z.x(), run.meas[0].z.y(), 0, 0);
        J.topLeftCorner(4, 4) += P0.cwiseInverse().asDiagonal();
        b.head(4) += P0.cwiseInverse().cwiseProduct(m0);
        for (int k = 1; k < n; ++k) {
            const double T = run.meas[k].t - run.meas[k - 1].t;
            const Eigen::Matrix4d Qi = cvQ(T, q, q).inverse();
            MatrixXd A = MatrixXd::Zero(4, dim); // s_k − F s_k−1
            A.block(0, 4 * k, 4, 4) = Eigen::Matrix4d::Identity();
            A.block(0, 4 * (k - 1), 4, 4) = -cvF(T);
            J += A.transpose() * Qi * A;
            J(4 * k, 4 * k) += 1 / r;
            J(4 * k + 1, 4 * k + 1) += 1 / r;
            b(4 * k) += run.meas[k].z.x() / r;
            b(4 * k + 1) += run.meas[k].z.y() / r;
        }
        const Eigen::LDLT<MatrixXd> ldlt(J);
        const VectorXd x = ldlt.solve(b);
        const MatrixXd cov = ldlt.solve(MatrixXd::Identity(dim, dim));
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector4d mean = x.segment(4 * k, 4);
            const Eigen::Matrix4d P = cov.block(4 * k, 4 * k, 4, 4);
            QVERIFY2((smoothed[k].state.head<4>() - mean).cwiseAbs().maxCoeff() < 1e-7,
                qPrintable(QStringLiteral("mean at k=%1").arg(k)));
            const Eigen::Matrix4d Ps = smoothed[k].covariance.topLeftCorner<4, 4>();
            QVERIFY2((Ps - P).cwiseAbs().maxCoeff() < 1e-7 * P.cwiseAbs().maxCoeff(),
                qPrintable(QStringLiteral("covariance at k=%1").arg(k)));
        }
    }

    // Over 200 simulated CV segments the smoothed track has a lower position RMSE than the filtered
    // one, and the two agree exactly at each segment's last point.
    void beatsFilterAndMeetsItAtTheEnd()
    {
        std::mt19937_64 rng(5);
        FilterSettings settings;
        settings.model = MotionModel::CV;
        settings.q = { 0.5, 0.5, 0.01 };
        settings.r = { 50, 50 };
        settings.smoother = true;
        std::vector<FilterPoint> filtered, smoothed;
        double sseFiltered = 0, sseSmoothed = 0;
        int better = 0, points = 0;
        const int runs = 200;
        for (int i = 0; i < runs; ++i) {
            const Run run = simulateCv(rng, 60, 0.5, 50);
            runSegmentFilter(run.meas, settings, filtered, &smoothed);
            double f = 0, s = 0;
            for (std::size_t k = 0; k < run.meas.size(); ++k) {
                f += (filtered[k].position() - run.truth[k].head<2>()).squaredNorm();
                s += (smoothed[k].position() - run.truth[k].head<2>()).squaredNorm();
            }
            sseFiltered += f;
            sseSmoothed += s;
            better += s < f;
            points += int(run.meas.size());
            QCOMPARE(smoothed.back().state, filtered.back().state);
            QCOMPARE(smoothed.back().covariance, filtered.back().covariance);
        }
        const double rmseF = std::sqrt(sseFiltered / points), rmseS = std::sqrt(sseSmoothed / points);
        qInfo("position RMSE over %d CV runs: filter %.3f m, smoother %.3f m; smoother better in %d runs",
            runs, rmseF, rmseS, better);
        QVERIFY(rmseS < 0.9 * rmseF);
        QVERIFY(better > runs * 3 / 4);
    }

    // A re-initialisation cuts the segment into independent chains: the point just before it keeps its
    // filtered estimate, and the flags of the forward run are carried over.
    void restartsAtReinitialisation()
    {
        std::mt19937_64 rng(11);
        Run run = simulateCv(rng, 30, 0.5, 25);
        for (int k = 15; k < 30; ++k)
            run.meas[k].z += Eigen::Vector2d(500, 0); // the emitter jumps away for good
        FilterSettings settings;
        settings.model = MotionModel::CV;
        settings.q = { 0.5, 0.5, 0.01 };
        settings.r = { 25, 25 };
        settings.gating.enabled = true;
        settings.smoother = true;
        std::vector<FilterPoint> filtered, smoothed;
        runSegmentFilter(run.meas, settings, filtered, &smoothed);
        int reinit = -1;
        for (int k = 0; k < 30; ++k) {
            QCOMPARE(smoothed[k].gated, filtered[k].gated);
            QCOMPARE(smoothed[k].reinitialized, filtered[k].reinitialized);
            if (filtered[k].reinitialized && reinit < 0)
                reinit = k;
        }
        // 15 is refused; 16 is refused too and agrees with 15 (the emitter is elsewhere, not a glitch):
        // the filter starts over at 16.
        QCOMPARE(reinit, 16);
        QCOMPARE(smoothed[reinit - 1].state, filtered[reinit - 1].state);
        QCOMPARE(smoothed[reinit - 1].covariance, filtered[reinit - 1].covariance);
        // ... while earlier points of the first chain are smoothed.
        QVERIFY(smoothed[5].state != filtered[5].state);

        // Without the option the smoothed output is cleared.
        settings.smoother = false;
        runSegmentFilter(run.meas, settings, filtered, &smoothed);
        QVERIFY(smoothed.empty());
    }
};

QTEST_GUILESS_MAIN(TestSmoother)
#include "tst_smoother.moc"
