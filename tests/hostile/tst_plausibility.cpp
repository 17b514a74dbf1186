// Geography that every reader accepts and that still cannot be an experiment (issue #29, "nothing
// absurd is ever printed as a result"), against the real `skytrace --headless` binary. Each case gave
// exit 0 and wrong numbers before: sensors on both sides of 180° (the frame origin on the far side of
// the Earth), a sensor at 0, 0 (the origin 4,000 km away), a geocentric frame.crs used as a plane,
// estimates thousands of km from the truth (swapped or negated columns, a GeoJSON declaring EPSG:3857
// over degrees, one column mapped twice), the truth given as the estimates, a truth whose local times
// were read in the wrong zone (no pair at all). Now the run refuses (exit 2, one line naming the file
// and the reason) or warns and gives the numbers of the same experiment without the fault.

#include "hostilerun.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

#include <unistd.h>

namespace {

using namespace skytrace::test;

// hostilerun.h's times: seconds after 14:00 on 2024-05-14 (a whole day later for t ≥ 86400).
QString time(double t)
{
    const int day = 14 + int(t / 86400.0);
    t -= 86400.0 * (day - 14);
    return QStringLiteral("2024-05-%1T14:00:%2Z").arg(day).arg(t, 6, 'f', 3, QLatin1Char('0'));
}

// An estimate's three cells with a fault: lat and lon swapped, or one of them negated.
QString swappedRow(const QString &t, const QString &lat, const QString &lon)
{
    return QStringLiteral("%1,%2,%3").arg(t, lon, lat);
}
QString lonNegatedRow(const QString &t, const QString &lat, const QString &lon)
{
    return QStringLiteral("%1,%2,%3").arg(t, lat, lon.mid(1)); // -78.66 → 78.66
}
QString latTwiceRow(const QString &t, const QString &lat, const QString &)
{
    return QStringLiteral("%1,%2,%2").arg(t, lat);
}
QString latNegatedRow(const QString &t, const QString &lat, const QString &lon)
{
    return QStringLiteral("%1,-%2,%3").arg(t, lat, lon);
}

double wrapLon(double lon) { return lon > 180.0 ? lon - 360.0 : lon; }

// hostilerun.h's flight (60 s east at 10 m/s along 35.77°N, truth at 10 Hz, estimates at 1 Hz 0.0001°
// north of it) with its start at longitude `lon0`, across ±180° when lon0 is near it.
QByteArray truthAt(double lon0)
{
    QByteArray csv = "time,lat,lon,alt\n";
    for (int i = 0; i <= 600; ++i) {
        const double t = i * 0.1;
        csv += (time(t)
            + QStringLiteral(",35.77,%1,100\n").arg(wrapLon(lon0 + t * 10.0 / 90000.0), 0, 'f', 9))
                   .toUtf8();
    }
    return csv;
}

QByteArray estimatesAt(double lon0)
{
    QByteArray csv = "time,lat,lon\n";
    for (int i = 1; i < 60; ++i) {
        const double t = i + 0.05;
        csv += (time(t) + QStringLiteral(",35.7701,%1\n").arg(wrapLon(lon0 + t * 10.0 / 90000.0), 0, 'f', 9))
                   .toUtf8();
    }
    return csv;
}

// The estimates of estimatesCsv() with a fault: `row` makes the three cells of one estimate from its
// time, lat and lon.
using Row = QString (*)(const QString &t, const QString &lat, const QString &lon);
QByteArray faultyEstimates(QByteArray header, Row row, double shiftS = 0.0)
{
    QByteArray csv = header + '\n';
    for (int i = 1; i < 60; ++i) {
        const double t = i + 0.05;
        csv += row(time(t + shiftS), QStringLiteral("35.7701"),
                   QString::number(-78.66 + t * 10.0 / 90000.0, 'f', 9))
                   .toUtf8()
            + '\n';
    }
    return csv;
}

// The estimates as a GeoJSON that declares EPSG:3857 (metres) and holds degrees.
QByteArray geoJsonDegreesAs3857()
{
    QByteArray json = R"({"type": "FeatureCollection",
        "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::3857"}}, "features": [)";
    for (int i = 1; i < 60; ++i) {
        const double t = i + 0.05;
        json += QStringLiteral(R"(%1{"type": "Feature", "properties": {"time": "%2"},
            "geometry": {"type": "Point", "coordinates": [%3, 35.7701]}})")
                    .arg(i > 1 ? QStringLiteral(",") : QString(), time(t))
                    .arg(-78.66 + t * 10.0 / 90000.0, 0, 'f', 9)
                    .toUtf8();
    }
    return json + "]}\n";
}

