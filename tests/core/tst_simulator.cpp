// The experiment simulator: reproducibility, the kinematics of the legs (closed forms), truth
// sampling, glitch statistics and the segment list.

#include "geo/localframe.h"
#include "sim/experimentsimulator.h"
#include "sim/simulationwriter.h"
#include "sim/trajectory.h"
#include "util/random.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace skytrace;
using namespace skytrace::sim;

namespace {

constexpr double kLat0 = 35.7700;
constexpr double kLon0 = -78.6570;

Sensor sensorAt(const QString &name, double east, double north)
{
    return Sensor { name, kLat0 + north / 110950.0, kLon0 + east / 90315.0, 96.0 };
}

// A small scenario: four sensors, a take-off, a CV, a CT and a CA leg, a hover.
Scenario smallScenario(quint64 seed)
{
    Scenario s;
    s.name = QStringLiteral("test");
    s.seed = seed;
    s.startTime = 1'715'695'200'000'000'000LL; // 2024-05-14T14:00:00Z
    s.sensors = { sensorAt(QStringLiteral("A"), -150, -120), sensorAt(QStringLiteral("B"), 150, -110),
        sensorAt(QStringLiteral("C"), 130, 140), sensorAt(QStringLiteral("D"), -160, 120) };
    s.startLat = kLat0;
    s.startLon = kLon0;
    s.startAlt = 95.0;
    s.legs = { Leg::hover(10.0, 3.0).excluded(QStringLiteral("take-off")),
        Leg::cv(20.0, 12.0, 90.0).inSegment(QStringLiteral("S1")),
        Leg::ct(15.0, 12.0).inSegment(QStringLiteral("S2")),
        Leg::ct(5.0, 12.0).excluded(QStringLiteral("gap")).withRfDropout(),
        Leg::ca(10.0, 0.5, -0.3).inSegment(QStringLiteral("S3")), Leg::hover(8.0, -3.0) };
    s.truth.gaps = { { 50.0, 52.0 } };
    s.rf.timingSigmaNs = 10.0;
    return s;
}

double headingDifference(double a, double b)
{
    double d = std::fmod(a - b, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d < -180.0)
        d += 360.0;
    return d;
}

} // namespace

class TestSimulator : public QObject
{
    Q_OBJECT
private slots:
    void randomIsReproducible()
    {
        Random a(42);
        Random b(42);
        Random c(43);
        bool differs = false;
        for (int i = 0; i < 1000; ++i) {
            const quint64 x = a.nextU64();
            QCOMPARE(x, b.nextU64());
            differs = differs || x != c.nextU64();
        }
        QVERIFY(differs);

        // Moments of the variates (independent of how they are produced).
        Random r(7);
        const int n = 200000;
        double sum = 0.0;
        double sumSq = 0.0;
        double uniformSum = 0.0;
        int counts[5] = {};
        for (int i = 0; i < n; ++i) {
            const double z = r.normal();
            sum += z;
            sumSq += z * z;
            const double u = r.uniform();
            QVERIFY(u >= 0.0 && u < 1.0);
            uniformSum += u;
            ++counts[r.uniformInt(5)];
        }
        QVERIFY(qAbs(sum / n) < 0.01);
        QVERIFY(qAbs(sumSq / n - 1.0) < 0.02);
        QVERIFY(qAbs(uniformSum / n - 0.5) < 0.005);
        for (int c5 : counts)
            QVERIFY(qAbs(c5 / double(n) - 0.2) < 0.005);
    }

    void constantVelocityLeg()
    {
        const Trajectory t({ 10.0, -5.0 }, 100.0, 0.0, { Leg::cv(20.0, 15.0, 60.0) });
        const TrajectoryState end = t.stateAt(20.0);
        QVERIFY(qAbs((end.position - Eigen::Vector2d(10.0, -5.0)).norm() - 15.0 * 20.0) < 1e-9);
        QVERIFY(qAbs(end.position.x() - (10.0 + 300.0 * std::sin(std::numbers::pi / 3.0))) < 1e-9);
        QVERIFY(qAbs(end.speed() - 15.0) < 1e-12);
        QVERIFY(qAbs(end.headingDeg - 60.0) < 1e-9);
    }

