// Default q and R from data (DESIGN §6) against values computed by hand on tiny constructed tracks,
// the string conversions of the settings enums, and validate()'s messages.

#include "tracking/filtersettings.h"
#include "tracking/noisedefaults.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace skytrace;

namespace {

bool near(double a, double b, double tol = 1e-12)
{
    return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

} // namespace

class TestNoiseDefaults : public QObject
{
    Q_OBJECT
private slots:
    // t = 0 1 2 3 3, x = 0 10 30 60 60, y = 0 0 10 10 10 (the last sample duplicates a timestamp and is
    // skipped). Velocities at τ = 0.5, 1.5, 2.5: vx = 10, 20, 30; vy = 0, 10, 0.
    //   var vx = (100 + 0 + 100)/2 = 100;  var vy = ((10/3)² + (20/3)² + (10/3)²)/2 = 100/3.
    // Accelerations (Δτ = 1): ax = 10, 10 → var 0 → floor 1e-3; ay = 10, −10 → var 200.
    // Headings 0, atan(1/2), 0 → ω = ±atan(1/2) → var = 2 atan(1/2)².
    void processNoiseByHand()
    {
        const double t[] = { 0, 1, 2, 3, 3 }, x[] = { 0, 10, 30, 60, 60 }, y[] = { 0, 0, 10, 10, 10 };
        const double varOmega = 2 * std::pow(std::atan(0.5), 2);

        const ProcessNoise cv = defaultProcessNoise(MotionModel::CV, t, x, y);
        QVERIFY(near(cv.qx, 100));
        QVERIFY(near(cv.qy, 100.0 / 3));
        QVERIFY(near(cv.third, varOmega));

        const ProcessNoise ca = defaultProcessNoise(MotionModel::CA, t, x, y);
        QCOMPARE(ca.qx, kProcessNoiseFloor);
        QVERIFY(near(ca.qy, 200));

        const ProcessNoise ct = defaultProcessNoise(MotionModel::CT, t, x, y);
        QVERIFY(near(ct.qx, 100));
        QVERIFY(near(ct.qy, 100.0 / 3));
        QVERIFY(near(ct.third, varOmega));
    }

    // Flying west with a small north/south wiggle: headings ±(π − atan 0.1) straddle ±π. Unwrapped, the
    // turn rates are +2 atan 0.1 and −2 atan 0.1 (not ∓2π + …).
    void turnRateIsUnwrapped()
    {
        const double t[] = { 0, 1, 2, 3 }, x[] = { 0, -10, -20, -30 }, y[] = { 0, 1, 0, 1 };
        const ProcessNoise ct = defaultProcessNoise(MotionModel::CT, t, x, y);
        QVERIFY(near(ct.third, 2 * std::pow(2 * std::atan(0.1), 2)));
    }

    // Hovering (speed below kMinSpeedForHeading) gives no turn-rate samples; too little data gives the
    // floors.
    void degenerateTracks()
    {
        const double t[] = { 0, 1, 2, 3 }, x[] = { 0, 0.1, 0.0, 0.1 }, y[] = { 0, 0.1, 0.2, 0.1 };
        QCOMPARE(defaultProcessNoise(MotionModel::CT, t, x, y).third, kProcessNoiseFloor);
        const ProcessNoise none = defaultProcessNoise(MotionModel::CV, {}, {}, {});
        QCOMPARE(none.qx, kProcessNoiseFloor);
        QCOMPARE(none.qy, kProcessNoiseFloor);
        QCOMPARE(none.third, kProcessNoiseFloor);
        const double t1[] = { 5 }, x1[] = { 1 }, y1[] = { 2 };
        QCOMPARE(defaultProcessNoise(MotionModel::CA, t1, x1, y1).qy, kProcessNoiseFloor);
    }

    // ex = 3, −4, 0.5 (+ a NaN, ignored); ey = 0.2, 0.1, −0.3.
    //   mean-square: r_x = (9 + 16 + 0.25)/3 = 8.41666…, r_y = 0.14/3 → floor 1.
    //   paper-literal: r_x = (3 + 4 + 0.5)/3 = 2.5, r_y = 0.2 → floor 1.
    void measurementNoiseByHand()
    {
        const double ex[] = { 3, -4, kNaN, 0.5 }, ey[] = { 0.2, 0.1, -0.3 };
        const MeasurementNoise ms = defaultMeasurementNoise(ex, ey);
        QVERIFY(near(ms.rx, 25.25 / 3));
        QCOMPARE(ms.ry, kMeasurementNoiseFloor);
        const MeasurementNoise lit = defaultMeasurementNoise(ex, ey, MeasurementNoisePreset::PaperLiteral);
        QVERIFY(near(lit.rx, 2.5));
        QCOMPARE(lit.ry, kMeasurementNoiseFloor);
        const MeasurementNoise none = defaultMeasurementNoise({}, {});
        QCOMPARE(none.rx, 1.0);
        QCOMPARE(none.ry, 1.0);
    }

