// GDOP / CRLB of TDoA: checked against closed forms for symmetric layouts and against the equivalent
// time-of-arrival model with the emission time as a nuisance parameter (a second derivation).

#include "rf/tdoacrlb.h"
#include "rf/tdoamodel.h"

#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace skytrace::rf;

namespace {

std::vector<Eigen::Vector3d> demoLike()
{
    return { { -110.0, -95.0, 1.5 }, { 125.0, -80.0, 2.5 }, { 95.0, 115.0, 1.0 }, { -130.0, 85.0, 3.0 } };
}

// TOA with unknown emission time: rows [u_iᵀ, 1] over all sensors, σ_range = cσ; the position block of
// the inverse Fisher information (Schur complement eliminates the nuisance).
template<int D>
Eigen::MatrixXd toaNuisanceCovariance(
    const std::vector<Eigen::Vector3d> &sensors, const Eigen::Vector3d &p, double sigmaNs)
{
    const int n = int(sensors.size());
    Eigen::MatrixXd h(n, D + 1);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d u = (p - sensors[size_t(i)]).normalized();
        h.row(i).head(D) = u.head(D).transpose();
        h(i, D) = 1.0;
    }
    const double sr = sigmaNs * 0.299792458;
    const Eigen::MatrixXd fisher = h.transpose() * h / (sr * sr);
    return fisher.inverse().topLeftCorner(D, D);
}

// The TDoA formulation with a dense explicit noise covariance and a finite-difference Jacobian.
Eigen::MatrixXd denseTdoaCovariance(const std::vector<Eigen::Vector3d> &sensors, int reference,
    const Eigen::Vector3d &p, double sigmaNs, int dims)
{
    auto model = TdoaModel::create(sensors, reference).value();
    const int m = model.measurementCount();
    Eigen::MatrixXd g(m, dims);
    for (int axis = 0; axis < dims; ++axis) {
        Eigen::Vector3d step = Eigen::Vector3d::Zero();
        step[axis] = 1e-3;
        const MeasurementVector d
            = (model.rangeDifferences(p + step) - model.rangeDifferences(p - step)) / 2e-3;
        for (int j = 0; j < m; ++j)
            g(j, axis) = d[j];
    }
    const double sr = sigmaNs * 0.299792458;
    const Eigen::MatrixXd c = sr * sr * (Eigen::MatrixXd::Identity(m, m) + Eigen::MatrixXd::Ones(m, m));
    return (g.transpose() * c.inverse() * g).inverse();
}

bool near(const Eigen::MatrixXd &a, const Eigen::MatrixXd &b, double rel)
{
    return (a - b).norm() <= rel * b.norm();
}

} // namespace

class TestGdop : public QObject
{
    Q_OBJECT
private slots:
    void regularPolygonClosedForm_data()
    {
        QTest::addColumn<int>("n");
        QTest::addColumn<double>("height");
        QTest::newRow("square, in plane") << 4 << 0.0;
        QTest::newRow("square, 40 m up") << 4 << 40.0;
        QTest::newRow("hexagon, 100 m up") << 6 << 100.0;
        QTest::newRow("triangle, in plane") << 3 << 0.0;
    }

    void regularPolygonClosedForm()
    {
        // Sensors on a circle of radius R around the emitter's ground point: Σ u uᵀ = (N/2) R²/(R²+h²) I
        // and Σ u = 0 (horizontally), so GDOP = (2/√N) · √(R²+h²)/R.
        QFETCH(int, n);
        QFETCH(double, height);
        const double radius = 150.0;
        std::vector<Eigen::Vector3d> sensors;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n + 0.3;
            sensors.push_back({ radius * std::cos(a), radius * std::sin(a), 0.0 });
        }
        const Eigen::Vector3d p(0.0, 0.0, height);
        const double expected = 2.0 / std::sqrt(double(n)) * std::hypot(radius, height) / radius;
        QVERIFY(qAbs(gdopAt(sensors, p) - expected) < 1e-12 * expected);
        const Eigen::Matrix2d cov = TdoaCrlb(sensors).horizontalCovariance(p, 10.0);
        const double sr = 10.0 * 0.299792458;
        QVERIFY(qAbs(cov(0, 0) - 0.5 * expected * expected * sr * sr) < 1e-9);
        QVERIFY(qAbs(cov(0, 1)) < 1e-9);
    }

    void matchesToaWithNuisance_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::newRow("centre") << 0.0 << 0.0 << 40.0;
        QTest::newRow("edge") << 120.0 << 10.0 << 30.0;
        QTest::newRow("outside") << 400.0 << -300.0 << 50.0;
        QTest::newRow("far") << -1500.0 << 900.0 << 80.0;
    }

    void matchesToaWithNuisance()
    {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        auto sensors = demoLike();
        const Eigen::Vector3d p(x, y, z);
        const double sigma = 15.0;
        const TdoaCrlb crlb(sensors);
        const Eigen::MatrixXd horizontal = crlb.horizontalCovariance(p, sigma);
        QVERIFY(near(horizontal, toaNuisanceCovariance<2>(sensors, p, sigma), 1e-9));
        // Any reference gives the same bound.
        for (int reference = 0; reference < 4; ++reference)
            QVERIFY(near(horizontal, denseTdoaCovariance(sensors, reference, p, sigma, 2), 1e-5));
        QVERIFY(qAbs(crlb.gdopAt(p) - std::sqrt(horizontal.trace()) / (sigma * 0.299792458)) < 1e-9);

        // 3-D needs a non-coplanar layout.
        sensors.push_back({ 10.0, 5.0, 40.0 });
        const TdoaCrlb crlb3(sensors);
        const Eigen::MatrixXd full = crlb3.covariance3d(p, sigma);
        QVERIFY(near(full, toaNuisanceCovariance<3>(sensors, p, sigma), 1e-8));
        QVERIFY(near(full, denseTdoaCovariance(sensors, 4, p, sigma, 3), 1e-5));
    }

    void singularAndDegrading()
    {
        // Collinear sensors, emitter on their line: all bearings parallel, no horizontal fix.
        const std::vector<Eigen::Vector3d> line { { 0, 0, 0 }, { 100, 0, 0 }, { 250, 0, 0 } };
        QVERIFY(std::isinf(gdopAt(line, { 600.0, 0.0, 0.0 })));
        QVERIFY(std::isinf(TdoaCrlb(line).horizontalCovariance({ 600.0, 0.0, 0.0 }, 10.0)(0, 0)));
        QVERIFY(std::isfinite(gdopAt(line, { 100.0, 150.0, 0.0 })));
        // Moving away from the network along a ray, GDOP only grows, and far out roughly with r².
        const auto sensors = demoLike();
        double previous = gdopAt(sensors, { 0.0, 0.0, 40.0 });
        for (double r = 150.0; r <= 3000.0; r += 150.0) {
            const double g = gdopAt(sensors, { 0.6 * r, 0.8 * r, 40.0 });
            QVERIFY2(g > previous, qPrintable(QStringLiteral("r=%1: %2 <= %3").arg(r).arg(g).arg(previous)));
            previous = g;
        }
        const double g1 = gdopAt(sensors, { 6000.0, 8000.0, 40.0 });
        const double g2 = gdopAt(sensors, { 12000.0, 16000.0, 40.0 });
        QVERIFY(g2 / g1 > 3.0 && g2 / g1 < 5.0);
    }
};

QTEST_GUILESS_MAIN(TestGdop)
#include "tst_gdop.moc"
