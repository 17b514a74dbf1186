// KmlReader: gx:Track with <when>/<gx:coord>, timed and untimed Placemark points, LineString-only
// files, malformed tracks and XML errors with their line numbers.

#include "io/kmlreader.h"
#include "io/trackreader.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace skytrace;

namespace {

const QByteArray kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" // 1
                           "<kml xmlns=\"http://www.opengis.net/kml/2.2\" " // 2
                           "xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n<Document>\n"; // 3

} // namespace

class TestKmlReader : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    QString write(const QString &name, const QByteArray &body)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            qFatal("cannot write");
        f.write(kHeader + body + "</Document>\n</kml>\n");
        return path;
    }

private slots:
    void gxTrack()
    {
        const QString path = write(QStringLiteral("track.kml"),
            "<Placemark><name>flight</name>\n" // 4
            "<gx:Track>\n" // 5
            "<when>2021-09-06T02:47:58.123Z</when>\n" // 6
            "<when>2021-09-06T04:47:59+02:00</when>\n" // 7
            "<when>2021-09-06T02:47:58.623Z</when>\n" // 8
            "<gx:coord>-122.6266687 47.5726823 8.5</gx:coord>\n"
            "<gx:coord>-122.6265 47.5727 9</gx:coord>\n"
            "<gx:coord>-122.6264 47.5728</gx:coord>\n"
            "</gx:Track></Placemark>\n");
        ReadReport report;
        auto track = readTrack(path, InputRole::Truth, {}, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(3));
        QVERIFY(report.wasSorted); // the third <when> is earlier than the second
        QCOMPARE(track->fixes[0].t, qint64(1630896478123) * kNsPerMs);
        QCOMPARE(track->fixes[1].t, qint64(1630896478623) * kNsPerMs);
        QCOMPARE(track->fixes[2].t, qint64(1630896479) * kNsPerSecond);
        QCOMPARE(track->fixes[0].lat, 47.5726823);
        QCOMPARE(track->fixes[0].lon, -122.6266687);
        QCOMPARE(track->fixes[0].alt, 8.5);
        QVERIFY(std::isnan(track->fixes[1].alt)); // "lon lat" only
        QCOMPARE(track->fixes[2].sourceLine, 7);
        QCOMPARE(report.preset, QStringLiteral("kml"));
    }

    void timedPlacemarksAndSensors()
    {
        const QString path = write(QStringLiteral("points.kml"),
            "<Folder><Placemark><name>N1</name><TimeStamp><when>2021-09-06T02:47:58Z</when>"
            "</TimeStamp><Point><coordinates>-78.657,35.77,100</coordinates></Point></Placemark>\n"
            "<Placemark><name>N2</name><Point><coordinates> -78.658 , 35.771 </coordinates>"
            "</Point></Placemark></Folder>\n");
        auto sensors = readSensors(path);
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(sensors->size(), size_t(2));
        QCOMPARE(sensors->at(0).name, QStringLiteral("N1"));
        QCOMPARE(sensors->at(0).alt, 100.0);
        QCOMPARE(sensors->at(1).lat, 35.771);
        QCOMPARE(sensors->at(1).lon, -78.658);
        auto track = readTrack(path, InputRole::Estimates); // only N1 has a time
        QVERIFY(track);
        QCOMPARE(track->fixes.size(), size_t(1));
        QCOMPARE(track->fixes[0].t, qint64(1630896478) * kNsPerSecond);
    }

    void lineStringOnlyIsAClearError()
    {
        const QString path = write(QStringLiteral("line.kml"),
            "<Placemark><name>Home</name><Point><coordinates>-122.6,47.5,0</coordinates></Point>"
            "</Placemark>\n" // 4
            "<Placemark>\n" // 5
            "<LineString><coordinates>-122.6,47.5,0 -122.7,47.6,0</coordinates></LineString>\n"
            "</Placemark>\n");
        for (InputRole role : { InputRole::Truth, InputRole::Estimates }) {
            auto track = readTrack(path, role);
            QVERIFY(!track);
            QCOMPARE(track.error().toString(),
                path
                    + QStringLiteral(
                        ":6: KML has no timestamps (LineString); export a gx:Track or use CSV/GPX"));
        }
        QVERIFY(readSensors(path)); // the point is still a sensor
    }

    void mismatchedTrack()
    {
        const QString path = write(QStringLiteral("mismatch.kml"),
            "<Placemark>\n<gx:Track>\n<when>2021-09-06T02:47:58Z</when>\n"
            "<when>2021-09-06T02:47:59Z</when>\n<gx:coord>-122.6 47.5 0</gx:coord>\n"
            "</gx:Track>\n</Placemark>\n");
        auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        QCOMPARE(track.error().line, 5);
        QVERIFY2(track.error().message.contains(QLatin1String("2 <when> but 1 <gx:coord>")),
            qPrintable(track.error().message));
    }

    void badWhenSkipsTheRow()
    {
        QByteArray body = "<Placemark><gx:Track>\n"; // line 4
        for (int i = 0; i < 30; ++i)
            body += "<when>2021-09-06T02:47:" + QByteArray::number(10 + i) + "Z</when>\n";
        body += "<when>yesterday</when>\n"; // line 35
        for (int i = 0; i < 31; ++i)
            body += "<gx:coord>-122.6 47.5 0</gx:coord>\n";
        body += "</gx:Track></Placemark>\n";
        ReadReport report;
        auto track = readTrack(write(QStringLiteral("badwhen.kml"), body), InputRole::Truth, {}, &report);
        QVERIFY(track);
        QCOMPARE(track->fixes.size(), size_t(30));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("bad time")), 1);
        QVERIFY2(report.messages.value(0).contains(QLatin1String("badwhen.kml:35: bad time")),
            qPrintable(report.messages.value(0)));
    }

    void xmlErrorHasItsLine()
    {
        const QString path = m_dir.filePath(QStringLiteral("broken.kml"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(kHeader + "<Placemark>\n<name>x</nam>\n");
        f.close();
        auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        QCOMPARE(track.error().line, 5);
        QVERIFY(track.error().message.startsWith(QLatin1String("not valid KML/XML")));
    }
};

QTEST_GUILESS_MAIN(TestKmlReader)
#include "tst_kmlreader.moc"