    void constantTurnLeg_data()
    {
        QTest::addColumn<double>("rate");
        QTest::addColumn<double>("duration");
        QTest::newRow("right 12 deg/s for 10 s") << 12.0 << 10.0;
        QTest::newRow("left 8 deg/s for 25 s") << -8.0 << 25.0;
        QTest::newRow("slow 0.5 deg/s") << 0.5 << 30.0;
    }

    void constantTurnLeg()
    {
        QFETCH(double, rate);
        QFETCH(double, duration);
        const double speed = 14.0;
        const Trajectory t({ 0.0, 0.0 }, 100.0, 0.0, { Leg::cv(1.0, speed, 30.0), Leg::ct(duration, rate) });
        const TrajectoryState start = t.stateAt(1.0);
        const TrajectoryState end = t.stateAt(1.0 + duration);
        QVERIFY(qAbs(headingDifference(end.headingDeg, start.headingDeg + rate * duration)) < 1e-9);
        // Unwrapped: the sum of small steps is ωT too (no silent wrap of the turn).
        double turned = 0.0;
        for (int i = 0; i < 100; ++i)
            turned += headingDifference(t.stateAt(1.0 + duration * (i + 1) / 100).headingDeg,
                t.stateAt(1.0 + duration * i / 100).headingDeg);
        QVERIFY(qAbs(turned - rate * duration) < 1e-9);
        QVERIFY(qAbs(end.speed() - speed) < 1e-9);
        // The velocity direction agrees with the heading.
        QVERIFY(qAbs(end.velocity.x() - speed * std::sin(end.headingDeg * std::numbers::pi / 180.0)) < 1e-9);
        // Chord of a circular arc of radius v/ω through the turned angle θ: 2 (v/ω) sin(θ/2).
        const double omega = std::abs(rate) * std::numbers::pi / 180.0;
        const double chord = 2.0 * speed / omega * std::sin(omega * duration / 2.0);
        QVERIFY(qAbs((end.position - start.position).norm() - chord) < 1e-6);
        // Midway the UAV is at distance v/ω from the centre too (numerical check of the closed form).
        const Eigen::Vector2d toRight(
            std::cos(30.0 * std::numbers::pi / 180.0), -std::sin(30.0 * std::numbers::pi / 180.0));
        const Eigen::Vector2d centre = start.position + (rate > 0 ? 1.0 : -1.0) * speed / omega * toRight;
        QVERIFY(qAbs((t.stateAt(1.0 + duration / 2).position - centre).norm() - speed / omega) < 1e-6);
    }

    void constantAccelerationAndHover()
    {
        const Eigen::Vector2d a(0.6, -0.25);
        const Trajectory t({ 0.0, 0.0 }, 100.0, 0.0,
            { Leg::cv(2.0, 10.0, 90.0), Leg::ca(12.0, a.x(), a.y()), Leg::hover(5.0, 2.0) });
        const TrajectoryState s0 = t.stateAt(2.0);
        const TrajectoryState s1 = t.stateAt(13.0); // 11 s into the CA leg
        QVERIFY(((s1.velocity - s0.velocity) - a * 11.0).norm() < 1e-9);
        QVERIFY(((s1.position - s0.position) - (s0.velocity * 11.0 + 0.5 * a * 121.0)).norm() < 1e-9);
        const TrajectoryState caEnd = Trajectory::propagate(s0, t.leg(1), 12.0);
        // Along-track acceleration changes speed, not heading.
        const Trajectory along(
            { 0.0, 0.0 }, 0.0, 0.0, { Leg::cv(1.0, 10.0, 135.0), Leg::caAlongTrack(5.0, 0.8) });
        QVERIFY(qAbs(along.stateAt(6.0).speed() - 14.0) < 1e-9);
        QVERIFY(qAbs(along.stateAt(6.0).headingDeg - 135.0) < 1e-9);
        // Hover: still, climbing.
        const TrajectoryState h = t.stateAt(19.0);
        QVERIFY((h.position - caEnd.position).norm() < 1e-9);
        QVERIFY(h.speed() == 0.0);
        QVERIFY(qAbs(h.altitude - 110.0) < 1e-9);
        QCOMPARE(t.duration(), 19.0);
        QCOMPARE(t.legAt(2.0), 1);
        QCOMPARE(t.legAt(18.9), 2);
    }

