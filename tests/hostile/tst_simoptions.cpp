// Hostile input against the built skytrace-sim binary (issue #29, "nothing absurd is ever printed as a
// result"): every option value that would give no estimates or absurd ones is refused with exit 1,
// sensor files that cannot locate the flight and simulations that made no estimate with exit 2, each
// as one stderr line naming the option or the file and the reason, and without writing a project. A
// square layout and a sensor file on a flight across the antimeridian stay on the flight.

#include "hostilerun.h"

#include "data/track.h"
#include "io/trackreader.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

using namespace skytrace;
using namespace skytrace::test;

namespace {

const QString kSimBinary = QStringLiteral(SKYTRACE_BINARY_DIR "/tools/skytrace-sim");

Run runSim(const QStringList &args) { return runProgram(kSimBinary, args, 120000); }

// Great-circle distance on the mean Earth sphere (m), written here independently of the simulator.
double haversineM(double lat1, double lon1, double lat2, double lon2)
{
    const double rad = std::numbers::pi / 180.0;
    const double a = std::pow(std::sin((lat2 - lat1) * rad / 2.0), 2)
        + std::cos(lat1 * rad) * std::cos(lat2 * rad) * std::pow(std::sin((lon2 - lon1) * rad / 2.0), 2);
    return 2.0 * 6371008.8 * std::asin(std::min(1.0, std::sqrt(a)));
}

double distanceToFlightM(const Track &truth, double lat, double lon)
{
    double nearest = std::numeric_limits<double>::infinity();
    for (const GeoFix &f : truth.fixes)
        nearest = std::min(nearest, haversineM(lat, lon, f.lat, f.lon));
    return nearest;
}

// Four sensors around truthCsv()'s flight (35.77 N, from 78.66 W 600 m east).
const QByteArray kGoodSensors = "name,lat,lon,alt\nA,35.769,-78.661,100\nB,35.771,-78.661,100\n"
                                "C,35.771,-78.652,100\nD,35.769,-78.652,100\n";

// A 60 s flight at 10 m/s due east across the antimeridian near Fiji (lat -17), 10 Hz.
QByteArray antimeridianTruthCsv()
{
    QByteArray csv = "time,lat,lon,alt\n";
    const double degPerM = 1.0 / (111320.0 * std::cos(17.0 * std::numbers::pi / 180.0));
    for (int i = 0; i <= 600; ++i) {
        const double t = i * 0.1;
        double lon = 179.997 + 10.0 * t * degPerM;
        if (lon > 180.0)
            lon -= 360.0;
        csv += QStringLiteral("2024-05-14T14:00:%1Z,-17.0,%2,20\n")
                   .arg(t, 6, 'f', 3, QLatin1Char('0'))
                   .arg(lon, 0, 'f', 9)
                   .toUtf8();
    }
    return csv;
}

// A flight logged every 5 s: every detection falls in a gap longer than 1 s, so no estimate.
QByteArray gappyTruthCsv()
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int t = 0; t <= 60; t += 5)
        csv += QStringLiteral("2024-05-14T14:00:%1.000Z,35.77,%2,100\n")
                   .arg(t, 2, 10, QLatin1Char('0'))
                   .arg(-78.66 + t * 10.0 / 90000.0, 0, 'f', 9)
                   .toUtf8();
    return csv;
}

// A ring of 120 km radius around 10 N 20 E: its middle, where a layout goes, is 120 km from every fix.
QByteArray ringTruthCsv()
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int i = 0; i < 400; ++i) {
        const double a = i * 2.0 * std::numbers::pi / 400.0;
        const double t = i * 0.5;
        csv += QStringLiteral("2024-05-14T14:%1:%2Z,%3,%4,50\n")
                   .arg(int(t / 60.0), 2, 10, QLatin1Char('0'))
                   .arg(std::fmod(t, 60.0), 6, 'f', 3, QLatin1Char('0'))
                   .arg(10.0 + 120.0 / 111.32 * std::sin(a), 0, 'f', 6)
                   .arg(20.0 + 120.0 / (111.32 * std::cos(10.0 * std::numbers::pi / 180.0)) * std::cos(a), 0,
                       'f', 6)
                   .toUtf8();
    }
    return csv;
}

