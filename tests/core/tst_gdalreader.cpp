// GdalReader: point sets with time attributes written with OGR in the test (GeoJSON, GeoPackage,
// Shapefile), a hand-written GPX, sensors as named points, reprojection from UTM.

#include "io/gdalreader.h"
#include "io/trackreader.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <cmath>

using namespace skytrace;

namespace {

struct Point
{
    double lat, lon, alt;
    int second; // 2021-09-06T02:47:<second>
    int millisecond;
    const char *name;
};

const Point kPoints[] = {
    { 47.5726823, -122.6266687, 8.5, 58, 123, "A" },
    { 47.5727823, -122.6265687, 9.5, 59, 0, "B" },
    { 47.5728823, -122.6264687, 10.5, 59, 500, "C" },
};

qint64 expectedNs(const Point &p)
{
    return (qint64(1630896420) + p.second) * kNsPerSecond + p.millisecond * kNsPerMs; // 02:47:00 + s
}

enum class TimeKind
{
    DateTime,
    String
};

// Writes kPoints as a point layer; the CRS is EPSG:epsg (coordinates transformed from WGS84).
void writePoints(const QString &path, const char *driverName, int epsg, TimeKind kind, const char *timeField,
    bool withName = false)
{
    GDALAllRegister();
    GDALDriverH driver = GDALGetDriverByName(driverName);
    QVERIFY(driver);
    GDALDatasetH ds = GDALCreate(driver, path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr);
    QVERIFY(ds);
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(srs, epsg);
    OSRSetAxisMappingStrategy(srs, OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(wgs84, 4326);
    OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER);
    OGRCoordinateTransformationH ct = epsg == 4326 ? nullptr : OCTNewCoordinateTransformation(wgs84, srs);
    OGRLayerH layer = GDALDatasetCreateLayer(ds, "points", srs, wkbPoint, nullptr);
    QVERIFY(layer);
    OGRFieldDefnH timeDefn = OGR_Fld_Create(timeField, kind == TimeKind::DateTime ? OFTDateTime : OFTString);
    OGR_L_CreateField(layer, timeDefn, TRUE);
    OGR_Fld_Destroy(timeDefn);
    OGRFieldDefnH altDefn = OGR_Fld_Create("alt", OFTReal);
    OGR_L_CreateField(layer, altDefn, TRUE);
    OGR_Fld_Destroy(altDefn);
    if (withName) {
        OGRFieldDefnH nameDefn = OGR_Fld_Create("name", OFTString);
        OGR_L_CreateField(layer, nameDefn, TRUE);
        OGR_Fld_Destroy(nameDefn);
    }
    for (const Point &p : kPoints) {
        OGRFeatureH f = OGR_F_Create(OGR_L_GetLayerDefn(layer));
        const int ti = OGR_F_GetFieldIndex(f, timeField);
        if (kind == TimeKind::DateTime) {
            OGR_F_SetFieldDateTimeEx(f, ti, 2021, 9, 6, 2, 47, float(p.second + p.millisecond / 1000.0), 100);
        } else {
            const QByteArray text = QStringLiteral("2021-09-06T02:47:%1.%2Z")
                                        .arg(p.second, 2, 10, QLatin1Char('0'))
                                        .arg(p.millisecond, 3, 10, QLatin1Char('0'))
                                        .toLatin1();
            OGR_F_SetFieldString(f, ti, text.constData());
        }
        OGR_F_SetFieldDouble(f, OGR_F_GetFieldIndex(f, "alt"), p.alt);
        if (withName)
            OGR_F_SetFieldString(f, OGR_F_GetFieldIndex(f, "name"), p.name);
        double x = p.lon, y = p.lat, z = 0;
        if (ct)
            OCTTransform(ct, 1, &x, &y, &z);
        OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint);
        OGR_G_SetPoint_2D(g, 0, x, y);
        OGR_F_SetGeometryDirectly(f, g);
        QCOMPARE(OGR_L_CreateFeature(layer, f), OGRERR_NONE);
        OGR_F_Destroy(f);
    }
    if (ct)
        OCTDestroyCoordinateTransformation(ct);
    OSRRelease(srs);
    OSRRelease(wgs84);
    GDALClose(ds);
}

void checkTrack(const Expected<Track> &track, double tolDeg)
{
    QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
    QCOMPARE(track->fixes.size(), std::size(kPoints));
    for (size_t i = 0; i < std::size(kPoints); ++i) {
        const GeoFix &f = track->fixes[i];
        QCOMPARE(f.t, expectedNs(kPoints[i]));
        QVERIFY2(std::fabs(f.lat - kPoints[i].lat) <= tolDeg, qPrintable(QString::number(f.lat, 'f', 10)));
        QVERIFY2(std::fabs(f.lon - kPoints[i].lon) <= tolDeg, qPrintable(QString::number(f.lon, 'f', 10)));
        QCOMPARE(f.alt, kPoints[i].alt);
    }
}

} // namespace