    void names()
    {
        for (MotionModel m : { MotionModel::CV, MotionModel::CA, MotionModel::CT })
            QCOMPARE(parseMotionModel(motionModelName(m)), m);
        QCOMPARE(motionModelName(MotionModel::CT), QStringLiteral("CT"));
        QCOMPARE(parseMotionModel(QStringLiteral(" ca ")), MotionModel::CA);
        QVERIFY(!parseMotionModel(QStringLiteral("excluded")));
        QVERIFY(!parseMotionModel(QString()));
        QCOMPARE(noiseConventionName(NoiseConvention::Continuous), QStringLiteral("continuous"));
        QCOMPARE(parseNoiseConvention(QStringLiteral("Discrete")), NoiseConvention::Discrete);
        QVERIFY(!parseNoiseConvention(QStringLiteral("white")));
        QCOMPARE(measurementNoisePresetName(MeasurementNoisePreset::PaperLiteral),
            QStringLiteral("paper-literal"));
        QCOMPARE(
            parseMeasurementNoisePreset(QStringLiteral("mean-square")), MeasurementNoisePreset::MeanSquare);
        QVERIFY(!parseMeasurementNoisePreset(QStringLiteral("paper")));
    }

    void validation_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<double>("value");
        QTest::addColumn<int>("model");
        QTest::addColumn<QString>("message"); // empty = valid
        const int cv = int(MotionModel::CV), ca = int(MotionModel::CA), ct = int(MotionModel::CT);
        QTest::newRow("defaults") << -1 << 0.0 << cv << QString();
        QTest::newRow("q.x zero") << 0 << 0.0 << cv
                                  << QStringLiteral("q.x must be a positive finite number, got 0");
        QTest::newRow("q.y negative")
            << 1 << -2.0 << cv << QStringLiteral("q.y must be a positive finite number, got -2");
        QTest::newRow("q.omega NaN, CT")
            << 2 << kNaN << ct << QStringLiteral("q.omega must be a positive finite number, got nan");
        QTest::newRow("q.omega NaN, CV: unused") << 2 << kNaN << cv << QString();
        QTest::newRow("r.x inf") << 3 << std::numeric_limits<double>::infinity() << ca
                                 << QStringLiteral("r.x must be a positive finite number, got inf");
        QTest::newRow("r.y zero") << 4 << 0.0 << ct
                                  << QStringLiteral("r.y must be a positive finite number, got 0");
        QTest::newRow("sigma_v zero")
            << 5 << 0.0 << cv << QStringLiteral("init.sigma_v must be a positive finite number, got 0");
        QTest::newRow("sigma_a negative, CA")
            << 6 << -1.0 << ca << QStringLiteral("init.sigma_a must be a positive finite number, got -1");
        QTest::newRow("sigma_a negative, CT: unused") << 6 << -1.0 << ct << QString();
        QTest::newRow("sigma_omega zero, CT")
            << 7 << 0.0 << ct << QStringLiteral("init.sigma_omega must be a positive finite number, got 0");
        QTest::newRow("gating probability 1")
            << 8 << 1.0 << cv
            << QStringLiteral("gating.probability must lie strictly between 0 and 1, got 1");
        QTest::newRow("gating probability NaN")
            << 8 << kNaN << cv
            << QStringLiteral("gating.probability must lie strictly between 0 and 1, got nan");
        QTest::newRow("max_consecutive -1")
            << 9 << -1.0 << cv << QStringLiteral("gating.max_consecutive must be 0 or more, got -1");
    }

    void validation()
    {
        QFETCH(int, field);
        QFETCH(double, value);
        QFETCH(int, model);
        QFETCH(QString, message);
        FilterSettings s;
        s.model = MotionModel(model);
        double *fields[] = { &s.q.qx, &s.q.qy, &s.q.third, &s.r.rx, &s.r.ry, &s.init.sigmaV, &s.init.sigmaA,
            &s.init.sigmaOmega, &s.gating.probability };
        if (field >= 0 && field < 9) {
            *fields[field] = value;
            s.gating.enabled = true;
        } else if (field == 9) {
            s.gating.enabled = true;
            s.gating.maxConsecutive = int(value);
        }
        const std::optional<QString> problem = validate(s);
        if (message.isEmpty())
            QVERIFY2(!problem, qPrintable(problem.value_or(QString())));
        else
            QCOMPARE(problem.value_or(QString()), message);

        // Gating parameters are only checked when gating is on.
        if (field >= 8) {
            s.gating.enabled = false;
            QVERIFY(!validate(s));
        }
    }
};

QTEST_GUILESS_MAIN(TestNoiseDefaults)
#include "tst_noisedefaults.moc"
