// The front door: format from the extension, presets, explicit column mapping, unit suffixes,
// time options, sorting and duplicates, sensors, and the CSV preview for the import dialog.

#include "io/columnmatcher.h"
#include "io/trackreader.h"

#include "testfiles.h"
#include <QFile>
#include <QTemporaryDir>

#include <QTest>

#include <cmath>

using namespace skytrace;

class TestTrackReader : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &content)
    {
        return test::writeTestFile(m_dir, name, content);
    }

private slots:
    void normalize_data()
    {
        QTest::addColumn<QString>("header");
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("unit");
        QTest::newRow("unit suffix, spaces") << " xSpeed(mph)"
                                             << "xspeed"
                                             << "mph";
        QTest::newRow("space before unit") << "Altitude (ft) "
                                           << "altitude"
                                           << "ft";
        QTest::newRow("plain") << "LATITUDE"
                               << "latitude"
                               << "";
        QTest::newRow("underscore kept") << "altitude_above_seaLevel(feet)"
                                         << "altitude_above_sealevel"
                                         << "feet";
    }

    void normalize()
    {
        QFETCH(QString, header);
        QFETCH(QString, name);
        QFETCH(QString, unit);
        QString u;
        QCOMPARE(ColumnMatcher::normalize(header, &u), name);
        QCOMPARE(u, unit);
    }

    void presets_data()
    {
        QTest::addColumn<int>("role");
        QTest::addColumn<QString>("header");
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("columns"); // role=index,...
        QTest::newRow("generic short") << int(InputRole::Truth) << "t,lat,lon"
                                       << "generic"
                                       << "time=0,lat=1,lon=2";
        QTest::newRow("generic long names, alt")
            << int(InputRole::Truth) << "Timestamp,Latitude,Longitude,Height(m)"
            << "generic"
            << "time=0,lat=1,lon=2,alt=3";
        QTest::newRow("lng") << int(InputRole::Truth) << "datetime,lng,lat"
                             << "generic"
                             << "time=0,lat=2,lon=1";
        QTest::newRow("time preferred over t") << int(InputRole::Truth) << "t,time,lat,long"
                                               << "generic"
                                               << "time=1,lat=2,lon=3";
        QTest::newRow("estimates sigma_m") << int(InputRole::Estimates) << "time,lat,lon,sigma_m"
                                           << "estimates"
                                           << "time=0,lat=1,lon=2,sigma=3";
        QTest::newRow("estimates cep_m") << int(InputRole::Estimates) << "time,lat,lon,cep_m"
                                         << "estimates"
                                         << "time=0,lat=1,lon=2,sigma=3";
        QTest::newRow("sensors") << int(InputRole::Sensors) << "id,lat,lon,alt"
                                 << "sensors"
                                 << "lat=1,lon=2,alt=3,name=0";
        QTest::newRow("dji")
            << int(InputRole::Truth)
            << "time(millisecond),datetime(utc),latitude,longitude,height_above_takeoff(feet),"
               "altitude_above_seaLevel(feet)"
            << "dji-airdata"
            << "time=0,lat=2,lon=3,alt=5";
    }

    void presets()
    {
        QFETCH(int, role);
        QFETCH(QString, header);
        QFETCH(QString, preset);
        QFETCH(QString, columns);
        auto layout = ColumnMatcher::match(header.split(QLatin1Char(',')), InputRole(role), {});
        QVERIFY2(layout, qPrintable(layout ? QString() : layout.error().message));
        QCOMPARE(layout->preset, preset);
        QStringList got;
        auto add = [&](const char *r, int i) {
            if (i >= 0)
                got << QLatin1String(r) + QLatin1Char('=') + QString::number(i);
        };
        add("time", layout->time);
        add("lat", layout->lat);
        add("lon", layout->lon);
        add("alt", layout->alt);
        add("sigma", layout->sigma);
        add("name", layout->name);
        QCOMPARE(got.join(QLatin1Char(',')), columns);
    }

    void explicitMappingOverrides()
    {
        const QString path = write(QStringLiteral("mapped.csv"),
            "when,y,x,lat\n2021-09-06T02:47:58Z,47.5,-122.5,99\n2021-09-06T02:47:59Z,47.6,-122.6,99\n");
        ReadOptions options;
        options.columns = { { QStringLiteral("time"), QStringLiteral("when") },
            { QStringLiteral("lat"), QStringLiteral("Y") }, { QStringLiteral("lon"), QStringLiteral("x") } };
        auto track = readTrack(path, InputRole::Truth, options);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(2));
        QCOMPARE(track->fixes[0].lat, 47.5); // not the "lat" column of 99s
        QCOMPARE(track->fixes[1].lon, -122.6);
        QCOMPARE(track->fixes[0].t, qint64(1630896478) * kNsPerSecond);

        options.columns = { { QStringLiteral("lat"), QStringLiteral("nope") } };
        auto bad = readTrack(path, InputRole::Truth, options);
        QVERIFY(!bad);
        QCOMPARE(bad.error().line, 1);
        QVERIFY2(bad.error().message.contains(QLatin1String("\"nope\" given for lat")),
            qPrintable(bad.error().message));
        QVERIFY(bad.error().message.contains(QLatin1String("when, y, x, lat")));
        options.columns = { { QStringLiteral("speed"), QStringLiteral("x") } };
        QVERIFY(!readTrack(path, InputRole::Truth, options));
    }

    void altitudeInFeetToMetres()
    {
        const QString path = write(QStringLiteral("feet.csv"), "time,lat,lon,alt(ft)\n0,47.5,-122.5,100\n");
        auto track = readTrack(path, InputRole::Truth);
        QVERIFY(track);
        QCOMPARE(track->fixes[0].alt, 30.48);
    }

    void estimatesWithSigma()
    {
        const QString path = write(QStringLiteral("rf.csv"),
            "time,lat,lon,sigma_m\n1630896478.5,47.5,-122.5,7.5\n1630896479.5,47.5,-122.5,\n");
        ReadReport report;
        auto track = readTrack(path, InputRole::Estimates, {}, &report);
        QVERIFY(track);
        QCOMPARE(report.preset, QStringLiteral("estimates"));
        QCOMPARE(report.timeFormat, QStringLiteral("epoch_s"));
        QCOMPARE(track->fixes[0].t, qint64(1630896478500) * kNsPerMs);
        QCOMPARE(track->fixes[0].sigma, 7.5);
        QVERIFY(std::isnan(track->fixes[1].sigma));
    }

    void timeOptions_data()
    {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("timeFormat");
        QTest::addColumn<QString>("timezone");
        QTest::addColumn<QDate>("date");
        QTest::addColumn<qint64>("firstNs");
        const qint64 s = qint64(1630896478) * kNsPerSecond;
        QTest::newRow("epoch ms auto") << QByteArray("time,lat,lon\n1630896478123,1,2\n") << "auto"
                                       << "UTC" << QDate() << s + 123000000;
        QTest::newRow("epoch ms forced on small numbers")
            << QByteArray("time,lat,lon\n1500,1,2\n") << "epoch_ms"
            << "UTC" << QDate() << qint64(1500) * kNsPerMs;
        QTest::newRow("local datetime in Berlin")
            << QByteArray("time,lat,lon\n2021-09-06 04:47:58,1,2\n") << "auto"
            << "Europe/Berlin" << QDate() << s;
        QTest::newRow("hms with date") << QByteArray("time,lat,lon\n02:47:58.250,1,2\n") << "hms"
                                       << "UTC" << QDate(2021, 9, 6) << s + 250000000;
        QTest::newRow("hms auto with date") << QByteArray("time,lat,lon\n02:47:58.250,1,2\n") << "auto"
                                            << "UTC" << QDate(2021, 9, 6) << s + 250000000;
        QTest::newRow("relative on date") << QByteArray("time,lat,lon\n10078.5,1,2\n") << "relative"
                                          << "UTC" << QDate(2021, 9, 6) << s + 500000000;
    }

    void timeOptions()
    {
        QFETCH(QByteArray, content);
        QFETCH(QString, timeFormat);
        QFETCH(QString, timezone);
        QFETCH(QDate, date);
        QFETCH(qint64, firstNs);
        ReadOptions options;
        options.timeFormat = timeFormat;
        options.timezone = timezone;
        options.date = date;
        auto track = readTrack(write(QStringLiteral("times.csv"), content), InputRole::Truth, options);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes[0].t, firstNs);
    }

    void sortedAndDeduplicated()
    {
        const QString path
            = write(QStringLiteral("unsorted.csv"), "time,lat,lon\n2,1,2\n1,1,3\n1,1,4\n3,1,5\n2,1,6\n");
        ReadReport report;
        auto track = readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY(track);
        QVERIFY(report.wasSorted);
        QCOMPARE(report.duplicatesDropped, 2);
        QCOMPARE(track->fixes.size(), size_t(3));
        QCOMPARE(track->fixes[0].lon, 3.0); // the first row with t = 1 in file order
        QCOMPARE(track->fixes[1].lon, 2.0);
        QCOMPARE(track->fixes[2].lon, 5.0);
        QCOMPARE(report.rowsKept, 3);
        QCOMPARE(report.warnings.size(), 2);
    }

    void sensorsCsv()
    {
        const QString path = write(QStringLiteral("sensors.tsv"),
            "name\tlat\tlon\talt\nN1\t35.77\t-78.657\t100\n"
            "N2\t35.771\t-78.658\t\n\t35.772\t-78.659\t1\n");
        ReadReport report;
        auto sensors = readSensors(path, {}, &report);
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(sensors->size(), size_t(3));
        QCOMPARE(sensors->at(0).name, QStringLiteral("N1"));
        QCOMPARE(sensors->at(0).alt, 100.0);
        QVERIFY(std::isnan(sensors->at(1).alt));
        QCOMPARE(sensors->at(2).name, QStringLiteral("S3")); // no name given
        QCOMPARE(report.preset, QStringLiteral("sensors"));
        QCOMPARE(report.delimiter, QLatin1Char('\t'));
    }

    void formatFromExtension_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QString>("format");
        QTest::addColumn<QString>("expected"); // empty = error
        QTest::newRow("csv") << "a.CSV"
                             << "auto"
                             << "csv";
        QTest::newRow("tsv") << "a.tsv"
                             << "auto"
                             << "csv";
        QTest::newRow("txt") << "a.txt"
                             << "auto"
                             << "csv";
        QTest::newRow("gpx") << "a.gpx"
                             << "auto"
                             << "gpx";
        QTest::newRow("kml") << "a.kml"
                             << "auto"
                             << "kml";
        QTest::newRow("json") << "a.json"
                              << "auto"
                              << "geojson";
        QTest::newRow("geojson") << "a.geojson"
                                 << "auto"
                                 << "geojson";
        QTest::newRow("gpkg") << "a.gpkg"
                              << "auto"
                              << "gpkg";
        QTest::newRow("shp") << "a.shp"
                             << "auto"
                             << "shp";
        QTest::newRow("explicit beats extension") << "a.dat"
                                                  << "csv"
                                                  << "csv";
        QTest::newRow("unknown extension") << "a.xlsx"
                                           << "auto"
                                           << "";
        QTest::newRow("unknown format") << "a.csv"
                                        << "excel"
                                        << "";
    }

    void formatFromExtension()
    {
        QFETCH(QString, path);
        QFETCH(QString, format);
        QFETCH(QString, expected);
        const auto got = resolveInputFormat(path, format);
        QCOMPARE(got ? *got : QString(), expected);
    }

    void previewForTheImportDialog()
    {
        QByteArray content("# exported\ntime;lat;lon;alt\n");
        for (int i = 0; i < 30; ++i)
            content += "2021-09-06T02:47:" + QByteArray::number(10 + i) + "Z;47,5;-122,5;"
                + QByteArray::number(i) + "\n";
        const QString path = write(QStringLiteral("preview.csv"), content);
        auto preview = previewCsv(path, 5);
        QVERIFY(preview);
        QCOMPARE(preview->delimiter, QLatin1Char(';'));
        QCOMPARE(preview->header,
            QStringList({ QStringLiteral("time"), QStringLiteral("lat"), QStringLiteral("lon"),
                QStringLiteral("alt") }));
        QCOMPARE(preview->rows.size(), 5);
        QCOMPARE(preview->rows[0].value(1), QStringLiteral("47,5"));
        QCOMPARE(preview->lines[0], 3);
        QCOMPARE(preview->preset, QStringLiteral("generic"));
        QCOMPARE(preview->columns.value(QStringLiteral("alt")), QStringLiteral("alt"));
        QCOMPARE(preview->timeFormat, QStringLiteral("iso"));
        QVERIFY(preview->problem.isEmpty());

        auto noLat = previewCsv(write(QStringLiteral("nolat.csv"), "time,x,y\n1,2,3\n"));
        QVERIFY(noLat);
        QVERIFY(noLat->problem.contains(QLatin1String("latitude")));
    }
};

QTEST_GUILESS_MAIN(TestTrackReader)
#include "tst_trackreader.moc"
