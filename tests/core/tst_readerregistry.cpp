// The reader registry: one entry per format, consistent names and extensions, every OGR driver
// known to GDAL, and every registered format read end to end (track and sensors) through the
// front door from a real file. A format added to the registry without a sample here fails
// `everyFormatReadsThroughTheFrontDoor`, so a new reader cannot go untested.

#include "io/gdalreader.h"
#include "io/readerregistry.h"
#include "io/trackreader.h"

#include "testfiles.h"
#include <QSet>
#include <QTemporaryDir>

#include <QTest>

#include <gdal.h>
#include <gdal_utils.h>

#include <cmath>

using namespace skytrace;

namespace {

// Three fixes 1 s apart near Seattle and one sensor "S1", as GeoJSON (also the source of the
// GeoPackage and Shapefile samples, converted by GDAL itself).
const QByteArray kGeoJsonTrack
    = "{\"type\":\"FeatureCollection\",\"features\":[\n"
      "{\"type\":\"Feature\",\"properties\":{\"time\":\"2021-09-06T02:47:10Z\",\"name\":\"S1\"},\"geometry\":"
      "{\"type\":\"Point\",\"coordinates\":[-122.5,47.5,10]}},\n"
      "{\"type\":\"Feature\",\"properties\":{\"time\":\"2021-09-06T02:47:11Z\",\"name\":\"S2\"},\"geometry\":"
      "{\"type\":\"Point\",\"coordinates\":[-122.5001,47.5001,11]}},\n"
      "{\"type\":\"Feature\",\"properties\":{\"time\":\"2021-09-06T02:47:12Z\",\"name\":\"S3\"},\"geometry\":"
      "{\"type\":\"Point\",\"coordinates\":[-122.5002,47.5002,12]}}]}";

const QByteArray kCsvTrack = "time,lat,lon,alt,name\n"
                             "2021-09-06T02:47:10Z,47.5,-122.5,10,S1\n"
                             "2021-09-06T02:47:11Z,47.5001,-122.5001,11,S2\n"
                             "2021-09-06T02:47:12Z,47.5002,-122.5002,12,S3\n";

const QByteArray kGpxTrack
    = "<?xml version=\"1.0\"?>\n"
      "<gpx version=\"1.1\" creator=\"test\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
      "<wpt lat=\"47.5\" lon=\"-122.5\"><ele>10</ele><name>S1</name></wpt>\n"
      "<wpt lat=\"47.5001\" lon=\"-122.5001\"><ele>11</ele><name>S2</name></wpt>\n"
      "<wpt lat=\"47.5002\" lon=\"-122.5002\"><ele>12</ele><name>S3</name></wpt>\n"
      "<trk><trkseg>\n"
      "<trkpt lat=\"47.5\" lon=\"-122.5\"><ele>10</ele><time>2021-09-06T02:47:10Z</time></trkpt>\n"
      "<trkpt lat=\"47.5001\" lon=\"-122.5001\"><ele>11</ele><time>2021-09-06T02:47:11Z</time></trkpt>\n"
      "<trkpt lat=\"47.5002\" lon=\"-122.5002\"><ele>12</ele><time>2021-09-06T02:47:12Z</time></trkpt>\n"
      "</trkseg></trk></gpx>\n";

const QByteArray kKmlTrack
    = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\" "
      "xmlns:gx=\"http://www.google.com/kml/ext/2.2\"><Document>\n"
      "<Placemark><name>S1</name><Point><coordinates>-122.5,47.5,10</coordinates></Point></Placemark>\n"
      "<Placemark><name>S2</name><Point><coordinates>-122.5001,47.5001,11</coordinates></Point></Placemark>\n"
      "<Placemark><name>S3</name><Point><coordinates>-122.5002,47.5002,12</coordinates></Point></Placemark>\n"
      "<Placemark><gx:Track>\n"
      "<when>2021-09-06T02:47:10Z</when><when>2021-09-06T02:47:11Z</when><when>2021-09-06T02:47:12Z</when>\n"
      "<gx:coord>-122.5 47.5 10</gx:coord><gx:coord>-122.5001 47.5001 11</gx:coord><gx:coord>-122.5002 "
      "47.5002 12</gx:coord>\n"
      "</gx:Track></Placemark></Document></kml>\n";

// The same three fixes as a PX4 ULog (vehicle_gps_position, int32 1e-7°, time_utc_usec) and as an
// ArduPilot DataFlash log (GPS: week 2174, 96448 s into it = 02:47:10 UTC with the 18 leap seconds).
template<typename T>
void put(QByteArray &b, T v)
{
    b.append(reinterpret_cast<const char *>(&v), sizeof v);
}

QByteArray ulogTrack()
{
    QByteArray b("ULog\x01\x12\x35\x01", 8);
    put<quint64>(b, 0);
    const auto message = [&b](char type, const QByteArray &body) {
        put<quint16>(b, quint16(body.size()));
        b.append(type);
        b.append(body);
    };
    message('F',
        "vehicle_gps_position:uint64_t timestamp;uint64_t time_utc_usec;int32_t lat;int32_t lon;"
        "int32_t alt;uint8_t fix_type;");
    message('A', QByteArray("\0\0\0", 3) + "vehicle_gps_position");
    for (int i = 0; i < 3; ++i) {
        QByteArray d("\0\0", 2);
        put<quint64>(d, 1'000'000 * quint64(i + 1));
        put<quint64>(d, (1630896430 + quint64(i)) * 1'000'000);
        put<qint32>(d, 475000000 + 1000 * i);
        put<qint32>(d, -1225000000 - 1000 * i);
        put<qint32>(d, 10000 + 1000 * i);
        put<quint8>(d, 3);
        message('D', d);
    }
    return b;
}

QByteArray dataflashTrack()
{
    QByteArray b("\xa3\x95\x80\x82", 4);
    b.append(char(3 + 8 + 1 + 4 + 2 + 4 + 4 + 4));
    b.append(QByteArray("GPS").leftJustified(4, '\0'));
    b.append(QByteArray("QBIHLLe").leftJustified(16, '\0'));
    b.append(QByteArray("TimeUS,Status,GMS,GWk,Lat,Lng,Alt").leftJustified(64, '\0'));
    for (int i = 0; i < 3; ++i) {
        b.append("\xa3\x95\x82", 3);
        put<quint64>(b, 1'000'000 * quint64(i + 1));
        put<quint8>(b, 3);
        put<quint32>(b, 96'448'000 + 1000 * quint32(i));
        put<quint16>(b, 2174);
        put<qint32>(b, 475000000 + 1000 * i);
        put<qint32>(b, -1225000000 - 1000 * i);
        put<qint32>(b, 1000 + 100 * i);
    }
    return b;
}

} // namespace