Track readTruth(const QString &path)
{
    auto track = readTrack(path, InputRole::Truth);
    if (!track)
        qFatal("cannot read %s", qPrintable(track.error().toString()));
    return *track;
}

} // namespace

class TestSimOptions : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY2(QFileInfo(kSimBinary).isExecutable(), qPrintable(kSimBinary + QStringLiteral(" not built")));
    }

    // args: TRUTH, SENSORS and OUT stand for the files written here; expect: the first string names the
    // option or file, the others must all be on the line too.
    void refused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QByteArray>("truth"); // empty: truthCsv()
        QTest::addColumn<QByteArray>("sensors"); // written to sensors.csv
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QStringList>("expect");

        const QStringList truthOut = { QStringLiteral("--truth"), QStringLiteral("TRUTH"),
            QStringLiteral("--out"), QStringLiteral("OUT") };
        const auto option
            = [&](const char *tag, const QString &name, const QString &value, const QStringList &expect) {
                  QTest::newRow(tag) << (truthOut + QStringList { name, value }) << QByteArray()
                                     << kGoodSensors << 1 << expect;
              };
        const QString rate = QStringLiteral("--rate-hz");
        const QString rateRange = QStringLiteral("0.1 to 20 Hz");
        option(
            "rate 1e-9", rate, QStringLiteral("1e-9"), { rate, rateRange, QStringLiteral("out of range") });
        option("rate 0", rate, QStringLiteral("0"), { rate, rateRange });
        option("rate -1", rate, QStringLiteral("-1"), { rate, rateRange });
        option("rate 100", rate, QStringLiteral("100"), { rate, rateRange });
        option("rate inf", rate, QStringLiteral("inf"), { rate, rateRange });
        option("rate nan", rate, QStringLiteral("nan"), { rate, rateRange });
        option("rate 1e300", rate, QStringLiteral("1e300"), { rate, rateRange });
        option(
            "rate text", rate, QStringLiteral("fast"), { rate, rateRange, QStringLiteral("not a number") });
        const QString sigma = QStringLiteral("--timing-sigma-ns");
        const QString sigmaRange = QStringLiteral("0 to 1000 ns");
        option("sigma 1e12", sigma, QStringLiteral("1e12"),
            { sigma, sigmaRange, QStringLiteral("out of range") });
        option("sigma inf", sigma, QStringLiteral("inf"), { sigma, sigmaRange });
        option("sigma 1e300", sigma, QStringLiteral("1e300"), { sigma, sigmaRange });
        option("sigma nan", sigma, QStringLiteral("nan"), { sigma, sigmaRange });
        option("sigma -1", sigma, QStringLiteral("-1"), { sigma, sigmaRange });
        const QString glitch = QStringLiteral("--glitch-rate");
        const QString glitchRange = QStringLiteral("0 to 1");
        option("glitch -0.1", glitch, QStringLiteral("-0.1"), { glitch, glitchRange });
        option("glitch 1.5", glitch, QStringLiteral("1.5"), { glitch, glitchRange });
        option("glitch nan", glitch, QStringLiteral("nan"), { glitch, glitchRange });
        option("glitch inf", glitch, QStringLiteral("-inf"), { glitch, glitchRange });
        const QString seed = QStringLiteral("--seed");
        const QString seedRange = QStringLiteral("0 to 18446744073709551615");
        option("seed -1", seed, QStringLiteral("-1"), { seed, seedRange });
        option("seed 1.5", seed, QStringLiteral("1.5"), { seed, seedRange });
        option("seed 2^64", seed, QStringLiteral("18446744073709551616"), { seed, seedRange });
        option("seed text", seed, QStringLiteral("abc"), { seed, seedRange });
        const QString layout = QStringLiteral("--sensor-layout");
        const QString layoutRange = QStringLiteral("10 to 100000 m");
        option("layout circle", layout, QStringLiteral("circle:300"), { layout, layoutRange });
        option("layout square:5", layout, QStringLiteral("square:5"), { layout, layoutRange });
        option("layout square:inf", layout, QStringLiteral("square:inf"), { layout, layoutRange });
        option("layout square:1e9", layout, QStringLiteral("square:1e9"), { layout, layoutRange });
        option("layout square:nan", layout, QStringLiteral("square:nan"), { layout, layoutRange });

        const auto usage = [&](const char *tag, const QStringList &args, const QStringList &expect) {
            QTest::newRow(tag) << args << QByteArray() << kGoodSensors << 1 << expect;
        };
        usage("no mode", { QStringLiteral("--out"), QStringLiteral("OUT") },
            { QStringLiteral("--demo"), QStringLiteral("--truth") });
        usage("both modes", truthOut + QStringList { QStringLiteral("--demo") },
            { QStringLiteral("--demo"), QStringLiteral("--truth") });
        usage("no out", { QStringLiteral("--truth"), QStringLiteral("TRUTH") },
            { QStringLiteral("--out"), QStringLiteral("required") });
        usage("empty truth",
            { QStringLiteral("--truth"), QString(), QStringLiteral("--out"), QStringLiteral("OUT") },
            { QStringLiteral("--truth"), QStringLiteral("non-empty") });
        usage("sensors and layout",
            truthOut
                + QStringList { QStringLiteral("--sensors"), QStringLiteral("SENSORS"), layout,
                    QStringLiteral("square:300") },
            { QStringLiteral("--sensors"), QStringLiteral("--sensor-layout") });
        usage("rate with demo",
            { QStringLiteral("--demo"), QStringLiteral("--out"), QStringLiteral("OUT"), rate,
                QStringLiteral("2") },
            { rate, QStringLiteral("--truth only") });
        usage("positional argument", truthOut + QStringList { QStringLiteral("extra") },
            { QStringLiteral("extra"), QStringLiteral("unexpected") });
        usage("unknown option", truthOut + QStringList { QStringLiteral("--rate"), QStringLiteral("2") },
            { QStringLiteral("rate"), QStringLiteral("unknown option") });
        usage("missing value", truthOut + QStringList { rate }, { rate, QStringLiteral("missing value") });

        // Bad input: exit 2, the file named as "file: problem".
        const QStringList withSensors
            = truthOut + QStringList { QStringLiteral("--sensors"), QStringLiteral("SENSORS") };
        const auto sensors = [&](const char *tag, const QByteArray &csv, const QStringList &expect) {
            QTest::newRow(tag) << withSensors << QByteArray() << csv << 2
                               << (QStringList { QStringLiteral("sensors.csv: ") } + expect);
        };
        QByteArray atZero = kGoodSensors;
        atZero.replace("B,35.771,-78.661", "B,0,0");
        sensors("sensor at 0,0", atZero, { QStringLiteral("sensor \"B\""), QStringLiteral("0, 0") });
        QByteArray far = kGoodSensors;
        far.replace("D,35.769,-78.652", "D,37.769,-78.652");
        sensors("sensor 222 km away", far,
            { QStringLiteral("sensor \"D\" is 22"), QStringLiteral("km from the flight"),
                QStringLiteral("100 km") });
        QByteArray farAway = kGoodSensors;
        farAway.replace("C,35.771,-78.652", "C,-35.771,101.348");
        sensors("sensor at the antipode", farAway,
            { QStringLiteral("sensor \"C\""), QStringLiteral("from the flight") });
        sensors("two sensors", "name,lat,lon\nA,35.769,-78.661\nB,35.771,-78.661\n",
            { QStringLiteral("2 sensors"), QStringLiteral("at least 3") });
        QByteArray same = kGoodSensors;
        same.replace("C,35.771,-78.652", "C,35.771,-78.661");
        sensors("two at one place", same,
            { QStringLiteral("sensor \"B\""), QStringLiteral("sensor \"C\""), QStringLiteral("same place") });
        QTest::newRow("missing sensors file")
            << (truthOut + QStringList { QStringLiteral("--sensors"), QStringLiteral("OUT/../nowhere.csv") })
            << QByteArray() << kGoodSensors << 2 << QStringList { QStringLiteral("nowhere.csv: ") };
        QTest::newRow("missing truth file")
            << QStringList { QStringLiteral("--truth"), QStringLiteral("OUT/../nothing.csv"),
                   QStringLiteral("--out"), QStringLiteral("OUT") }
            << QByteArray() << kGoodSensors << 2 << QStringList { QStringLiteral("nothing.csv: ") };
        QTest::newRow("layout off a ring flight")
            << truthOut << ringTruthCsv() << kGoodSensors << 2
            << QStringList { QStringLiteral("--sensor-layout square:300 on "), QStringLiteral("truth.csv"),
                   QStringLiteral("120 km from the flight") };
        QTest::newRow("no estimate: gaps") << truthOut << gappyTruthCsv() << kGoodSensors << 2
                                           << QStringList { QStringLiteral("truth.csv: "),
                                                  QStringLiteral("no RF estimate"), QStringLiteral("gaps") };
    }

    void refused()
    {
        QFETCH(QStringList, args);
        QFETCH(QByteArray, truth);
        QFETCH(QByteArray, sensors);
        QFETCH(int, exitCode);
        QFETCH(QStringList, expect);
        QTemporaryDir dir;
        const QString truthPath = dir.filePath(QStringLiteral("truth.csv"));
        const QString sensorsPath = dir.filePath(QStringLiteral("sensors.csv"));
        const QString out = dir.filePath(QStringLiteral("out"));
        writeFile(truthPath, truth.isEmpty() ? truthCsv() : truth);
        writeFile(sensorsPath, sensors);
        for (QString &a : args) {
            if (a == QLatin1String("TRUTH"))
                a = truthPath;
            else if (a == QLatin1String("SENSORS"))
                a = sensorsPath;
            else
                a.replace(QLatin1String("OUT"), out);
        }
        const Run r = runSim(args);
        QVERIFY2(r.exitCode == exitCode,
            qPrintable(QStringLiteral("exit %1, expected %2: %3").arg(r.exitCode).arg(exitCode).arg(r.err)));
        checkOneLine(r, expect.front(), expect.size() > 1 ? expect[1] : expect.front());
        for (const QString &s : expect)
            QVERIFY2(r.err.contains(s, Qt::CaseInsensitive),
                qPrintable(QStringLiteral("no %1 in %2").arg(s, r.err)));
        // Nothing written: no project, no estimates.
        QVERIFY2(QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot).isEmpty(),
            qPrintable(QDir(out).entryList().join(QLatin1Char(' '))));
    }

    // The options at the ends of their ranges still simulate (the checks refuse no sane value).
    void limitsAreAccepted_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::newRow("slowest rate") << QStringList { QStringLiteral("--rate-hz"), QStringLiteral("0.1") };
        QTest::newRow("fastest rate") << QStringList { QStringLiteral("--rate-hz"), QStringLiteral("20") };
        QTest::newRow("no timing noise")
            << QStringList { QStringLiteral("--timing-sigma-ns"), QStringLiteral("0") };
        QTest::newRow("all glitches") << QStringList { QStringLiteral("--glitch-rate"), QStringLiteral("1") };
        QTest::newRow("largest seed")
            << QStringList { QStringLiteral("--seed"), QStringLiteral("18446744073709551615") };
    }

    void limitsAreAccepted()
    {
        QFETCH(QStringList, options);
        QTemporaryDir dir;
        const QString truthPath = dir.filePath(QStringLiteral("truth.csv"));
        writeFile(truthPath, truthCsv());
        const QString out = dir.filePath(QStringLiteral("out"));
        const Run r = runSim(QStringList { QStringLiteral("--truth"), truthPath, QStringLiteral("--out"), out,
                                 QStringLiteral("--quiet") }
            + options);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/truth-rf.skytrace.json")));
    }

    // square:300 on a flight from 179.997 E to 179.997 W: the sensors stand around the flight, not
    // on the other side of the Earth, and the estimates land on the flight.
    void squareLayoutAcrossTheAntimeridian()
    {
        QTemporaryDir dir;
        const QString truthPath = dir.filePath(QStringLiteral("fiji.csv"));
        writeFile(truthPath, antimeridianTruthCsv());
        const Track truth = readTruth(truthPath);
        QVERIFY(truth.fixes.front().lon > 179.0 && truth.fixes.back().lon < -179.0);
        const QString out = dir.filePath(QStringLiteral("out"));
        const Run r = runSim({ QStringLiteral("--truth"), truthPath, QStringLiteral("--sensor-layout"),
            QStringLiteral("square:300"), QStringLiteral("--out"), out, QStringLiteral("--quiet") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(out + QStringLiteral("/fiji-rf.skytrace.json")));
        auto sensors = readSensors(out + QStringLiteral("/fiji-rf-sensors.csv"));
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(int(sensors->size()), 4);
        for (const Sensor &s : *sensors) {
            const double d = distanceToFlightM(truth, s.lat, s.lon);
            QVERIFY2(d < 1000.0, qPrintable(QStringLiteral("%1 is %2 m from the flight").arg(s.name).arg(d)));
        }
        // Centred: the square's corners are ~212 m from the flight's middle (the flight is 600 m long).
        const GeoFix &middle = truth.fixes[truth.fixes.size() / 2];
        for (const Sensor &s : *sensors) {
            const double d = haversineM(s.lat, s.lon, middle.lat, middle.lon);
            QVERIFY2(std::abs(d - 150.0 * std::sqrt(2.0)) < 5.0, qPrintable(QString::number(d)));
        }
        checkEstimatesOnTheFlight(out + QStringLiteral("/fiji-rf-estimates.csv"), truth);
    }

    // A sensors file whose network straddles the antimeridian simulates in a frame on the flight.
    void sensorFileAcrossTheAntimeridian()
    {
        QTemporaryDir dir;
        const QString truthPath = dir.filePath(QStringLiteral("fiji.csv"));
        writeFile(truthPath, antimeridianTruthCsv());
        const Track truth = readTruth(truthPath);
        const QString sensorsPath = dir.filePath(QStringLiteral("sensors.csv"));
        writeFile(sensorsPath,
            "name,lat,lon,alt\nW,-17.0015,179.996,20\nE,-17.0015,-179.996,20\n"
            "NE,-16.9985,-179.996,20\nNW,-16.9985,179.996,20\n");
        const QString out = dir.filePath(QStringLiteral("out"));
        const Run r = runSim({ QStringLiteral("--truth"), truthPath, QStringLiteral("--sensors"), sensorsPath,
            QStringLiteral("--out"), out, QStringLiteral("--quiet") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        checkEstimatesOnTheFlight(out + QStringLiteral("/fiji-rf-estimates.csv"), truth);
    }

    // A sensors file with the flight on its axis of symmetry: seed 1 once gave an estimate 130 km off
    // (the far branch of the hyperbolae, with 15 ns of noise); now no estimate leaves the flight.
    void sensorFileEstimatesStayOnTheFlight_data()
    {
        QTest::addColumn<QString>("seed");
        for (const char *seed : { "1", "2", "3", "4", "5" })
            QTest::newRow(seed) << QString::fromLatin1(seed);
    }

    void sensorFileEstimatesStayOnTheFlight()
    {
        QFETCH(QString, seed);
        QTemporaryDir dir;
        const QString truthPath = dir.filePath(QStringLiteral("truth.csv"));
        writeFile(truthPath, truthCsv());
        const QString sensorsPath = dir.filePath(QStringLiteral("sensors.csv"));
        writeFile(sensorsPath, kGoodSensors);
        const QString out = dir.filePath(QStringLiteral("out"));
        const Run r = runSim({ QStringLiteral("--truth"), truthPath, QStringLiteral("--sensors"), sensorsPath,
            QStringLiteral("--out"), out, QStringLiteral("--seed"), seed, QStringLiteral("--quiet") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        checkEstimatesOnTheFlight(out + QStringLiteral("/truth-rf-estimates.csv"), readTruth(truthPath));
    }

private:
    // Most estimates within 100 m of the flight (the 10 % glitches land 70–200 m off), none 1 km off.
    static void checkEstimatesOnTheFlight(const QString &path, const Track &truth)
    {
        auto estimates = readTrack(path, InputRole::Estimates);
        QVERIFY2(estimates, qPrintable(estimates ? QString() : estimates.error().toString()));
        QVERIFY(estimates->fixes.size() > 40);
        int near = 0;
        for (const GeoFix &e : estimates->fixes) {
            const double d = distanceToFlightM(truth, e.lat, e.lon);
            QVERIFY2(d < 1000.0, qPrintable(QStringLiteral("estimate %1 m from the flight").arg(d)));
            near += d < 100.0 ? 1 : 0;
        }
        QVERIFY2(near > int(0.8 * double(estimates->fixes.size())), qPrintable(QString::number(near)));
    }
};

QTEST_GUILESS_MAIN(TestSimOptions)
#include "tst_simoptions.moc"