    void deterministicFiles()
    {
        const auto first = ExperimentSimulator::run(smallScenario(99));
        const auto second = ExperimentSimulator::run(smallScenario(99));
        QVERIFY2(first.hasValue(), qPrintable(first ? QString() : first.error().toString()));
        QVERIFY(second.hasValue());
        QTemporaryDir dirA;
        QTemporaryDir dirB;
        QVERIFY(SimulationWriter::writeAll(*first, dirA.path()).hasValue());
        QVERIFY(SimulationWriter::writeAll(*second, dirB.path()).hasValue());
        const SimulationFileNames names;
        for (const QString &name : { names.truth, names.estimates, names.sensors, names.project }) {
            QFile a(QDir(dirA.path()).filePath(name));
            QFile b(QDir(dirB.path()).filePath(name));
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            const QByteArray bytes = a.readAll();
            QVERIFY(!bytes.isEmpty());
            QCOMPARE(bytes, b.readAll());
        }
        // Another seed, other noise.
        const auto other = ExperimentSimulator::run(smallScenario(100));
        QVERIFY(SimulationWriter::estimatesCsv(*other) != SimulationWriter::estimatesCsv(*first));
        QVERIFY(SimulationWriter::truthCsv(*other) != SimulationWriter::truthCsv(*first));
    }

    void truthSampling()
    {
        Scenario s = smallScenario(5);
        s.truth.gpsCorrelationS = 0.0; // white, so the sample σ is a sharp check
        s.truth.dropProbability = 0.02;
        s.legs = { Leg::cv(600.0, 0.0, 0.0).inSegment(QStringLiteral("S1")) }; // 10 minutes still
        const auto result = ExperimentSimulator::run(s);
        QVERIFY(result.hasValue());
        const auto &fixes = result->truth.fixes;
        QCOMPARE(fixes.front().t, s.startTime);
        QCOMPARE(fixes.back().t, s.startTime + 600 * kNsPerSecond);
        // 6001 grid samples minus ~2 % drops minus the 2 s gap (21 samples).
        const int expectedKept = int((6001 - 21) * 0.98);
        QVERIFY2(qAbs(int(fixes.size()) - expectedKept) < 40, qPrintable(QString::number(fixes.size())));
        auto frame = LocalFrame::create(FrameSpec {}, kLat0, kLon0);
        QVERIFY(frame.hasValue());
        double sumSq = 0.0;
        for (size_t i = 0; i < fixes.size(); ++i) {
            QCOMPARE(fixes[i].t % (100 * kNsPerMs), 0); // 10 Hz grid, whole milliseconds
            if (i > 0)
                QVERIFY(fixes[i].t > fixes[i - 1].t);
            const double ts = nsToSeconds(fixes[i].t - s.startTime);
            QVERIFY(!(ts >= 50.0 && ts <= 52.0));
            const Eigen::Vector2d p
                = frame->toLocal(fixes[i].lat, fixes[i].lon) - frame->toLocal(kLat0, kLon0);
            sumSq += p.squaredNorm();
        }
        // Horizontal GPS error: σ = 0.3 m per axis → E‖e‖² = 2σ².
        const double sigma = std::sqrt(sumSq / double(fixes.size()) / 2.0);
        QVERIFY2(qAbs(sigma - 0.3) < 0.015, qPrintable(QString::number(sigma)));
    }

