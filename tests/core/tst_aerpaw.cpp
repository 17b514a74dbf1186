// Real testbed data as it comes (issue #26): the readers of the AERPAW dataset's formats — the
// Keysight N6854A geolocation CSV (UTC, CEP → σ, the sensors per estimate) and the UAV vehicle log
// (no header, US Eastern local time) — and CSV without a header in general, on the fixtures of
// tests/data/aerpaw/ (made from the shared real DJI flight by make_fixtures.py) and on small files
// written here. The vehicle log and the flight's AirData CSV must describe the same instants once
// the zone is applied; read as UTC the whole-hour mismatch is found and the right zone proposed.

#include "analysis/analysisrun.h"
#include "analysis/experiment.h"
#include "analysis/prepareddata.h"
#include "export/pointscsv.h"
#include "io/columnmatcher.h"
#include "io/csvtrackreader.h"
#include "io/inputquality.h"
#include "io/readerregistry.h"
#include "io/trackreader.h"
#include "project/project.h"

#include <QBuffer>
#include <QDateTime>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace skytrace;

namespace {

QString aerpawFile(const char *name)
{
    return QStringLiteral(SKYTRACE_TEST_DATA_DIR "/aerpaw/") + QLatin1String(name);
}
const QString kVehicleLog = aerpawFile("air2s_vehicleOut.txt");
const QString kKeysight = aerpawFile("AADM_air2s.csv");
const QString kAirData = QStringLiteral(SKYTRACE_TEST_DATA_DIR "/flights/dji-air2s-airdata.csv");

TimeNs utc(const char *iso)
{
    return QDateTime::fromString(QLatin1String(iso), Qt::ISODate).toMSecsSinceEpoch() * kNsPerMs;
}

Expected<Track> readText(const QByteArray &data, InputRole role = InputRole::Truth,
    const ReadOptions &options = {}, ReadReport *report = nullptr)
{
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    return CsvTrackReader::readTrack(&buffer, QStringLiteral("mem.txt"), role, options, report);
}

Track read(const QString &path, InputRole role, const ReadOptions &options = {}, ReadReport *report = nullptr)
{
    auto track = readTrack(path, role, options, report);
    if (!track)
        qFatal("%s", qPrintable(track.error().toString()));
    return *track;
}

// For each fix of `a` the fix of `b` nearest in time (both sorted): the largest |Δt| and the largest
// position difference (degrees), over all of `a`.
struct Coincidence
{
    TimeNs maxDt = 0;
    double maxDeg = 0;
};
Coincidence coincidence(const Track &a, const Track &b)
{
    Coincidence c;
    for (const GeoFix &f : a.fixes) {
        const auto it = std::lower_bound(
            b.fixes.begin(), b.fixes.end(), f.t, [](const GeoFix &g, TimeNs t) { return g.t < t; });
        const GeoFix *best = nullptr;
        for (auto n = it == b.fixes.begin() ? it : it - 1; n != b.fixes.end() && n <= it; ++n)
            if (!best || std::llabs(n->t - f.t) < std::llabs(best->t - f.t))
                best = &*n;
        c.maxDt = std::max(c.maxDt, TimeNs(std::llabs(best->t - f.t)));
        c.maxDeg = std::max({ c.maxDeg, std::abs(best->lat - f.lat), std::abs(best->lon - f.lon) });
    }
    return c;
}

TimeSpan spanOf(const Track &t) { return { t.fixes.front().t, t.fixes.back().t }; }

const char kKeysightHeader[]
    = "Meas ID,Algorithm,Center Frequency,Sample Rate,Num Samples,Latitude,Longitude,"
      "Elevation,RHO,CEP,Total Sensors,Valid Sensors,Overloaded Sensors,Sensor Names,"
      "Time,Comment\n";

} // namespace

class TestAerpaw : public QObject
{
    Q_OBJECT
private slots:
    // The formats come in through the registry's CSV reader: `*vehicleOut*.txt` and `AADM*.csv`.
    void registryReadsBoth()
    {
        QCOMPARE(QLatin1String(readerForPath(kVehicleLog)->format), QLatin1String("csv"));
        QCOMPARE(QLatin1String(readerForPath(kKeysight)->format), QLatin1String("csv"));
    }