class TestGdalReader : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        CPLPushErrorHandler(CPLQuietErrorHandler);
    }

    void geojsonStringTimes()
    {
        const QString path = m_dir.filePath(QStringLiteral("track.geojson"));
        writePoints(path, "GeoJSON", 4326, TimeKind::String, "time");
        ReadReport report;
        auto track = readTrack(path, InputRole::Truth, {}, &report);
        checkTrack(track, 1e-9);
        QCOMPARE(report.preset, QStringLiteral("ogr"));
    }

    void geopackageDateTimeWithMilliseconds()
    {
        const QString path = m_dir.filePath(QStringLiteral("track.gpkg"));
        writePoints(path, "GPKG", 4326, TimeKind::DateTime, "recorded"); // found by its DateTime type
        ReadReport report;
        checkTrack(readTrack(path, InputRole::Truth, {}, &report), 1e-9);
        QCOMPARE(report.timeFormat, QStringLiteral("ogr datetime"));
    }

    // An OGR DateTime in local time that falls in a daylight-saving gap of the configured zone is a
    // row problem, as in the CSV and KML readers (it used to be shifted by the offset from before the
    // change, silently); the times around the gap keep their exact UTC values.
    void dateTimeInADaylightSavingGapIsARowProblem()
    {
        const QString path = m_dir.filePath(QStringLiteral("dst.gpkg"));
        GDALAllRegister();
        GDALDatasetH ds = GDALCreate(
            GDALGetDriverByName("GPKG"), path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr);
        QVERIFY(ds);
        OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
        OSRImportFromEPSG(wgs84, 4326);
        OGRLayerH layer = GDALDatasetCreateLayer(ds, "points", wgs84, wkbPoint, nullptr);
        OGRFieldDefnH timeDefn = OGR_Fld_Create("recorded", OFTDateTime);
        OGR_L_CreateField(layer, timeDefn, TRUE);
        OGR_Fld_Destroy(timeDefn);
        // Berlin, 2021-03-28: the clocks go from 02:00 to 03:00 CET → CEST.
        const int hms[][3] = { { 1, 59, 30 }, { 2, 30, 0 }, { 3, 0, 30 }, { 3, 1, 30 } };
        for (int i = 0; i < 4; ++i) {
            OGRFeatureH f = OGR_F_Create(OGR_L_GetLayerDefn(layer));
            OGR_F_SetFieldDateTimeEx(f, 0, 2021, 3, 28, hms[i][0], hms[i][1], float(hms[i][2]), 1); // local
            OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint);
            OGR_G_SetPoint_2D(g, 0, 13.4 + 1e-4 * i, 52.5);
            OGR_F_SetGeometryDirectly(f, g);
            QCOMPARE(OGR_L_CreateFeature(layer, f), OGRERR_NONE);
            OGR_F_Destroy(f);
        }
        OSRRelease(wgs84);
        GDALClose(ds);

        ReadOptions options;
        options.timezone = QStringLiteral("Europe/Berlin");
        options.maxBadRowFraction = 0.5;
        ReadReport report;
        const auto track = readTrack(path, InputRole::Truth, options, &report);
        QVERIFY2(track, qPrintable(track ? QString() : track.error().toString()));
        QCOMPARE(track->fixes.size(), size_t(3));
        QCOMPARE(report.skippedByReason.value(QStringLiteral("local time in a daylight-saving gap")), 1);
        QVERIFY2(report.messages.value(0).contains(QLatin1String("feature 2")),
            qPrintable(report.messages.value(0)));
        QVERIFY(report.messages.value(0).contains(QLatin1String("Europe/Berlin")));
        const TimeNs cet = TimeNs(1616893170) * kNsPerSecond; // 2021-03-28T00:59:30Z = 01:59:30 CET
        QCOMPARE(track->fixes[0].t, cet);
        QCOMPARE(track->fixes[1].t, cet + 60 * kNsPerSecond); // 03:00:30 CEST = 01:00:30Z
    }

    void geopackageInUtmIsReprojected()
    {
        const QString path = m_dir.filePath(QStringLiteral("utm.gpkg"));
        writePoints(path, "GPKG", 32610, TimeKind::DateTime, "timestamp");
        checkTrack(readTrack(path, InputRole::Truth), 1e-8); // ~1 mm
    }

    void shapefileStringTimestamp()
    {
        const QString path = m_dir.filePath(QStringLiteral("track.shp"));
        writePoints(path, "ESRI Shapefile", 4326, TimeKind::String, "timestamp");
        checkTrack(readTrack(path, InputRole::Truth), 1e-9);
    }

    void explicitTimeField()
    {
        // A Shapefile has no DateTime type: a string field with another name is not guessed.
        const QString path = m_dir.filePath(QStringLiteral("when.shp"));
        writePoints(path, "ESRI Shapefile", 4326, TimeKind::String, "when");
        auto missing = readTrack(path, InputRole::Truth);
        QVERIFY(!missing);
        QVERIFY2(missing.error().message.contains(QLatin1String("no time field")),
            qPrintable(missing.error().message));
        QVERIFY(missing.error().message.contains(QLatin1String("when, alt")));
        ReadOptions options;
        options.columns.insert(QStringLiteral("time"), QStringLiteral("when"));
        checkTrack(readTrack(path, InputRole::Truth, options), 1e-9);
    }

    void gpxTrackPoints()
    {
        const QString path = m_dir.filePath(QStringLiteral("track.gpx"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QByteArray gpx = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
                         "xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n";
        for (const Point &p : kPoints)
            gpx += QStringLiteral(
                "<trkpt lat=\"%1\" lon=\"%2\"><ele>%3</ele><time>2021-09-06T02:47:%4.%5Z</time></trkpt>\n")
                       .arg(p.lat, 0, 'f', 7)
                       .arg(p.lon, 0, 'f', 7)
                       .arg(p.alt)
                       .arg(p.second, 2, 10, QLatin1Char('0'))
                       .arg(p.millisecond, 3, 10, QLatin1Char('0'))
                       .toUtf8();
        gpx += "</trkseg></trk></gpx>\n";
        f.write(gpx);
        f.close();
        ReadReport report;
        checkTrack(readTrack(path, InputRole::Truth, {}, &report), 1e-9);
        QCOMPARE(report.preset, QStringLiteral("gpx"));
    }

    void sensorsAsNamedPoints()
    {
        const QString path = m_dir.filePath(QStringLiteral("sensors.geojson"));
        writePoints(path, "GeoJSON", 4326, TimeKind::String, "time", true);
        auto sensors = readSensors(path);
        QVERIFY2(sensors, qPrintable(sensors ? QString() : sensors.error().toString()));
        QCOMPARE(sensors->size(), size_t(3));
        QCOMPARE(sensors->at(1).name, QStringLiteral("B"));
        QCOMPARE(sensors->at(1).lat, kPoints[1].lat);
        QCOMPARE(sensors->at(2).alt, kPoints[2].alt);
    }

    void lineLayerIsRejected()
    {
        const QString path = m_dir.filePath(QStringLiteral("line.geojson"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":"
                "{\"time\":\"2021-09-06T02:47:58Z\"},\"geometry\":{\"type\":\"LineString\",\"coordinates\":"
                "[[-122.6,47.5],[-122.7,47.6]]}}]}");
        f.close();
        auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        QVERIFY2(track.error().toString().contains(QLatin1String("not a point (LINESTRING)")),
            qPrintable(track.error().toString()));
    }

    // A GeoPackage stores its own feature count; a forged one (2^62) made the reader reserve that
    // many fixes: std::length_error / bad_alloc, a SIGABRT in Release.
    void forgedFeatureCountIsNotTrusted()
    {
        const QString path = m_dir.filePath(QStringLiteral("forged.gpkg"));
        writePoints(path, "GPKG", 4326, TimeKind::DateTime, "recorded");
        GDALDatasetH ds = GDALOpenEx(
            path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, nullptr, nullptr, nullptr);
        QVERIFY(ds);
        GDALDatasetExecuteSQL(
            ds, "UPDATE gpkg_ogr_contents SET feature_count = 4611686018427387904", nullptr, nullptr);
        GDALClose(ds);
        ds = GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
        QVERIFY(ds);
        const GIntBig claimed = OGR_L_GetFeatureCount(GDALDatasetGetLayer(ds, 0), FALSE);
        GDALClose(ds);
        if (claimed != (GIntBig(1) << 62))
            QSKIP("this GDAL does not report the stored feature_count");
        checkTrack(readTrack(path, InputRole::Truth), 1e-9);
    }

    void garbageIsAnErrorWithGdalsMessage()
    {
        const QString path = m_dir.filePath(QStringLiteral("garbage.gpkg"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a geopackage");
        f.close();
        auto track = readTrack(path, InputRole::Truth);
        QVERIFY(!track);
        QVERIFY2(
            track.error().toString().startsWith(path + QStringLiteral(": cannot open as GPKG vector data")),
            qPrintable(track.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TestGdalReader)
#include "tst_gdalreader.moc"