    void glitchFraction()
    {
        Scenario s = smallScenario(2024);
        s.rf.glitchProbability = 0.15;
        s.rf.glitchMinM = 100.0;
        s.rf.glitchMaxM = 300.0;
        s.legs = { Leg::ct(4000.0, 1.0).inSegment(QStringLiteral("S1")) }; // inside the hull, still
        s.truth.gaps.clear();
        const auto result = ExperimentSimulator::run(s);
        QVERIFY(result.hasValue());
        const auto &estimates = result->estimates;
        QVERIFY(estimates.size() > 3500);
        int flagged = 0;
        int farOff = 0;
        for (const SimulatedEstimate &e : estimates) {
            flagged += e.glitch ? 1 : 0;
            farOff += e.errorM > 60.0 ? 1 : 0;
        }
        const double n = double(estimates.size());
        QVERIFY2(qAbs(flagged / n - 0.15) < 0.02, qPrintable(QString::number(flagged / n)));
        // What an analyst sees: the share of estimates more than 60 m off.
        QVERIFY2(qAbs(farOff / n - 0.15) < 0.02, qPrintable(QString::number(farOff / n)));
        // ~1 Hz.
        QVERIFY(qAbs(result->detections / 4000.0 - 1.0) < 0.02);
    }

    void segmentsAndDropouts()
    {
        const auto result = ExperimentSimulator::run(smallScenario(3));
        QVERIFY(result.hasValue());
        const auto &segs = result->segments;
        QCOMPARE(int(segs.size()), 5);
        const QStringList names { QStringLiteral("take-off"), QStringLiteral("S1"), QStringLiteral("S2"),
            QStringLiteral("gap"), QStringLiteral("S3") };
        const QStringList models { QStringLiteral("excluded"), QStringLiteral("CV"), QStringLiteral("CT"),
            QStringLiteral("excluded"), QStringLiteral("CA") };
        const double starts[] = { 0.0, 10.0, 30.0, 45.0, 50.0 };
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(segs[size_t(i)].name, names[i]);
            QCOMPARE(segs[size_t(i)].model, models[i]);
            QCOMPARE(segs[size_t(i)].startS, starts[i]);
            if (i > 0)
                QVERIFY(segs[size_t(i) - 1].endS < segs[size_t(i)].startS);
        }
        QCOMPARE(segs.back().endS, 60.0); // the final hover is in no segment
        // No estimate inside the rfDropout leg (45–50 s).
        for (const SimulatedEstimate &e : result->estimates) {
            const double t = nsToSeconds(e.fix.t - smallScenario(3).startTime);
            QVERIFY2(!(t >= 45.0 && t < 50.0), qPrintable(QString::number(t)));
        }
    }

    void fileFormats()
    {
        const auto result = ExperimentSimulator::run(smallScenario(11));
        QVERIFY(result.hasValue());
        const QList<QByteArray> truth = SimulationWriter::truthCsv(*result).split('\n');
        QCOMPARE(truth.first(), QByteArray("time,lat,lon,alt"));
        const QRegularExpression row(QStringLiteral("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}Z,-?"
                                                    "\\d+\\.\\d{8},-?\\d+\\.\\d{8},-?\\d+\\.\\d\\d$"));
        QVERIFY(row.match(QString::fromLatin1(truth[1])).hasMatch());
        QCOMPARE(truth[1].left(24), QByteArray("2024-05-14T14:00:00.000Z"));
        QVERIFY(truth.last().isEmpty()); // ends with a newline
        const QList<QByteArray> estimates = SimulationWriter::estimatesCsv(*result).split('\n');
        QCOMPARE(estimates.first(), QByteArray("time,lat,lon,sigma_m"));
        QVERIFY(row.match(QString::fromLatin1(estimates[1])).hasMatch());
        QCOMPARE(SimulationWriter::sensorsCsv(*result).split('\n').first(), QByteArray("name,lat,lon,alt"));
        QCOMPARE(SimulationWriter::isoTime(1'715'695'387'120'000'000LL),
            QStringLiteral("2024-05-14T14:03:07.120Z"));
    }
};

QTEST_GUILESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
