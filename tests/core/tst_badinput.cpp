// Bad input never crashes and always says where and what: every case gives an Error whose
// toString() is "file[:line]: problem", or (for a few bad rows) a track plus file:line warnings.

#include "io/trackreader.h"

#include "specialfiles.h"
#include "testfiles.h"
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <QTest>

using namespace skytrace;

namespace {

QByteArray goodRows(int n, int from = 0)
{
    QByteArray out;
    for (int i = from; i < from + n; ++i)
        out += "2021-09-06T02:47:" + QByteArray::number(10 + i % 50).rightJustified(2, '0') + "."
            + QByteArray::number(i / 50).rightJustified(3, '0') + "Z,47.5,-122.5\n";
    return out;
}

} // namespace

class TestBadInput : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &content)
    {
        return test::writeTestFile(m_dir, name, content);
    }

private slots:
    void fileErrors_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<int>("line"); // 0 = the error is about the whole file
        QTest::addColumn<QString>("problem");
        const QByteArray header = "time,lat,lon\n";
        QTest::newRow("empty file") << "empty.csv" << QByteArray() << 0 << "the file is empty";
        QTest::newRow("only comments")
            << "comments.csv" << QByteArray("# nothing\n# here\n") << 0 << "the file is empty";
        QTest::newRow("header only") << "header.csv" << header << 1 << "only a header, no data rows";
        QTest::newRow("header after comment") << "header2.csv"
                                              << "# c\n" + header << 2 << "only a header, no data rows";
        QTest::newRow("missing lat")
            << "nolat.csv" << QByteArray("time,lon\n1,2\n") << 1
            << "no latitude column (expected one of: lat, latitude; or map role \"lat\" "
               "explicitly); the header has: time, lon";
        QTest::newRow("missing lon") << "nolon.csv" << QByteArray("time,lat\n1,2\n") << 1
                                     << "no longitude column";
        QTest::newRow("missing time") << "notime.csv" << QByteArray("when,lat,lon\n1,2,3\n") << 1
                                      << "no time column (expected one of: time, timestamp, datetime, t";
        QTest::newRow("unparseable time column") << "badtime.csv" << header + "noon,1,2\nlater,1,2\n"
                                                 << 2 << "time column \"time\": time format not recognised";
        QTest::newRow("too many bad latitudes")
            << "badlat.csv"
            << header + goodRows(90) + "2021-09-06T03:00:00Z,91,2\n"
                + QByteArray("2021-09-06T03:00:01Z,-95,2\n").repeated(9)
            << 92 << "10 of 100 rows (10.0 %) are invalid, more than the allowed 5 %";
        QTest::newRow("too many bad longitudes")
            << "badlon.csv" << header + goodRows(10) + "2021-09-06T03:00:00Z,1,181\n"
            << 12 << "1 of 11 rows (9.1 %) are invalid";
        QTest::newRow("all rows invalid")
            << "allbad.csv" << header + "2021-09-06T03:00:00Z,x,2\n2021-09-06T03:00:01Z,y,2\n"
            << 2 << "no usable row: all 2 rows are invalid; the first: bad number: lat \"x\"";
        QTest::newRow("ragged rows") << "ragged.csv" << header + goodRows(5) + "2021-09-06T03:00:00Z,1\n"
                                     << 7 << "ragged row: 2 fields, the header has 3";
        QTest::newRow("unterminated quote")
            << "quote.csv" << header + goodRows(3) + "\"2021-09-06T03:00:00Z,1,2\n"
            << 5 << "unterminated quoted field";
        QByteArray binary(4096, '\0');
        QRandomGenerator rng(7);
        for (char &c : binary)
            c = char(rng.bounded(256));
        binary[100] = '\0';
        QTest::newRow("binary garbage")
            << "garbage.csv" << binary << -1 << "not a text file (binary data at byte";
        QTest::newRow("binary garbage as gpx")
            << "garbage.gpx" << binary << 0 << "cannot open as GPX vector data";
        QTest::newRow("binary garbage as kml") << "garbage.kml" << binary << -1 << "not valid KML/XML";
        QTest::newRow("utf-16") << "utf16.csv" << QByteArray("\xFF\xFEt\0i\0m\0e\0", 10) << 0 << "UTF-16";
        QTest::newRow("dji without any fix")
            << "dji.csv"
            << QByteArray("time(millisecond),datetime(utc),latitude,longitude\n"
                          "0,2021-09-06 02:47:58,0,0\n100,2021-09-06 02:47:58,0,0\n")
            << 2 << "no usable row: all 2 rows have no GPS fix";
        QTest::newRow("unknown extension")
            << "track.xlsx" << QByteArray("x") << 0 << "cannot tell the format";
    }

    void fileErrors()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, content);
        QFETCH(int, line);
        QFETCH(QString, problem);
        const QString path = write(name, content);
        ReadReport report;
        const auto track = readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY(!track);
        const QString text = track.error().toString();
        qInfo("%s", qPrintable(QString(text).replace(m_dir.path(), QStringLiteral("<tmp>"))));
        QCOMPARE(track.error().file, path);
        if (line >= 0)
            QCOMPARE(track.error().line, qint64(line));
        else
            QVERIFY(track.error().line > 0); // some line, where the reader found the garbage
        QVERIFY2(text.startsWith(path
                     + (track.error().line > 0 ? QLatin1Char(':') + QString::number(track.error().line)
                                               : QString())
                     + QStringLiteral(": ")),
            qPrintable(text));
        QVERIFY2(text.contains(problem), qPrintable(text));
    }

    void fewBadRowsAreSkippedWithWarnings()
    {
        const QByteArray content = "time,lat,lon\n" + goodRows(60) + "2021-09-06T03:00:00Z,91,2\n"
            + goodRows(20, 60) + "2021-09-06T03:00:01Z,1,-180.5\n" + "bad-time,1,2\n" + goodRows(20, 80);
        const QString path = write(QStringLiteral("fewbad.csv"), content);
        ReadReport report;
        const auto track = readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(100));
        QCOMPARE(report.rowsSkipped, 3);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("latitude out of range")), 1);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("longitude out of range")), 1);
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad time")), 1);
        QCOMPARE(report.messages.value(0),
            path + QStringLiteral(":62: latitude out of range: 91 is not in [-90, 90]"));
        QCOMPARE(report.messages.value(1),
            path + QStringLiteral(":83: longitude out of range: -180.5 is not in [-180, 180]"));
        QCOMPARE(report.messages.value(2),
            path + QStringLiteral(":84: bad time: time \"bad-time\" does not parse as a time (format iso)"));

        // The same file with a stricter limit is rejected; a looser one lets more through.
        ReadOptions strict;
        strict.maxBadRowFraction = 0.01;
        const auto rejected = readTrack(path, InputRole::Truth, strict);
        QVERIFY(!rejected);
        QCOMPARE(rejected.error().line, 62);
    }

    // int64 nanoseconds overflow beyond 1677–2262: such a time must be a row problem, never a
    // wrapped value (year 2600 wrapped to 2015 and the row was kept).
    void timesOutOfRangeAreSkipped_data()
    {
        QTest::addColumn<QByteArray>("name");
        QTest::addColumn<QByteArray>("rows"); // 3 bad rows after 100 good ones
        QTest::newRow("iso year 1000")
            << QByteArray("iso.csv") << QByteArray("1000-01-01T00:00:00Z,1,2\n").repeated(3);
        QTest::newRow("iso year 2600 (wraps into range)")
            << QByteArray("iso2.csv") << QByteArray("2600-01-01T00:00:00Z,1,2\n").repeated(3);
        QTest::newRow("iso year 1899")
            << QByteArray("iso3.csv") << QByteArray("1899-12-31T23:59:59Z,1,2\n").repeated(3);
        QTest::newRow("iso year 2100")
            << QByteArray("iso4.csv") << QByteArray("2100-01-01T00:00:00Z,1,2\n").repeated(3);
        QTest::newRow("epoch -9e9 s") << QByteArray("epoch.csv") << QByteArray("-9e9,1,2\n").repeated(3);
    }
    void timesOutOfRangeAreSkipped()
    {
        QFETCH(QByteArray, name);
        QFETCH(QByteArray, rows);
        const bool epoch = name.startsWith("epoch");
        QByteArray good;
        for (int i = 0; i < 100; ++i)
            good += epoch ? QByteArray::number(1630896478 + i) + ",47.5,-122.5\n" : goodRows(1, i);
        const QString path = write(QString::fromLatin1(name), "time,lat,lon\n" + good + rows);
        ReadReport report;
        ReadOptions options;
        options.timeFormat = epoch ? QStringLiteral("epoch_s") : QStringLiteral("iso");
        const auto track = readTrack(path, InputRole::Truth, options, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(100));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("time out of range")), 3);
        QCOMPARE(report.messages.value(0),
            path
                + QStringLiteral(
                    ":102: time out of range: the time is not between 1900-01-01 and 2099-12-31 UTC"));
        for (const GeoFix &f : track->fixes)
            QVERIFY(isTimeInRange(f.t));
    }

    void messagesAreCapped()
    {
        QByteArray content = "time,lat,lon\n" + goodRows(2000);
        content += QByteArray("2021-09-06T03:00:00Z,x,2\n").repeated(50);
        ReadReport report;
        QVERIFY(readTrack(write(QStringLiteral("many.csv"), content), InputRole::Truth, {}, &report));
        QCOMPARE(report.rowsSkipped, 50);
        QCOMPARE(report.messages.size(), ReadReport::kMaxMessages);
    }

    void directoryAndMissingFile()
    {
        const QString dir = m_dir.filePath(QStringLiteral("adir.csv"));
        QVERIFY(QDir().mkpath(dir));
        const auto a = readTrack(dir, InputRole::Truth);
        QVERIFY(!a);
        QCOMPARE(a.error().toString(), dir + QStringLiteral(": is a directory, not a file"));
        const auto b = readSensors(dir);
        QVERIFY(!b);
        QCOMPARE(b.error().toString(), dir + QStringLiteral(": is a directory, not a file"));
        const QString missing = m_dir.filePath(QStringLiteral("missing.csv"));
        const auto c = readTrack(missing, InputRole::Truth);
        QVERIFY(!c);
        QCOMPARE(c.error().toString(), missing + QStringLiteral(": file not found"));
        const auto d = readTrack(m_dir.filePath(QStringLiteral("missing.gpx")), InputRole::Truth);
        QVERIFY(!d);
        QVERIFY(d.error().toString().endsWith(QLatin1String(": file not found")));
        QVERIFY(!previewCsv(missing));
    }

    // A FIFO blocked the reader forever; a device never ends. Both are refused before opening.
    void specialFilesAreRefused_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("fifo csv") << "pipe.csv";
        QTest::newRow("fifo kml") << "pipe.kml";
        QTest::newRow("fifo gpx") << "pipe.gpx";
        QTest::newRow("fifo geojson") << "pipe.geojson";
    }
    void specialFilesAreRefused()
    {
        QFETCH(QString, name);
        const QString fifo = m_dir.filePath(name);
        QVERIFY(test::makeFifo(fifo));
        Expected<Track> track = makeError(QStringLiteral("not run"));
        QVERIFY2(test::finishesWithin([&] { track = readTrack(fifo, InputRole::Truth); }, 10, fifo),
            "the reader blocked on a FIFO");
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            fifo + QStringLiteral(": is not a regular file (a device, pipe or socket)"));
        Expected<std::vector<Sensor>> sensors = makeError(QStringLiteral("not run"));
        QVERIFY(test::finishesWithin([&] { sensors = readSensors(fifo); }, 10, fifo));
        QVERIFY(!sensors);
        QVERIFY(!previewCsv(fifo));
    }
    void deviceIsRefused()
    {
        ReadOptions csv;
        csv.format = QStringLiteral("csv");
        const auto track = readTrack(QStringLiteral("/dev/zero"), InputRole::Truth, csv);
        QVERIFY(!track);
        QCOMPARE(track.error().toString(),
            QStringLiteral("/dev/zero: is not a regular file (a device, pipe or socket)"));
    }

    void sensorsErrors()
    {
        const auto noLat = readSensors(write(QStringLiteral("s.csv"), "name,lon\nA,1\n"));
        QVERIFY(!noLat);
        QVERIFY(noLat.error().toString().contains(QLatin1String("s.csv:1: no latitude column")));
        const auto headerOnly = readSensors(write(QStringLiteral("s2.csv"), "name,lat,lon\n"));
        QVERIFY(!headerOnly);
        QCOMPARE(headerOnly.error().line, 1);
    }

    // Random damage to a valid file: any result is fine as long as an error names the file.
    void mutatedFilesNeverCrash()
    {
        const QByteArray good
            = "time;lat;lon;alt\n# c\n\"2021-09-06T02:47:58Z\";47,5;-122,5;1\n" + goodRows(40);
        QRandomGenerator rng(42);
        const char alphabet[] = ",;\t|\"\n\r#.:-+0123456789eTZ \x00\xEF\xBB\xBF";
        for (int round = 0; round < 400; ++round) {
            QByteArray data = good;
            const int edits = 1 + int(rng.bounded(20));
            for (int e = 0; e < edits; ++e) {
                const int at = int(rng.bounded(data.size() + 1));
                const char c = alphabet[rng.bounded(int(sizeof alphabet) - 1)];
                switch (rng.bounded(3)) {
                case 0:
                    data.insert(at, c);
                    break;
                case 1:
                    if (at < data.size())
                        data[at] = c;
                    break;
                default:
                    data.remove(at, int(rng.bounded(8)));
                }
            }
            const QString path = write(QStringLiteral("mutated.csv"), data);
            ReadReport report;
            const auto track = readTrack(path, InputRole::Truth, {}, &report);
            if (!track) {
                QVERIFY(track.error().toString().startsWith(path));
            } else {
                QVERIFY(!track->fixes.empty());
                QVERIFY(std::is_sorted(track->fixes.begin(), track->fixes.end(),
                    [](const GeoFix &a, const GeoFix &b) { return a.t < b.t; }));
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestBadInput)
#include "tst_badinput.moc"