class TestReaderRegistry : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    // A sample of `format` on disk, or an empty string when the test has none (a failure).
    QString sample(const QString &format)
    {
        if (format == QLatin1String("csv"))
            return test::writeTestFile(m_dir, QStringLiteral("track.csv"), kCsvTrack);
        if (format == QLatin1String("gpx"))
            return test::writeTestFile(m_dir, QStringLiteral("track.gpx"), kGpxTrack);
        if (format == QLatin1String("kml"))
            return test::writeTestFile(m_dir, QStringLiteral("track.kml"), kKmlTrack);
        if (format == QLatin1String("geojson"))
            return test::writeTestFile(m_dir, QStringLiteral("track.geojson"), kGeoJsonTrack);
        if (format == QLatin1String("ulog"))
            return test::writeTestFile(m_dir, QStringLiteral("track.ulg"), ulogTrack());
        if (format == QLatin1String("dataflash"))
            return test::writeTestFile(m_dir, QStringLiteral("track.bin"), dataflashTrack());
        if (format == QLatin1String("tlog")) // SYSTEM_TIME and three GLOBAL_POSITION_INT, MAVLink v1
            return test::writeTestFile(m_dir, QStringLiteral("track.tlog"),
                QByteArray::fromHex("0005cb4aaa588660fe0c00010102608658aa4acb0500f4010000d5e60005cb4aaa6075a0"
                                    "fe1c01010121e8030000c0ec4f1cc0fbfbb610270000000000000000000000000000eb7e"
                                    "0005cb4aaa6fb7e0fe1c02010121d0070000a8f04f1cd8f7fbb6f82a0000000000000000"
                                    "0000000000001aa30005cb4aaa7efa20fe1c03010121b80b000090f44f1cf0f3fbb6e02e"
                                    "0000000000000000000000000000153f"));
        const ReaderInfo *reader = readerForFormat(format);
        if (!reader || !reader->gdalDriver)
            return {};
        // Any other OGR format: GDAL converts the GeoJSON sample (as ogr2ogr would).
        const QString source = test::writeTestFile(m_dir, QStringLiteral("source.geojson"), kGeoJsonTrack);
        const QString path
            = m_dir.filePath(QStringLiteral("track.") + QLatin1String(reader->extensions.front()));
        GdalReader::ensureRegistered();
        // Times stay the ISO text they are (a Shapefile has no DateTime field type).
        const char *const openOptions[] = { "DATE_AS_STRING=YES", nullptr };
        GDALDatasetH src
            = GDALOpenEx(source.toUtf8().constData(), GDAL_OF_VECTOR, nullptr, openOptions, nullptr);
        if (!src)
            return {};
        char *argv[] = { const_cast<char *>("-f"), const_cast<char *>(reader->gdalDriver), nullptr };
        GDALVectorTranslateOptions *options = GDALVectorTranslateOptionsNew(argv, nullptr);
        int usageError = 0;
        GDALDatasetH out
            = GDALVectorTranslate(path.toUtf8().constData(), nullptr, 1, &src, options, &usageError);
        GDALVectorTranslateOptionsFree(options);
        GDALClose(src);
        if (!out)
            return {};
        GDALClose(out);
        return path;
    }

