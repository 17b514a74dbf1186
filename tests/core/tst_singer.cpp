// The Singer acceleration model (tracking/singermodel.h), added through the motion-model registry
// alone: its closed-form Q against an independent quadrature of the same integral and against the
// semigroup identity Q(T₁+T₂) = Φ(T₂) Q(T₁) Φ(T₂)ᵀ + Q(T₂), its limits (τ → ∞ is CA), the transition
// as a semigroup, a NEES test of the filter on simulated Singer motion with the true parameters, and
// the registry's plumbing (project file, validation, default noise from truth).

#include "project/project.h"
#include "tracking/consistency.h"
#include "tracking/modelregistry.h"
#include "tracking/noisedefaults.h"
#include "tracking/processnoiseblocks.h"
#include "tracking/segmentfilter.h"
#include "tracking/singermodel.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using namespace skytrace;
using tracking::SingerModel;

namespace {

// ∫₀ᵀ φ φᵀ by composite Simpson over 20 000 intervals, φ in long double straight from its definition
// (no series, no Gauss–Legendre): independent of the model's evaluation.
Eigen::Matrix3d simpsonNoise(double alpha, double T)
{
    const int n = 20000;
    const long double a = alpha, h = (long double)T / n;
    long double q[3][3] = {};
    for (int k = 0; k <= n; ++k) {
        const long double u = k * h, e = std::exp(-a * u);
        const long double phi[3] = { (a * u - 1 + e) / (a * a), (1 - e) / a, e };
        const long double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                q[r][c] += w * phi[r] * phi[c];
    }
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            out(r, c) = double(q[r][c] * h / 3);
    return out;
}

double maxRelative(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    double worst = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(a(r, c) - b(r, c)) / std::abs(b(r, c)));
    return worst;
}

} // namespace

class TestSinger : public QObject
{
    Q_OBJECT
private slots:
    void registryEntry()
    {
        const ModelInfo &m = modelInfo(MotionModel::Singer);
        QCOMPARE(QLatin1String(m.name), QLatin1String("Singer"));
        QCOMPARE(m.stateSize(), SingerModel::N);
        QVERIFY(m.has(kAx) && m.has(kAy) && !m.has(kOmega));
        QVERIFY(m.third && QLatin1String(m.third->key) == QLatin1String("tau"));
        QCOMPARE(parseMotionModel(QStringLiteral(" singer ")), std::optional(MotionModel::Singer));
        QCOMPARE(
            parseSegmentModel(QStringLiteral("Singer")), std::optional(SegmentModel(MotionModel::Singer)));
    }

    // Closed form (αT ≥ 0.5) and Gauss–Legendre (below) against Simpson, across six decades of αT.
    void noiseMatchesQuadrature_data()
    {
        QTest::addColumn<double>("alpha");
        QTest::addColumn<double>("T");
        for (double x : { 1e-4, 1e-2, 0.3, 0.499, 0.501, 1.0, 3.0, 10.0, 40.0 }) {
            QTest::addRow("aT=%g T=1", x) << x << 1.0;
            QTest::addRow("aT=%g T=7", x) << x / 7.0 << 7.0;
        }
    }
    void noiseMatchesQuadrature()
    {
        QFETCH(double, alpha);
        QFETCH(double, T);
        const double err = maxRelative(SingerModel::axisNoise(alpha, T), simpsonNoise(alpha, T));
        QVERIFY2(err < 1e-9, qPrintable(QString::number(err)));
    }

    // Q(T₁+T₂) = Φ(T₂) Q(T₁) Φ(T₂)ᵀ + Q(T₂), Φ(T₁+T₂) = Φ(T₂) Φ(T₁): also across the threshold (T₁ and T₂
    // in the quadrature regime, their sum in the closed form).
    void semigroup()
    {
        for (double alpha : { 0.05, 0.3, 2.0 }) {
            for (auto [t1, t2] : { std::pair { 0.7, 1.1 }, std::pair { 1.0, 1.0 }, std::pair { 0.2, 3.0 } }) {
                const Eigen::Matrix3d P2 = SingerModel::axisTransition(alpha, t2);
                const Eigen::Matrix3d lhs = SingerModel::axisNoise(alpha, t1 + t2);
                const Eigen::Matrix3d rhs = P2 * SingerModel::axisNoise(alpha, t1) * P2.transpose()
                    + SingerModel::axisNoise(alpha, t2);
                QVERIFY2(maxRelative(rhs, lhs) < 1e-11, qPrintable(QString::number(maxRelative(rhs, lhs))));
                const Eigen::Matrix3d F = SingerModel::axisTransition(alpha, t1 + t2);
                QVERIFY((F - P2 * SingerModel::axisTransition(alpha, t1)).cwiseAbs().maxCoeff() < 1e-13);
            }
        }
    }