const QString kRfInput = QStringLiteral(R"({"path": "rf.csv"})");

// A project over gps.csv with the given "estimates" and "sensors" values (JSON) and more keys.
QByteArray project(const QString &estimates = kRfInput,
    const QString &sensors = QStringLiteral(
        R"([{"name": "A", "lat": 35.769, "lon": -78.661}, {"name": "B", "lat": 35.771, "lon": -78.659}])"),
    const QString &extra = {})
{
    return QStringLiteral(
        R"({"skytrace": 1, "truth": {"path": "gps.csv"}, "estimates": %1, "sensors": %2%3})")
        .arg(estimates, sensors, extra)
        .toUtf8();
}

QJsonObject readReport(const QString &out)
{
    QFile f(out + QStringLiteral("/report.json"));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

double rfRawMean(const QJsonObject &report)
{
    return report.value(QStringLiteral("overall"))
        .toObject()
        .value(QStringLiteral("rf_raw"))
        .toObject()
        .value(QStringLiteral("mean"))
        .toDouble(std::nan(""));
}

// The error of an estimate 0.0001° north of the truth: the meridian arc M Δφ, with
// M = a(1-e²)/(1-e² sin²φ)^1.5 (WGS84) at the middle latitude.
double northOffsetError()
{
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
    const double s = std::sin(35.77005 * std::numbers::pi / 180.0);
    return a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5) * 0.0001 * std::numbers::pi / 180.0;
}

} // namespace

class TestPlausibility : public QObject
{
    Q_OBJECT
    QTemporaryDir m_root;
    int m_case = 0;

    // A fresh folder with hostilerun.h's good truth (gps.csv) and estimates (rf.csv).
    QString caseDir()
    {
        const QString dir = m_root.filePath(QString::number(++m_case));
        QDir().mkpath(dir);
        writeFile(dir + QStringLiteral("/gps.csv"), truthCsv());
        writeFile(dir + QStringLiteral("/rf.csv"), estimatesCsv());
        return dir;
    }