private slots:
    void namesAndExtensionsAreUnique()
    {
        QSet<QString> names;
        QSet<QString> extensions;
        for (const ReaderInfo &reader : readerRegistry()) {
            QVERIFY(reader.format && reader.title && reader.readTrack && reader.readSensors);
            QVERIFY2(!reader.extensions.empty(), reader.format);
            QVERIFY2(!names.contains(QLatin1String(reader.format)), reader.format);
            names << QLatin1String(reader.format);
            for (const char *alias : reader.aliases) {
                QVERIFY2(!names.contains(QLatin1String(alias)), alias);
                names << QLatin1String(alias);
            }
            for (const char *ext : reader.extensions) {
                QVERIFY2(!extensions.contains(QLatin1String(ext)), ext);
                QCOMPARE(QString::fromLatin1(ext), QString::fromLatin1(ext).toLower());
                extensions << QLatin1String(ext);
                // The extension selects this reader, and the file filter lists it.
                QCOMPARE(readerForPath(QStringLiteral("dir.x/file.") + QString::fromLatin1(ext).toUpper()),
                    &reader);
                QVERIFY(readerFilePatterns()
                            .split(QLatin1Char(' '))
                            .contains(QStringLiteral("*.") + QLatin1String(ext)));
            }
            QCOMPARE(
                readerForFormat(QStringLiteral(" %1 ").arg(QString::fromLatin1(reader.format).toUpper())),
                &reader);
            QVERIFY(readerFormatNames().split(QStringLiteral(", ")).contains(QLatin1String(reader.format)));
        }
        QVERIFY(!readerForFormat(QStringLiteral("auto")));
        QVERIFY(!readerForPath(QStringLiteral("a.xlsx")));
        QVERIFY(!readerForPath(QStringLiteral("csv")));
    }

    void everyOgrDriverIsKnownToGdal()
    {
        GdalReader::ensureRegistered();
        for (const ReaderInfo &reader : readerRegistry()) {
            if (!reader.gdalDriver)
                continue;
            GDALDriverH driver = GDALGetDriverByName(reader.gdalDriver);
            QVERIFY2(driver, reader.gdalDriver);
            QVERIFY2(GDALGetMetadataItem(driver, GDAL_DCAP_VECTOR, nullptr), reader.gdalDriver);
        }
    }

    void everyFormatReadsThroughTheFrontDoor()
    {
        for (const ReaderInfo &reader : readerRegistry()) {
            const QString format = QLatin1String(reader.format);
            const QString path = sample(format);
            QVERIFY2(!path.isEmpty(),
                qPrintable(QStringLiteral("no sample for format %1 in this test").arg(format)));
            QCOMPARE(*resolveInputFormat(path, QStringLiteral("auto")), format);

            ReadReport report;
            const auto track = readTrack(path, InputRole::Truth, {}, &report);
            QVERIFY2(track,
                qPrintable(track ? QString() : format + QStringLiteral(": ") + track.error().toString()));
            QCOMPARE(track->fixes.size(), size_t(3));
            QCOMPARE(track->fixes[2].t - track->fixes[0].t, TimeNs(2) * kNsPerSecond);
            QVERIFY(std::abs(track->fixes[1].lat - 47.5001) < 1e-9);
            QVERIFY(std::abs(track->fixes[1].lon + 122.5001) < 1e-9);
            QCOMPARE(report.rowsKept, qint64(3));

            // The explicit format name reads the same file, whatever its extension says.
            ReadOptions explicitFormat;
            explicitFormat.format = format.toUpper();
            QVERIFY(readTrack(path, InputRole::Truth, explicitFormat));

            const auto sensors = readSensors(path);
            // A flight log holds no sensor positions: its reader says so.
            if (format == QLatin1String("ulog") || format == QLatin1String("dataflash")
                || format == QLatin1String("tlog")) {
                QVERIFY(!sensors);
                QVERIFY(sensors.error().toString().contains(QStringLiteral("holds no sensor positions")));
                continue;
            }
            QVERIFY2(sensors,
                qPrintable(sensors ? QString() : format + QStringLiteral(": ") + sensors.error().toString()));
            QCOMPARE(sensors->size(), size_t(3));
            QCOMPARE(sensors->front().name, QStringLiteral("S1"));
        }
    }
};

QTEST_GUILESS_MAIN(TestReaderRegistry)
#include "tst_readerregistry.moc"