    // τ → ∞ (α → 0): Φ and the unit-PSD integral become CA's (continuous white jerk); τ → 0 leaves
    // no acceleration (Φ's acceleration column vanishes).
    void limits()
    {
        const double T = 1.3;
        const Eigen::Matrix3d ca = tracking::accelerationNoiseBlock(T, NoiseConvention::Continuous);
        QVERIFY(maxRelative(SingerModel::axisNoise(1e-9, T), ca) < 1e-8);
        const Eigen::Matrix3d F = SingerModel::axisTransition(1e-9, T);
        QVERIFY(std::abs(F(0, 2) - T * T / 2) < 1e-9 && std::abs(F(1, 2) - T) < 1e-9);
        const Eigen::Matrix3d fast = SingerModel::axisTransition(1e3, T);
        QVERIFY(std::abs(fast(2, 2)) < 1e-300 && std::abs(fast(1, 2) - 1e-3) < 1e-12);
    }

    // The EKF with the true σ_m², τ and r on simulated Singer motion: mean NEES of the 6-D state within
    // the two-sided 99 % χ² bounds, and the position error below the measurement noise.
    void neesConsistent()
    {
        const double sigma2 = 0.5, tau = 8.0, r = 16.0, dt = 1.0;
        ProcessNoise q { sigma2, sigma2, tau };
        const SingerModel::Matrix Phi = SingerModel::F(dt, q);
        const Eigen::LLT<SingerModel::Matrix> llt(SingerModel::Q(dt, q, NoiseConvention::Continuous));
        const SingerModel::Matrix L = llt.matrixL();
        std::mt19937_64 rng(1234);
        std::normal_distribution<double> g(0, 1);
        FilterSettings settings;
        settings.model = MotionModel::Singer;
        settings.q = q;
        settings.r = { r, r };
        settings.init = { 10.0, std::sqrt(sigma2), 0.3 };
        QVERIFY(!validate(settings));
        const int runs = 200, steps = 60, skip = 10;
        double neesSum = 0, sse = 0;
        int count = 0;
        std::vector<Measurement> meas;
        std::vector<FilterPoint> out;
        for (int run = 0; run < runs; ++run) {
            SingerModel::State s;
            s << 0, 0, 5 * g(rng), 5 * g(rng), std::sqrt(sigma2) * g(rng), std::sqrt(sigma2) * g(rng);
            std::vector<SingerModel::State> truth;
            meas.clear();
            for (int k = 0; k < steps; ++k) {
                truth.push_back(s);
                meas.push_back(
                    { k * dt, Eigen::Vector2d(s(0) + std::sqrt(r) * g(rng), s(1) + std::sqrt(r) * g(rng)) });
                SingerModel::State w;
                for (int i = 0; i < 6; ++i)
                    w(i) = g(rng);
                s = Phi * s + L * w;
            }
            runSegmentFilter(meas, settings, out, nullptr);
            for (int k = skip; k < steps; ++k) {
                CommonState t = CommonState::Zero();
                t.head<6>() = truth[std::size_t(k)];
                neesSum += stateNees(t, out[std::size_t(k)], MotionModel::Singer);
                sse += (out[std::size_t(k)].position() - truth[std::size_t(k)].head<2>()).squaredNorm();
                ++count;
            }
        }
        const double mean = neesSum / count;
        // Mean of `count` χ²₆ values: 6 ± 2.58·sqrt(12/count) (count is large, normal approximation).
        const double half = 2.58 * std::sqrt(12.0 / count);
        qInfo("Singer NEES mean %.3f over %d points (99 %% bounds %.3f–%.3f); position RMSE %.2f m (σ_r %.1f "
              "m)",
            mean, count, 6 - half, 6 + half, std::sqrt(sse / count / 2), std::sqrt(r));
        // The points of one run are correlated, so the bounds are wider than for independent values; a
        // factor 2 keeps a consistent filter in and catches a wrong Q (σ_m² off by 2 moves the mean
        // by > 1).
        QVERIFY2(std::abs(mean - 6.0) < 2 * half, qPrintable(QString::number(mean)));
        QVERIFY(std::sqrt(sse / count / 2) < std::sqrt(r));
    }

