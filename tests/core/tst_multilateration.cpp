// Multilateration: exact recovery from noise-free TDoAs, and the spread of noisy solutions against the
// Cramér–Rao bound (checked by Monte Carlo, an independent estimate of the same covariance).

#include "rf/multilaterationsolver.h"
#include "rf/tdoacrlb.h"
#include "rf/tdoamodel.h"

#include <QTest>

#include <random>

using namespace skytrace;
using namespace skytrace::rf;

namespace {

// A layout like the demo's: four sensors 180–300 m apart on slightly uneven ground.
std::vector<Eigen::Vector3d> fourSensors()
{
    return { { -110.0, -95.0, 1.5 }, { 125.0, -80.0, 2.5 }, { 95.0, 115.0, 1.0 }, { -130.0, 85.0, 3.0 } };
}

// Five sensors, one on a 40 m mast, so that z is observable too.
std::vector<Eigen::Vector3d> fiveSensors3d()
{
    auto s = fourSensors();
    s.push_back({ 10.0, 5.0, 40.0 });
    return s;
}

TdoaModel makeModel(std::vector<Eigen::Vector3d> sensors, int reference = 0)
{
    auto model = TdoaModel::create(std::move(sensors), reference);
    Q_ASSERT(model.hasValue());
    return std::move(model).value();
}

} // namespace

class TestMultilateration : public QObject
{
    Q_OBJECT
private slots:
    void modelMatchesDistances()
    {
        const TdoaModel model = makeModel(fourSensors(), 2);
        const Eigen::Vector3d p(40.0, -20.0, 35.0);
        const MeasurementVector tdoa = model.tdoasNs(p);
        QCOMPARE(tdoa.size(), 3);
        const auto s = fourSensors();
        const double dRef = (p - s[2]).norm();
        // Measurements skip the reference: sensors 0, 1, 3.
        QVERIFY(qAbs(tdoa[0] - ((p - s[0]).norm() - dRef) / 0.299792458) < 1e-9);
        QVERIFY(qAbs(tdoa[2] - ((p - s[3]).norm() - dRef) / 0.299792458) < 1e-9);

        // The analytic Jacobian against central finite differences.
        const MeasurementJacobian jac = model.jacobian(p);
        for (int axis = 0; axis < 3; ++axis) {
            Eigen::Vector3d h = Eigen::Vector3d::Zero();
            h[axis] = 1e-4;
            const MeasurementVector fd
                = (model.rangeDifferences(p + h) - model.rangeDifferences(p - h)) / 2e-4;
            for (int j = 0; j < 3; ++j)
                QVERIFY2(
                    qAbs(fd[j] - jac(j, axis)) < 1e-7, qPrintable(QString::number(fd[j] - jac(j, axis))));
        }
    }

    void rejectsBadLayouts()
    {
        QVERIFY(!TdoaModel::create({ { 0, 0, 0 }, { 100, 0, 0 } }));
        QVERIFY(!TdoaModel::create({ { 0, 0, 0 }, { 100, 0, 0 }, { 100, 0, 0 } }));
        QVERIFY(!TdoaModel::create(fourSensors(), 4));
        const MultilaterationSolver solver;
        const TdoaModel model = makeModel(fourSensors());
        MeasurementVector bad(3);
        bad << 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0;
        QVERIFY(!solver.solve(model, bad).converged);
        MeasurementVector wrongSize(2);
        wrongSize << 1.0, 2.0;
        QVERIFY(!solver.solve(model, wrongSize).converged);
    }

    void recoversNoiseFree_data()
    {
        QTest::addColumn<int>("sensorCount");
        QTest::addColumn<bool>("full3d");
        QTest::addColumn<int>("reference");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        // Inside the hull.
        QTest::newRow("4 centre") << 4 << false << 0 << 0.0 << 0.0 << 40.0;
        QTest::newRow("4 inside near sensor") << 4 << false << 1 << 100.0 << -60.0 << 30.0;
        QTest::newRow("4 inside low") << 4 << false << 3 << -50.0 << 30.0 << 5.0;
        // Outside the hull, near and far.
        QTest::newRow("4 outside east") << 4 << false << 0 << 320.0 << 40.0 << 40.0;
        QTest::newRow("4 outside north-west") << 4 << false << 2 << -350.0 << 420.0 << 60.0;
        QTest::newRow("4 outside far south") << 4 << false << 0 << 150.0 << -900.0 << 40.0;
        QTest::newRow("4 behind a sensor") << 4 << false << 0 << -200.0 << -170.0 << 20.0;
        // Three sensors: exactly determined (quadratic start).
        QTest::newRow("3 inside") << 3 << false << 0 << 20.0 << -20.0 << 40.0;
        QTest::newRow("3 outside") << 3 << false << 1 << 300.0 << 250.0 << 40.0;
        // 3-D: five sensors, one on a mast.
        QTest::newRow("3d centre") << 5 << true << 0 << 5.0 << 10.0 << 60.0;
        QTest::newRow("3d inside") << 5 << true << 4 << -60.0 << 40.0 << 25.0;
        QTest::newRow("3d outside") << 5 << true << 0 << 300.0 << -200.0 << 80.0;
    }