    Run run(const QString &dir, const QString &out)
    {
        return runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            dir + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out,
            QStringLiteral("--formats"), QStringLiteral("svg") });
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_root.isValid());
        QVERIFY2(QFile::exists(kBinary), qPrintable(kBinary));
    }

    // Case 1: sensors at 179.999 and -179.999. The mean of their longitudes, 0, put the ENU origin on
    // the far side of the Earth and the errors came out 10.39 m instead of 11.06 m. The run across
    // ±180° must give the errors of the same flight anywhere else, and the meridian arc's.
    void antimeridianGivesTheErrorsOfTheSameFlightElsewhere()
    {
        double means[2] = {};
        const double starts[2] = { 179.997, -78.663 }; // across ±180°; the same flight over Raleigh
        for (int k = 0; k < 2; ++k) {
            const QString d = caseDir();
            const double lon0 = starts[k];
            writeFile(d + QStringLiteral("/gps.csv"), truthAt(lon0));
            writeFile(d + QStringLiteral("/rf.csv"), estimatesAt(lon0));
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                project(kRfInput,
                    QStringLiteral(
                        R"([{"name": "A", "lat": 35.769, "lon": %1}, {"name": "B", "lat": 35.771, "lon": %2}])")
                        .arg(wrapLon(lon0 + 0.002), 0, 'f', 3)
                        .arg(wrapLon(lon0 + 0.004), 0, 'f', 3)));
            const QString out = d + QStringLiteral("/out");
            const Run r = run(d, out);
            QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err)));
            const QJsonObject report = readReport(out);
            means[k] = rfRawMean(report);
            QCOMPARE(
                report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("paired")).toInt(),
                59);
            if (k == 0) { // the origin is between the sensors, at 180°
                const double originLon = report.value(QStringLiteral("frame"))
                                             .toObject()
                                             .value(QStringLiteral("origin_lon"))
                                             .toDouble();
                QVERIFY2(std::abs(std::remainder(originLon - 180.0, 360.0)) < 1e-9,
                    qPrintable(QString::number(originLon)));
            }
        }
        qInfo("RF mean error across 180°: %.6f m, over Raleigh: %.6f m, meridian arc: %.6f m", means[0],
            means[1], northOffsetError());
        QVERIFY2(
            std::abs(means[0] - means[1]) < 1e-6, qPrintable(QString::number(means[0] - means[1], 'g', 6)));
        QVERIFY2(
            std::abs(means[0] - northOffsetError()) < 0.01, qPrintable(QString::number(means[0], 'f', 6)));
    }

    // Refused: exit 2 and one line naming the file at fault and saying why.
    void refused_data()
    {
        QTest::addColumn<QString>("dir");
        QTest::addColumn<QString>("file"); // the line names it
        QTest::addColumn<QStringList>("problems"); // and says each of these

        const auto withProject = [this](const QByteArray &json) {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"), json);
            return d;
        };
        // Case 3: frame.crs must be a projected CRS in metres.
        const auto withCrs = [&](const QString &crs) {
            return withProject(project(kRfInput, QStringLiteral("[]"),
                QStringLiteral(R"(, "frame": {"type": "crs", "crs": "%1"})").arg(crs)));
        };
        const QString kPlane = QStringLiteral("projected CRS in metres");
        QTest::newRow("frame.crs geocentric (EPSG:4978)")
            << withCrs(QStringLiteral("EPSG:4978")) << "p.skytrace.json"
            << QStringList { QStringLiteral("\"frame.crs\" \"EPSG:4978\" is geocentric"), kPlane };
        QTest::newRow("frame.crs geographic 3-D (EPSG:4979)")
            << withCrs(QStringLiteral("EPSG:4979")) << "p.skytrace.json"
            << QStringList { QStringLiteral("\"frame.crs\""), QStringLiteral("geographic 3-D"), kPlane };
        QTest::newRow("frame.crs in US feet (EPSG:2264)")
            << withCrs(QStringLiteral("EPSG:2264")) << "p.skytrace.json"
            << QStringList { QStringLiteral("\"frame.crs\""), QStringLiteral("not metres") };

        // Case 4: estimates thousands of km from the truth, with the likely cause.
        const auto withEstimates
            = [&](const QByteArray &csv, const QString &estimates = kRfInput, const QString &extra = {}) {
                  const QString d = withProject(project(estimates, QStringLiteral("[]"), extra));
                  writeFile(d + QStringLiteral("/rf.csv"), csv);
                  return d;
              };
        const QString kFar = QStringLiteral("not estimates of this flight");
        QTest::newRow("lat and lon swapped under a correct header")
            << withEstimates(faultyEstimates("time,lat,lon", swappedRow)) << "rf.csv"
            << QStringList { kFar, QStringLiteral("lat and lon look swapped") };
        QTest::newRow("sign error on lon")
            << withEstimates(faultyEstimates("time,lat,lon", lonNegatedRow)) << "rf.csv"
            << QStringList { kFar, QStringLiteral("longitude's sign looks wrong") };
        QTest::newRow("sign error on lat")
            << withEstimates(faultyEstimates("time,lat,lon", latNegatedRow)) << "rf.csv"
            << QStringList { kFar, QStringLiteral("latitude's sign looks wrong") };
        // (Mapping one column to both, "columns": {"lat": "lat", "lon": "lat"}, is refused when the
        // project is read; the same values in both columns are not.)
        QTest::newRow("lat copied into the lon column")
            << withEstimates(faultyEstimates("time,lat,lon", latTwiceRow)) << "rf.csv"
            << QStringList { kFar, QStringLiteral("lat equals lon in every row") };
        {
            const QString d
                = withProject(project(QStringLiteral(R"({"path": "rf.geojson"})"), QStringLiteral("[]")));
            writeFile(d + QStringLiteral("/rf.geojson"), geoJsonDegreesAs3857());
            QTest::newRow("GeoJSON declaring EPSG:3857 over degrees")
                << d << "rf.geojson" << QStringList { kFar, QStringLiteral("degrees read as metres") };
        }
        QTest::newRow("swapped, and a day off in time")
            << withEstimates(faultyEstimates("time,lat,lon", swappedRow, 86400.0)) << "rf.csv"
            << QStringList { QStringLiteral("pair with none of it in time"),
                   QStringLiteral("lat and lon look swapped") };
        QTest::newRow("swapped, clock offset auto")
            << withEstimates(faultyEstimates("time,lat,lon", swappedRow), kRfInput,
                   QStringLiteral(R"(, "alignment": {"offset_s": "auto"})"))
            << "rf.csv" << QStringList { kFar, QStringLiteral("lat and lon look swapped") };

        // Case 5: the truth as the estimates.
        QTest::newRow("the truth file itself")
            << withProject(project(QStringLiteral(R"("gps.csv")"), QStringLiteral("[]"))) << "gps.csv"
            << QStringList { QStringLiteral("the estimates are the truth file itself") };
        {
            const QString d = withProject(project(kRfInput, QStringLiteral("[]")));
            QFile::remove(d + QStringLiteral("/rf.csv"));
            QVERIFY(::link(QFile::encodeName(d + QStringLiteral("/gps.csv")).constData(),
                        QFile::encodeName(d + QStringLiteral("/rf.csv")).constData())
                == 0);
            QTest::newRow("a hard link to the truth")
                << d << "rf.csv" << QStringList { QStringLiteral("the estimates are the truth file itself") };
        }
        {
            const QString d = withProject(project(kRfInput, QStringLiteral("[]")));
            QFile::remove(d + QStringLiteral("/rf.csv"));
            QVERIFY(QFile::link(QStringLiteral("gps.csv"), d + QStringLiteral("/rf.csv")));
            QTest::newRow("a symbolic link to the truth")
                << d << "rf.csv" << QStringList { QStringLiteral("the estimates are the truth file itself") };
        }
        QTest::newRow("a copy of the truth") << withEstimates(truthCsv()) << "rf.csv"
                                             << QStringList { QStringLiteral("coincide with the truth"),
                                                    QStringLiteral("601 of 601 paired points") };
    }
    void refused()
    {
        QFETCH(QString, dir);
        QFETCH(QString, file);
        QFETCH(QStringList, problems);
        const QString out = dir + QStringLiteral("/out");
        const Run r = run(dir, out);
        qInfo("%s", qPrintable(r.err.trimmed()));
        QVERIFY2(
            r.exitCode == 2, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        for (const QString &problem : problems)
            checkOneLine(r, file, problem);
        QVERIFY2(!QFileInfo::exists(out), "an output folder was left behind");
    }

    // Warned about, and the numbers are those of the experiment without the fault.
    void warned_data()
    {
        QTest::addColumn<QString>("dir");
        QTest::addColumn<QString>("file"); // the warning names it
        QTest::addColumn<QString>("problem"); // and says this
        QTest::addColumn<int>("sensors"); // sensors left in the run

        const QString kGood = QStringLiteral(
            R"({"name": "A", "lat": 35.769, "lon": -78.661}, {"name": "B", "lat": 35.771, "lon": -78.659})");
        const auto withSensors = [this](const QString &sensors, const QByteArray &sensorsCsv = {}) {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"), project(kRfInput, sensors));
            if (!sensorsCsv.isEmpty())
                writeFile(d + QStringLiteral("/sensors.csv"), sensorsCsv);
            return d;
        };
        // Case 2: a sensor at 0, 0 moved the origin by 4,000 km and changed the errors.
        QTest::newRow("inline sensor at 0, 0")
            << withSensors(QStringLiteral("[%1, {\"name\": \"Z\", \"lat\": 0, \"lon\": 0}]").arg(kGood))
            << "p.skytrace.json"
            << "sensor \"Z\" at 0, 0 (no fix): dropped" << 2;
        QTest::newRow("inline sensor on another continent") << withSensors(
            QStringLiteral("[%1, {\"name\": \"Paris\", \"lat\": 48.85, \"lon\": 2.35}]").arg(kGood))
                                                            << "p.skytrace.json"
                                                            << "km from the flight: dropped" << 2;
        const QByteArray kGoodCsv = "name,lat,lon\nA,35.769,-78.661\nB,35.771,-78.659\n";
        QTest::newRow("sensors file: a sensor at 0, 0")
            << withSensors(QStringLiteral(R"({"path": "sensors.csv"})"), kGoodCsv + "Z,0,0\n")
            << "sensors.csv"
            << "sensor \"Z\" at 0, 0 (no fix): dropped" << 2;
        QTest::newRow("sensors file: two sensors far away")
            << withSensors(QStringLiteral(R"({"path": "sensors.csv"})"), kGoodCsv + "Z,0,0\nQ,35.77,-80.0\n")
            << "sensors.csv"
            << "2 sensors dropped: \"Z\" at 0, 0 (no fix), \"Q\" 120." << 2;

        // Case 5: a GPS track of another receiver (10 Hz, 0.5 m north of the truth) as the estimates.
        {
            const QString d = withSensors(QStringLiteral("[%1]").arg(kGood));
            QByteArray csv = truthCsv();
            csv.replace(",35.77,", ",35.7700045,");
            writeFile(d + QStringLiteral("/rf.csv"), csv);
            QTest::newRow("a GPS track as the estimates") << d << "rf.csv"
                                                          << "look like a GPS track" << 2;
        }
    }
    void warned()
    {
        QFETCH(QString, dir);
        QFETCH(QString, file);
        QFETCH(QString, problem);
        QFETCH(int, sensors);
        const QString out = dir + QStringLiteral("/out");
        const Run r = run(dir, out);
        qInfo("%s", qPrintable(r.err.trimmed()));
        QVERIFY2(
            r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        const QJsonObject report = readReport(out);
        QCOMPARE(report.value(QStringLiteral("counts")).toObject().value(QStringLiteral("sensors")).toInt(),
            sensors);
        if (sensors == 2 && QByteArray(QTest::currentDataTag()).contains("sensor")) {
            // The errors of the same experiment without the bad sensors (the origin between A and B).
            const QString reference = caseDir();
            writeFile(reference + QStringLiteral("/p.skytrace.json"), project());
            QVERIFY(run(reference, reference + QStringLiteral("/out")).exitCode == 0);
            const double expected = rfRawMean(readReport(reference + QStringLiteral("/out")));
            QVERIFY2(std::abs(rfRawMean(report) - expected) < 1e-9,
                qPrintable(QStringLiteral("%1 m, without the sensor %2 m")
                               .arg(rfRawMean(report), 0, 'f', 6)
                               .arg(expected, 0, 'f', 6)));
        }
        checkWarning(r, file, problem);
    }

    // Clocks across zones (issue #26): the AERPAW vehicle log (US Eastern local time) with its zone
    // set to UTC, against Keysight estimates in UTC. Both readers accept their file; the run paired
    // nothing and said only "no overlap". Now: exit 2, one line naming both files, the 4 hours and
    // the zone that fixes it; with the zone left at "auto" (the format's own) the run goes through.
    void clocksAcrossZones_data()
    {
        QTest::addColumn<QString>("zone");
        QTest::addColumn<int>("exitCode");
        QTest::newRow("zone read as UTC") << QStringLiteral("UTC") << 2;
        QTest::newRow("the format's zone") << QStringLiteral("auto") << 0;
    }
    void clocksAcrossZones()
    {
        QFETCH(QString, zone);
        QFETCH(int, exitCode);
        const QString dir = caseDir();
        const QString data = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/aerpaw/");
        writeFile(dir + QStringLiteral("/p.skytrace.json"),
            QStringLiteral(R"({"skytrace": 1, "truth": {"path": "%1air2s_vehicleOut.txt", "timezone": "%2"},
                "estimates": "%1AADM_air2s.csv", "frame": {"origin": "truth"}, "alignment": {"max_gap_s": 1.5}})")
                .arg(data, zone)
                .toUtf8());
        const Run r = run(dir, dir + QStringLiteral("/out"));
        QVERIFY2(r.exitCode == exitCode,
            qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        if (exitCode == 0)
            return;
        checkOneLine(r, QStringLiteral("air2s_vehicleOut.txt and AADM_air2s.csv"),
            QStringLiteral(
                "do not overlap in time; they would after shifting the truth by +4 h: its times were read in "
                "UTC; set its zone (\"timezone\": \"America/New_York\")"));
        QVERIFY2(r.err.startsWith(dir + QStringLiteral("/p.skytrace.json: ")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestPlausibility)
#include "tst_plausibility.moc"