    // Through the registry: the project file's "model": "Singer" with q {x, y, tau}, saved back with
    // its key; validation names the key; default noise from truth uses the acceleration variance.
    void projectAndDefaults()
    {
        const QByteArray json = R"({"skytrace": 1, "truth": {"path": "t.csv"}, "estimates": {"path": "e.csv"},
            "segments": [{"name": "S1", "start_s": 0, "end_s": 10, "model": "singer",
                          "q": {"x": 0.4, "y": 0.6, "tau": 15}}]})";
        const Expected<Project> p = parseProject(json, QStringLiteral("/tmp/x.skytrace.json"));
        QVERIFY2(p, p ? "" : qPrintable(p.error().toString()));
        QCOMPARE(p->segments.at(0).model, SegmentModel(MotionModel::Singer));
        QCOMPARE(p->segments.at(0).q->third, 15.0);
        const QByteArray saved = serializeProject(*p, QStringLiteral("/tmp/x.skytrace.json"));
        QVERIFY(saved.contains("\"tau\": 15") && saved.contains("\"model\": \"Singer\""));

        FilterSettings s;
        s.model = MotionModel::Singer;
        s.q.third = 0;
        QCOMPARE(
            validate(s).value_or(QString()), QStringLiteral("q.tau must be a positive finite number, got 0"));

        // Constant acceleration 2 m/s² on x plus a sinusoid on y: var(a) is what σ_m² estimates.
        std::vector<double> t, x, y;
        for (int k = 0; k < 400; ++k) {
            const double tk = 0.1 * k;
            t.push_back(tk);
            x.push_back(tk * tk);
            y.push_back(std::sin(tk));
        }
        const ProcessNoise singer = defaultProcessNoise(MotionModel::Singer, t, x, y);
        const ProcessNoise ca = defaultProcessNoise(MotionModel::CA, t, x, y);
        QCOMPARE(singer.qx, ca.qx);
        QCOMPARE(singer.qy, ca.qy);
        QCOMPARE(singer.third, modelInfo(MotionModel::Singer).third->defaultValue);
    }

    // The accepted τ range (singermodel.h): F and the process noise are finite, and Q positive
    // semidefinite, at both ends for steps from 1 ns to 1e9 s and the largest accepted σ_m²; the
    // closed form's 1/α⁵ is what overflows below it (τ = 1e-300 made every EKF output from k = 2 NaN).
    void acceptedTauKeepsTheModelFinite()
    {
        QCOMPARE(modelInfo(MotionModel::Singer).third->lowest, SingerModel::kMinTau);
        QCOMPARE(modelInfo(MotionModel::Singer).third->highest, SingerModel::kMaxTau);
        for (double tau : { SingerModel::kMinTau, 1.0, SingerModel::kMaxTau }) {
            for (double T : { 1e-9, 1e-3, 1.0, 3600.0, 1e9 }) {
                const ProcessNoise q { kMaxProcessNoise, kMinProcessNoise, tau };
                const auto F = SingerModel::F(T, q);
                const auto Q = SingerModel::Q(T, q, NoiseConvention::Continuous);
                const QString where = QStringLiteral("tau %1, T %2").arg(tau).arg(T);
                QVERIFY2(F.allFinite() && Q.allFinite(), qPrintable(where));
                const Eigen::SelfAdjointEigenSolver<SingerModel::Matrix> eig(Q);
                QVERIFY2(eig.eigenvalues().minCoeff() >= -1e-9 * std::max(1.0, eig.eigenvalues().maxCoeff()),
                    qPrintable(where));
            }
        }
        // The quick end against Simpson (αT = 1000: the closed form, far from its threshold).
        const double err = maxRelative(SingerModel::axisNoise(1.0 / SingerModel::kMinTau, 1.0),
            simpsonNoise(1.0 / SingerModel::kMinTau, 1.0));
        QVERIFY2(err < 1e-4, qPrintable(QString::number(err)));
        // Beyond the range: what made the NaN.
        QVERIFY(!SingerModel::axisNoise(1e300, 1.0).allFinite());
    }

    // validate() and the project file refuse τ outside the range, naming the key and the range; zero
    // and negative τ keep their message.
    void tauOutsideTheRangeIsRefused_data()
    {
        QTest::addColumn<double>("tau");
        QTest::addColumn<QString>("message"); // of validate(); empty: accepted
        QTest::newRow("1e-300") << 1e-300 << QStringLiteral("q.tau must be from 0.001 to 1e+06, got 1e-300");
        QTest::newRow("just below 1 ms")
            << 9.99e-4 << QStringLiteral("q.tau must be from 0.001 to 1e+06, got 0.000999");
        QTest::newRow("1 ms") << 1e-3 << QString();
        QTest::newRow("1e6 s") << 1e6 << QString();
        QTest::newRow("1e7 s") << 1e7 << QStringLiteral("q.tau must be from 0.001 to 1e+06, got 1e+07");
        QTest::newRow("0") << 0.0 << QStringLiteral("q.tau must be a positive finite number, got 0");
    }
    void tauOutsideTheRangeIsRefused()
    {
        QFETCH(double, tau);
        QFETCH(QString, message);
        FilterSettings s;
        s.model = MotionModel::Singer;
        s.q.third = tau;
        QCOMPARE(validate(s).value_or(QString()), message);
        const QByteArray json
            = QStringLiteral(R"({"skytrace": 1, "truth": "t.csv", "segments": [{"name": "S1",
            "start_s": 0, "end_s": 10, "model": "Singer", "q": {"x": 1, "y": 1, "tau": %1}}]})")
                  .arg(tau, 0, 'g', 17)
                  .toUtf8();
        const Expected<Project> p = parseProject(json, QStringLiteral("/tmp/x.skytrace.json"));
        QCOMPARE(bool(p), message.isEmpty());
        if (!p && tau > 0)
            QVERIFY2(p.error().message.contains(
                         QStringLiteral("segments[0] \"S1\": q.tau must be from 0.001 to 1e+06")),
                qPrintable(p.error().toString()));
    }

    // The second line of defence: settings that were not validated (τ = 1e-300) make the state NaN
    // at the second point. The run stops there — the points from it have no estimate, the smoothed
    // run keeps the points before — and has lost track with reason non_finite at that point.
    void nonFiniteStateStopsTheRun()
    {
        std::vector<Measurement> in;
        for (int k = 0; k < 20; ++k)
            in.push_back({ double(k), Eigen::Vector2d(3.0 * k, -k) });
        FilterSettings s;
        s.model = MotionModel::Singer;
        s.q = ProcessNoise { 1.0, 1.0, 1e-300 };
        s.r = MeasurementNoise { 4.0, 4.0 };
        s.smoother = true;
        QVERIFY(validate(s)); // refused: run anyway
        std::vector<FilterPoint> filtered, smoothed;
        runSegmentFilter(in, s, filtered, &smoothed);
        QCOMPARE(filtered.size(), in.size());
        QCOMPARE(smoothed.size(), in.size());
        QVERIFY(filtered[0].state.allFinite() && smoothed[0].state.allFinite());
        QCOMPARE(filtered[0].position(), in[0].z);
        for (std::size_t k = 1; k < in.size(); ++k) {
            QVERIFY(filtered[k].state.array().isNaN().all() && filtered[k].covariance.array().isNaN().all());
            QVERIFY(smoothed[k].state.array().isNaN().all());
            QVERIFY(!filtered[k].reinitialized && !filtered[k].gated);
        }
        QCOMPARE(firstNonFinite(filtered), 1);
        RunConsistency c = assessConsistency(filtered, {}, s.model, DivergenceCriteria {});
        QVERIFY(c.lost());
        QCOMPARE(c.lostTrack.reason, DivergenceReason::NonFinite);
        QCOMPARE(c.lostTrack.index, 1);
        QCOMPARE(divergenceReasonKey(c.lostTrack.reason), QStringLiteral("non_finite"));
        c.lostTrack.firstK = 2;
        QCOMPARE(c.lostTrack.description(), QStringLiteral("non-finite state at k = 2"));
        // The gated run stops too (a restart used to hide the NaN behind the measurement itself).
        s.gating.enabled = true;
        runSegmentFilter(in, s, filtered, nullptr);
        QCOMPARE(firstNonFinite(filtered), 1);
    }

    // A run whose screen gave the track up first and which then went non-finite reports the earlier
    // loss: where the track was lost is what the user must see, the non-finite state comes after it.
    // Alone, the non-finite state is the loss.
    void theFirstLossIsReported()
    {
        std::vector<FilterPoint> run(30);
        for (std::size_t k = 0; k < run.size(); ++k) {
            run[k].nis = k == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
            run[k].covariance.setIdentity();
        }
        for (std::size_t k = 20; k < run.size(); ++k)
            run[k].state.setConstant(std::numeric_limits<double>::quiet_NaN());
        std::vector<FilterPoint> screen(run.begin(), run.begin() + 20);
        for (const int k : { 5, 9 }) {
            screen[std::size_t(k - 1)].gated = true;
            screen[std::size_t(k)].reinitialized = true;
            screen[std::size_t(k)].restart = RestartCause::Refused;
        }
        const DivergenceCriteria criteria;
        RunConsistency c = assessConsistency(run, screen, MotionModel::CV, criteria);
        QCOMPARE(c.lostTrack.reason, DivergenceReason::Innovations);
        QCOMPARE(c.lostTrack.index, 4);
        c = assessConsistency(run, {}, MotionModel::CV, criteria);
        QCOMPARE(c.lostTrack.reason, DivergenceReason::NonFinite);
        QCOMPARE(c.lostTrack.index, 20);
    }
};

QTEST_GUILESS_MAIN(TestSinger)
#include "tst_singer.moc"