    void recoversNoiseFree()
    {
        QFETCH(int, sensorCount);
        QFETCH(bool, full3d);
        QFETCH(int, reference);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        auto sensors = full3d ? fiveSensors3d() : fourSensors();
        sensors.resize(size_t(sensorCount));
        const TdoaModel model = makeModel(sensors, reference);
        const Eigen::Vector3d truth(x, y, z);

        MultilaterationOptions options;
        options.mode
            = full3d ? MultilaterationOptions::Mode::Full3D : MultilaterationOptions::Mode::KnownAltitude;
        options.altitude = z;
        const MultilaterationSolver solver(options);
        const MultilaterationResult result = solver.solve(model, model.tdoasNs(truth));
        QVERIFY(result.converged);
        const double error = (result.position - truth).norm();
        QVERIFY2(error < 0.01, qPrintable(QStringLiteral("error %1 m").arg(error)));
        QVERIFY(result.iterations >= 1);
        QVERIFY(result.residualRms < 1e-3);
        QVERIFY(result.covariance.allFinite());
        QVERIFY(result.covariance(0, 0) > 0.0 && result.covariance(1, 1) > 0.0);
    }

    void noisySpreadMatchesCrlb_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("sigmaNs");
        QTest::newRow("centre") << 0.0 << 0.0 << 20.0;
        QTest::newRow("near hull edge") << 110.0 << 20.0 << 20.0;
        QTest::newRow("outside") << 260.0 << -180.0 << 5.0;
    }

    void noisySpreadMatchesCrlb()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, sigmaNs);
        const double z = 40.0;
        const TdoaModel model = makeModel(fourSensors());
        const Eigen::Vector3d truth(x, y, z);
        MultilaterationOptions options;
        options.altitude = z;
        options.timingSigmaNs = sigmaNs;
        const MultilaterationSolver solver(options);

        // Independent noise source (not the simulator's RNG): arrival-time noise per sensor.
        std::mt19937_64 engine(12345);
        std::normal_distribution<double> noise(0.0, sigmaNs);
        const int runs = 1000;
        std::vector<Eigen::Vector2d> errors;
        errors.reserve(runs);
        MeasurementVector arrivals(model.sensorCount());
        for (int i = 0; i < runs; ++i) {
            for (int s = 0; s < model.sensorCount(); ++s)
                arrivals[s] = metresToNs((truth - model.sensors()[size_t(s)]).norm()) + noise(engine);
            const MultilaterationResult r = solver.solve(model, model.tdoasFromArrivals(arrivals));
            QVERIFY(r.converged);
            errors.push_back((r.position - truth).head<2>());
        }
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto &e : errors)
            mean += e;
        mean /= double(runs);
        Eigen::Matrix2d empirical = Eigen::Matrix2d::Zero();
        for (const auto &e : errors)
            empirical += (e - mean) * (e - mean).transpose();
        empirical /= double(runs - 1);

        const Eigen::Matrix2d crlb = TdoaCrlb(model.sensors()).horizontalCovariance(truth, sigmaNs);
        auto within = [](double a, double b) { return qAbs(a / b - 1.0) < 0.20; };
        const QString msg = QStringLiteral("empirical var %1 %2 trace %3 vs CRLB %4 %5 trace %6")
                                .arg(empirical(0, 0))
                                .arg(empirical(1, 1))
                                .arg(empirical.trace())
                                .arg(crlb(0, 0))
                                .arg(crlb(1, 1))
                                .arg(crlb.trace());
        QVERIFY2(within(empirical.trace(), crlb.trace()), qPrintable(msg));
        QVERIFY2(within(empirical(0, 0), crlb(0, 0)), qPrintable(msg));
        QVERIFY2(within(empirical(1, 1), crlb(1, 1)), qPrintable(msg));
        // Unbiased to well within the spread.
        QVERIFY(mean.norm() < 0.2 * std::sqrt(crlb.trace()));
        // More timing noise, proportionally more error: σ_pos ∝ σ_t.
        QVERIFY(
            qAbs(std::sqrt(empirical.trace()) / nsToMetres(sigmaNs) / TdoaCrlb::gdopAt(model.sensors(), truth)
                - 1.0)
            < 0.10);
    }
};

QTEST_GUILESS_MAIN(TestMultilateration)
#include "tst_multilateration.moc"