    // Both fixtures through the front door: the preset, the zone their local times are read in, the
    // rows, and the first row's instant and position.
    void fixturePresets_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<int>("role");
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("zone");
        QTest::addColumn<qint64>("rows");
        QTest::addColumn<qint64>("firstT");
        QTest::addColumn<double>("lat");
        QTest::addColumn<double>("lon");
        // "1001,TDOA,…,47.5727068,-122.6265517,8.7,0.616,7.87,4,3,0,"LW1,CC2,LW2",2021-09-06 02:48:09.500,"
        QTest::newRow("Keysight N6854A")
            << kKeysight << int(InputRole::Estimates) << "keysight-n6854a"
            << "UTC" << qint64(575) << utc("2021-09-06T02:48:09.500Z") << 47.5727068 << -122.6265517;
        // "1,-122.6266687,47.5726823,3.300,"(-1.3,-0.9,349.9)",…,2021-09-05 22:48:09.000000,0,10":
        // longitude first, and 22:48 EDT is 02:48 UTC the next day.
        QTest::newRow("AERPAW vehicle log") << kVehicleLog << int(InputRole::Truth) << "aerpaw-vehicle"
                                            << "America/New_York" << qint64(1150)
                                            << utc("2021-09-06T02:48:09Z") << 47.5726823 << -122.6266687;
    }
    void fixturePresets()
    {
        QFETCH(QString, path);
        QFETCH(int, role);
        QFETCH(QString, preset);
        QFETCH(QString, zone);
        QFETCH(qint64, rows);
        QFETCH(qint64, firstT);
        QFETCH(double, lat);
        QFETCH(double, lon);
        ReadReport report;
        const Track t = read(path, InputRole(role), {}, &report);
        QCOMPARE(report.preset, preset);
        QCOMPARE(report.timeFormat, QStringLiteral("datetime"));
        QCOMPARE(report.timezone, zone);
        QCOMPARE(report.rowsKept, rows);
        QCOMPARE(t.fixes.front().t, firstT);
        QCOMPARE(t.fixes.front().lat, lat);
        QCOMPARE(t.fixes.front().lon, lon);
    }

    // The Keysight estimates' CEP is a σ of CEP / 1.1774; its sensors are kept per estimate.
    void keysightSigmaAndSensors()
    {
        const Track t = read(kKeysight, InputRole::Estimates);
        const GeoFix &first = t.fixes.front();
        QVERIFY2(std::abs(first.sigma - 7.87 / 1.1774) < 1e-4, qPrintable(QString::number(first.sigma)));
        const FixDetail *detail = t.detailFor(first);
        QVERIFY(detail);
        QCOMPARE(detail->validSensors, 3);
        QCOMPARE(detail->sensorNames, QStringLiteral("LW1,CC2,LW2"));
        // Every estimate has its CEP and sensors.
        QCOMPARE(t.details.size(), t.fixes.size());
        QVERIFY(std::all_of(t.fixes.begin(), t.fixes.end(), [](const GeoFix &f) { return f.sigma > 3.0; }));
    }

    // A bad sensor count is a row problem like a bad number: skipped, named by line.
    void keysightBadSensorCount()
    {
        QByteArray csv = kKeysightHeader;
        for (int i = 0; i < 30; ++i)
            csv += QStringLiteral("%1,TDOA,2.44e9,5.6e7,65536,35.72,-78.69,90,0.9,8.0,4,%2,0,\"A,B,C\","
                                  "2025-10-07 19:42:%3.000,\n")
                       .arg(i)
                       .arg(i == 7      ? QStringLiteral("3.5")
                               : i == 9 ? QStringLiteral("many")
                                        : QStringLiteral("4"))
                       .arg(i, 2, 10, QLatin1Char('0'))
                       .toUtf8();
        ReadReport report;
        ReadOptions options;
        options.maxBadRowFraction = 0.1;
        const auto t = readText(csv, InputRole::Estimates, options, &report);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->fixes.size(), size_t(28));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad sensor count")), 1);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad number")), 1);
        QVERIFY2(report.messages.value(0).startsWith(
                     QStringLiteral("mem.txt:9: bad sensor count: Valid Sensors 3.5")),
            qPrintable(report.messages.value(0)));
        QVERIFY2(report.messages.value(1).startsWith(
                     QStringLiteral("mem.txt:11: bad number: Valid Sensors \"many\"")),
            qPrintable(report.messages.value(1)));
    }

    // A CEP column of any estimates file is a CEP: its σ is CEP / 1.1774 (a sigma_m column is a σ).
    void cepColumnsAreConverted()
    {
        const QByteArray cep = "time,lat,lon,cep_m\n2025-10-07T19:42:20Z,35.7,-78.6,11.774\n"
                               "2025-10-07T19:42:21Z,35.7,-78.6,5.887\n";
        const auto t = readText(cep, InputRole::Estimates);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QVERIFY(std::abs(t->fixes[0].sigma - 10.0) < 1e-3);
        QVERIFY(std::abs(t->fixes[1].sigma - 5.0) < 1e-3);
        const auto s = readText(QByteArray(cep).replace("cep_m", "sigma_m"), InputRole::Estimates);
        QCOMPARE(s->fixes[0].sigma, 11.774);
    }

    // The vehicle log's altitude is in metres, and its first line is a row (no header).
    void vehicleLogAltitudeAndLines()
    {
        const Track t = read(kVehicleLog, InputRole::Truth);
        QCOMPARE(t.fixes.front().alt, 3.3);
        QCOMPARE(t.fixes.front().sourceLine, qint64(1));
        QCOMPARE(t.fixes.back().sourceLine, qint64(1150));
    }

    // The issue's example row, in October (EDT, UTC−4) and in January (EST, UTC−5); a local time the
    // clocks skip in March is refused, not moved.
    void vehicleLogZoneIsDstCorrect()
    {
        const QByteArray rows
            = "2,-78.6962159,35.7274895,2.727,\"(0,0,0)\",\"(0,0,0)\",49.6,2025-10-07 15:42:20.000000,4,27\n"
              "3,-78.6962159,35.7274895,2.727,\"(0,0,0)\",\"(0,0,0)\",49.6,2025-01-07 15:42:20.250000,4,27\n"
              "4,-78.6962159,35.7274895,2.727,\"(0,0,0)\",\"(0,0,0)\",49.6,2025-03-09 02:30:00.000000,4,27\n";
        ReadReport report;
        ReadOptions options;
        options.maxBadRowFraction = 0.5;
        const auto t = readText(rows, InputRole::Truth, options, &report);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(report.preset, QStringLiteral("aerpaw-vehicle"));
        QCOMPARE(t->fixes.size(), size_t(2));
        QCOMPARE(t->fixes[0].t, utc("2025-01-07T20:42:20.250Z")); // sorted: January first
        QCOMPARE(t->fixes[1].t, utc("2025-10-07T19:42:20Z"));
        QCOMPARE(t->fixes[1].lon, -78.6962159);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("local time in a daylight-saving gap")), 1);
        QVERIFY2(report.messages.value(0).contains(QStringLiteral("mem.txt:3:"))
                && report.messages.value(0).contains(QStringLiteral("America/New_York")),
            qPrintable(report.messages.value(0)));
        // The zone is editable: given, it wins over the format's.
        options.timezone = QStringLiteral("UTC");
        const auto asUtc = readText(rows, InputRole::Truth, options, &report);
        QCOMPARE(asUtc->fixes.size(), size_t(3)); // 02:30 exists in UTC
        QCOMPARE(asUtc->fixes.back().t, utc("2025-10-07T15:42:20Z"));
        QCOMPARE(report.timezone, QStringLiteral("UTC"));
    }

    // The preview shows what the import dialog needs: no header, the preset, the zone, the columns.
    void vehicleLogPreview()
    {
        const auto preview = previewCsv(kVehicleLog, 5);
        QVERIFY2(preview, qPrintable(preview ? QString() : preview.error().toString()));
        QVERIFY(preview->headerless);
        QCOMPARE(preview->preset, QStringLiteral("aerpaw-vehicle"));
        QCOMPARE(preview->timezone, QStringLiteral("America/New_York"));
        QCOMPARE(preview->timeFormat, QStringLiteral("datetime"));
        QCOMPARE(preview->header.size(), 10);
        QCOMPARE(preview->header.at(2), QStringLiteral("column 2"));
        QCOMPARE(preview->columns.value(QStringLiteral("lat")), QStringLiteral("column 2"));
        QCOMPARE(preview->columns.value(QStringLiteral("time")), QStringLiteral("column 7"));
        QCOMPARE(preview->rows.size(), 5);
        QCOMPARE(preview->lines.front(), qint64(1));
        QCOMPARE(preview->rows.front().at(4), QStringLiteral("(-1.3,-0.9,349.9)"));
        // An AirData export has absolute times: no zone applies.
        const auto airdata = previewCsv(kAirData, 2);
        QVERIFY(!airdata->headerless);
        QVERIFY(airdata->timezone.isEmpty());
    }

    // The vehicle log made from the shared flight and the flight's own AirData CSV: the same instants
    // to the millisecond (and the same positions to 1e-7°) once the zone is applied.
    void vehicleLogCoincidesWithAirData()
    {
        const Track airdata = read(kAirData, InputRole::Truth);
        const Track vehicle = read(kVehicleLog, InputRole::Truth);
        const Coincidence c = coincidence(vehicle, airdata);
        QVERIFY2(c.maxDt <= kNsPerMs, qPrintable(QString::number(c.maxDt)));
        QVERIFY2(c.maxDeg <= 0.51e-7, qPrintable(QString::number(c.maxDeg)));
    }

    // Read with the zone left at UTC the log is 4 h early: nothing coincides, the spans do not
    // overlap, and the check proposes +4 h and the testbed's zone — for the log as truth against the
    // Keysight estimates, and as "estimates" against the AirData truth.
    void zoneLeftAtUtcIsDetected()
    {
        ReadOptions asUtc;
        asUtc.timezone = QStringLiteral("UTC");
        ReadReport vehicleReport, airdataReport, keysightReport;
        const Track vehicle = read(kVehicleLog, InputRole::Truth, asUtc, &vehicleReport);
        const Track airdata = read(kAirData, InputRole::Truth, {}, &airdataReport);
        const Track keysight = read(kKeysight, InputRole::Estimates, {}, &keysightReport);
        QVERIFY(coincidence(vehicle, airdata).maxDt > 3 * 3600 * kNsPerSecond);
        QCOMPARE(wholeHourShift(spanOf(vehicle), spanOf(airdata)).value_or(0), 4);

        const TimedInput truth = timedInput(kVehicleLog, spanOf(vehicle), vehicleReport);
        const TimedInput estimates = timedInput(kKeysight, spanOf(keysight), keysightReport);
        const std::optional<ClockMismatch> m = clockMismatch(truth, estimates);
        QVERIFY(m);
        QVERIFY(m->truthShifted);
        QCOMPARE(m->hours, 4);
        QCOMPARE(m->zone, QStringLiteral("America/New_York"));
        QCOMPARE(m->offsetS, -14400.0);
        QCOMPARE(clockMismatchMessage(*m, truth, estimates),
            QStringLiteral("air2s_vehicleOut.txt and AADM_air2s.csv do not overlap in time; they would after "
                           "shifting the truth by +4 h: its times were read in UTC; set its zone "
                           "(\"timezone\": \"America/New_York\")"));

        // The AirData CSV (absolute DJI times) as truth, the log as estimates: theirs is the clock off.
        const std::optional<ClockMismatch> reverse
            = clockMismatch(timedInput(kAirData, spanOf(airdata), airdataReport),
                timedInput(kVehicleLog, spanOf(vehicle), vehicleReport));
        QVERIFY(reverse);
        QVERIFY(!reverse->truthShifted);
        QCOMPARE(reverse->hours, 4);
        QCOMPARE(reverse->zone, QStringLiteral("America/New_York"));

        // With the zone applied, nothing is proposed.
        ReadReport applied;
        const Track local = read(kVehicleLog, InputRole::Truth, {}, &applied);
        QVERIFY(!clockMismatch(timedInput(kVehicleLog, spanOf(local), applied), estimates));
    }

    // Two files whose times are both absolute (ISO with Z) and 3 h apart: a clock offset, not a zone.
    void absoluteClocksGetAnOffset()
    {
        ReadReport a, b;
        const auto truth
            = readText("time,lat,lon\n2025-10-07T12:00:00Z,35.7,-78.6\n2025-10-07T12:20:00Z,35.7,-78.6\n",
                InputRole::Truth, {}, &a);
        const auto estimates
            = readText("time,lat,lon\n2025-10-07T15:05:00Z,35.7,-78.6\n2025-10-07T15:15:00Z,35.7,-78.6\n",
                InputRole::Estimates, {}, &b);
        QVERIFY(a.timezone.isEmpty() && b.timezone.isEmpty());
        const TimedInput t = timedInput(QStringLiteral("/x/gps.csv"), spanOf(*truth), a);
        const TimedInput e = timedInput(QStringLiteral("/x/rf.csv"), spanOf(*estimates), b);
        const std::optional<ClockMismatch> m = clockMismatch(t, e);
        QVERIFY(m);
        QVERIFY(!m->truthShifted);
        QCOMPARE(m->hours, -3);
        QVERIFY(m->zone.isEmpty());
        QCOMPARE(clockMismatchMessage(*m, t, e),
            QStringLiteral(
                "gps.csv and rf.csv do not overlap in time; they would after shifting the estimates "
                "by -3 h: set \"alignment.offset_s\": -10800"));
    }

    // The headless run's path (loadExperiment → prepareData): the project with the zone left at UTC
    // fails with that one line, naming the project to edit; with "auto" the log and the Keysight
    // estimates pair (the fixture's log is at 1 Hz: max_gap_s 1.5), with no offset left over.
    void projectWithTheWrongZoneFails_data()
    {
        QTest::addColumn<QString>("offset");
        QTest::newRow("offset 0") << QStringLiteral("0");
        QTest::newRow("offset auto") << QStringLiteral("\"auto\"");
    }
    void projectWithTheWrongZoneFails()
    {
        QFETCH(QString, offset);
        const QString projectPath
            = aerpawFile("flight.skytrace.json"); // never written: paths resolve against it
        const auto projectFor = [&](const QString &zone) {
            const QString json = QStringLiteral(
                R"({"skytrace": 1, "truth": {"path": "air2s_vehicleOut.txt", "timezone": "%1"},
                "estimates": "AADM_air2s.csv", "frame": {"origin": "truth"},
                "alignment": {"offset_s": %2, "max_gap_s": 1.5}})")
                                     .arg(zone, offset);
            auto p = parseProject(json.toUtf8(), projectPath);
            if (!p)
                qFatal("%s", qPrintable(p.error().toString()));
            return *p;
        };
        const Project wrong = projectFor(QStringLiteral("UTC"));
        const auto experiment = loadExperiment(wrong);
        QVERIFY2(experiment, qPrintable(experiment ? QString() : experiment.error().toString()));
        const auto data = prepareData(*experiment, wrong);
        QVERIFY(!data);
        QCOMPARE(data.error().file, projectPath);
        QCOMPARE(data.error().toString(),
            projectPath
                + QStringLiteral(
                    ": air2s_vehicleOut.txt and AADM_air2s.csv do not overlap in time; they would "
                    "after shifting the truth by +4 h: its times were read in UTC; set its zone "
                    "(\"timezone\": \"America/New_York\")"));

        const Project right = projectFor(QStringLiteral("auto"));
        const auto good = loadExperiment(right);
        QVERIFY(good);
        const auto prepared = prepareData(*good, right);
        QVERIFY2(prepared, qPrintable(prepared ? QString() : prepared.error().toString()));
        // All but the 3 estimates in the flight's few longer log gaps.
        QCOMPARE(int(prepared->alignment.pairs.size()), 572);
        QCOMPARE(prepared->alignment.unpaired, 3);
        if (prepared->offsetEstimate)
            QVERIFY2(std::abs(prepared->offsetS) < 0.2, qPrintable(QString::number(prepared->offsetS)));
        else
            QCOMPARE(prepared->offsetS, 0.0);
    }

    // CSV without a header in general: detected, and mapped by index.
    void headerlessCsv()
    {
        const QByteArray rows
            = "1759866140.5,35.7274895,-78.6962159,91.5\n1759866141.5,35.7274995,-78.6962259,91.7\n";
        // Without a mapping: one line naming the line, that there is no header, and what to set.
        const auto unmapped = readText(rows);
        QVERIFY(!unmapped);
        QCOMPARE(unmapped.error().line, qint64(1));
        QVERIFY2(unmapped.error().message.startsWith(
                     QStringLiteral("the file has no header (its first row is data: "
                                    "1759866140.5, 35.7274895")),
            qPrintable(unmapped.error().message));
        QVERIFY2(
            unmapped.error().message.contains(QStringLiteral("map role \"time\" by index, e.g. \"columns\": "
                                                             "{\"time\": 0, \"lat\": 1, \"lon\": 2}")),
            qPrintable(unmapped.error().message));
        ReadOptions mapped;
        mapped.columnIndices = { { QStringLiteral("time"), 0 }, { QStringLiteral("lat"), 1 },
            { QStringLiteral("lon"), 2 }, { QStringLiteral("alt"), 3 } };
        ReadReport report;
        const auto t = readText(rows, InputRole::Truth, mapped, &report);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(report.preset, QStringLiteral("headerless"));
        QCOMPARE(t->fixes.size(), size_t(2));
        QCOMPARE(t->fixes[0].t, qint64(1759866140500) * kNsPerMs);
        QCOMPARE(t->fixes[0].lat, 35.7274895);
        QCOMPARE(t->fixes[1].alt, 91.7);
        QCOMPARE(t->fixes[0].sourceLine, qint64(1));
        // "header": true reads the first row as names (and finds none of the roles).
        mapped.header = true;
        const auto forced = readText(rows, InputRole::Truth, mapped);
        QVERIFY(forced);
        QCOMPARE(forced->fixes.size(), size_t(1));
        QCOMPARE(forced->fixes[0].sourceLine, qint64(2));
        // An index beyond the row.
        mapped.header.reset();
        mapped.columnIndices.insert(QStringLiteral("alt"), 4);
        const auto beyond = readText(rows, InputRole::Truth, mapped);
        QVERIFY(!beyond);
        QCOMPARE(beyond.error().toString(),
            QStringLiteral(
                "mem.txt:1: column index 4 given for alt is not in the file (it has 4 columns, 0 to 3)"));
        // A bad cell is named by its column's position.
        mapped.columnIndices.insert(QStringLiteral("alt"), 3);
        mapped.maxBadRowFraction = 0.5;
        ReadReport bad;
        const auto withBad = readText(
            QByteArray(rows) + "1759866142.5,x,-78.6962359,91.9\n", InputRole::Truth, mapped, &bad);
        QVERIFY(withBad);
        QCOMPARE(
            bad.messages.value(0), QStringLiteral("mem.txt:3: bad number: column 1 \"x\" is not a number"));
    }

    // Indices map a file with a header too; a file of ten fields without tuples is no vehicle log.
    void indicesAndShapes()
    {
        ReadOptions options;
        options.columnIndices
            = { { QStringLiteral("time"), 0 }, { QStringLiteral("lat"), 2 }, { QStringLiteral("lon"), 1 } };
        const auto t
            = readText("when,x,y\n2025-10-07T19:42:20Z,-78.69,35.72\n2025-10-07T19:42:21Z,-78.70,35.73\n",
                InputRole::Truth, options);
        QVERIFY2(t, qPrintable(t ? QString() : t.error().toString()));
        QCOMPARE(t->fixes[1].lat, 35.73);
        QCOMPARE(t->fixes[1].lon, -78.70);

        ReadReport report;
        options.columnIndices
            = { { QStringLiteral("time"), 7 }, { QStringLiteral("lat"), 2 }, { QStringLiteral("lon"), 1 } };
        const auto plain = readText("2,-78.69,35.72,2.7,0,0,49.6,2025-10-07 15:42:20.000000,4,27\n"
                                    "3,-78.70,35.73,2.7,0,0,49.6,2025-10-07 15:42:21.000000,4,27\n",
            InputRole::Truth, options, &report);
        QVERIFY2(plain, qPrintable(plain ? QString() : plain.error().toString()));
        QCOMPARE(report.preset, QStringLiteral("headerless"));
        QCOMPARE(plain->fixes[0].t, utc("2025-10-07T15:42:20Z")); // not the vehicle log: UTC
        QVERIFY(ColumnMatcher::looksLikeData({ QStringLiteral("2"), QStringLiteral("(0,0,0)"), QString(),
            QStringLiteral("2025-10-07 15:42:20.000000"), QStringLiteral("-78.6") }));
        QVERIFY(!ColumnMatcher::looksLikeData({ QStringLiteral("time"), QStringLiteral("2") }));
        QVERIFY(!ColumnMatcher::looksLikeData({ QStringLiteral("2025-10-07"), QString() })); // no number
    }

    // Project keys: "columns" by index and "header" survive save → load and reach the reader.
    void projectKeysReachTheReader()
    {
        const QString projectPath = aerpawFile("flight.skytrace.json");
        const auto p = parseProject(R"({"skytrace": 1, "truth": {"path": "air2s_vehicleOut.txt",
            "columns": {"time": 7, "lat": 2, "lon": 1}, "header": false, "timezone": "America/New_York"}})",
            projectPath);
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        QCOMPARE(p->truth.columnIndices.value(QStringLiteral("lat")), 2);
        QCOMPARE(p->truth.header, std::optional<bool>(false));
        const ReadOptions options = readOptionsFor(p->truth);
        QCOMPARE(options.columnIndices.value(QStringLiteral("time")), 7);
        QCOMPARE(options.header, std::optional<bool>(false));
        const auto experiment = loadExperiment(*p);
        QVERIFY2(experiment, qPrintable(experiment ? QString() : experiment.error().toString()));
        QCOMPARE(experiment->truth.fixes.front().t, utc("2021-09-06T02:48:09Z"));
        // The default zone of a new project is the format's.
        QCOMPARE(InputSpec {}.timezone, QStringLiteral("auto"));
    }

    // points.csv: given the run's inputs, each point's σ, valid sensors and sensor names follow the
    // computed columns (and only then: without inputs the columns are DESIGN §9's alone).
    void pointsCsvCarriesTheEstimatesAttributes()
    {
        const auto p
            = parseProject(R"({"skytrace": 1, "truth": "air2s_vehicleOut.txt", "estimates": "AADM_air2s.csv",
            "frame": {"origin": "truth"}, "alignment": {"max_gap_s": 1.5}})",
                aerpawFile("flight.skytrace.json"));
        QVERIFY(p);
        const auto run = runAnalysis(*p);
        QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
        const QList<QByteArray> lines = pointsCsv(run->result, run->experiment.get()).split('\n');
        QVERIFY2(lines.front().endsWith(",gated,rf_sigma_m,rf_valid_sensors,rf_sensor_names"),
            lines.front().constData());
        // k = 1 is the first estimate: CEP 7.87 m, 3 of 4 sensors.
        QVERIFY2(lines.at(1).endsWith(",6.684,3,\"LW1,CC2,LW2\""), lines.at(1).constData());
        QCOMPARE(QString::number(7.87 / 1.1774, 'f', 3), QStringLiteral("6.684"));
        QCOMPARE(lines.size(), 572 + 2); // header, the paired points, the end
        QVERIFY(pointsCsv(run->result).split('\n').front().endsWith(",gated"));
    }

    // The estimates' own attributes, as the inspector, the hover read-out and points.csv read them.
    void estimateAttributesOfAPoint()
    {
        Experiment e;
        e.estimates = read(kKeysight, InputRole::Estimates);
        const EstimateAttributes a = estimateAttributes(e, 1);
        QCOMPARE(a.validSensors, 4);
        QCOMPARE(a.sensorNames, QStringLiteral("LW1,LW2,CC1,CC2"));
        QVERIFY(std::abs(a.sigmaM - 8.02 / 1.1774) < 1e-4);
        const EstimateAttributes none = estimateAttributes(e, 100000);
        QVERIFY(std::isnan(none.sigmaM) && none.validSensors == -1 && none.sensorNames.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestAerpaw)
#include "tst_aerpaw.moc"
