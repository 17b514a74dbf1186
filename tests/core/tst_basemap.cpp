// The basemap raster in the local frame: a GeoTIFF in UTM and one in WGS84 land where independent
// transformations (OSR, then the frame) put them, pixel for pixel within the output pixel size; bad
// rasters give errors naming the file.

#include "geo/basemap.h"
#include "geo/localframe.h"

#include "geotiff.h"
#include "specialfiles.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace skytrace;
using skytrace::test::TestRaster;

namespace {

constexpr double kOriginLat = 35.770, kOriginLon = -78.657;

LocalFrame enuFrame()
{
    Expected<LocalFrame> frame = LocalFrame::create(FrameSpec {}, kOriginLat, kOriginLon);
    if (!frame)
        qFatal("%s", qPrintable(frame.error().toString()));
    return std::move(*frame);
}

// Raster CRS coordinates → frame, through OSR (independent of loadBasemap's affine fit).
Eigen::Vector2d crsToFrame(const QString &crs, double x, double y, const LocalFrame &frame)
{
    OGRSpatialReferenceH src = OSRNewSpatialReference(nullptr);
    OGRSpatialReferenceH dst = OSRNewSpatialReference(nullptr);
    OSRSetFromUserInput(src, crs.toUtf8().constData());
    OSRSetFromUserInput(dst, "EPSG:4326");
    OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(dst, OAMS_TRADITIONAL_GIS_ORDER);
    OGRCoordinateTransformationH t = OCTNewCoordinateTransformation(src, dst);
    OCTTransform(t, 1, &x, &y, nullptr);
    OCTDestroyCoordinateTransformation(t);
    OSRDestroySpatialReference(src);
    OSRDestroySpatialReference(dst);
    return frame.toLocal(y, x);
}

// 0xAARRGGBB channels (core has no QtGui).
int qRed(std::uint32_t px) { return int((px >> 16) & 0xff); }
int qGreen(std::uint32_t px) { return int((px >> 8) & 0xff); }
int qAlpha(std::uint32_t px) { return int(px >> 24); }

// The basemap pixel under a frame position.
std::uint32_t pixelAt(const Basemap &map, const Eigen::Vector2d &p)
{
    const int c = int((p.x() - map.xMin) / (map.xMax - map.xMin) * map.width);
    const int r = int((map.yMax - p.y()) / (map.yMax - map.yMin) * map.height);
    if (c < 0 || r < 0 || c >= map.width || r >= map.height)
        return 0;
    return map.pixel(c, r);
}

void checkRaster(const TestRaster &t, double pixelM)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("map.tif"));
    QVERIFY(skytrace::test::writeGeoTiff(path, t));
    const LocalFrame frame = enuFrame();
    Expected<Basemap> map = loadBasemap(path, frame);
    QVERIFY2(map, map ? "" : qPrintable(map.error().toString()));
    QVERIFY2(map->maxResidualM < 0.05, qPrintable(QString::number(map->maxResidualM)));
    const auto at = [&](double c, double r) {
        const auto &g = t.geoTransform;
        return crsToFrame(t.crs, g[0] + c * g[1] + r * g[2], g[3] + c * g[4] + r * g[5], frame);
    };
    // The extent covers the raster's corners.
    for (const auto &corner : { at(0, 0), at(t.width, 0), at(0, t.height), at(t.width, t.height) }) {
        QVERIFY(corner.x() >= map->xMin - 0.01 && corner.x() <= map->xMax + 0.01);
        QVERIFY(corner.y() >= map->yMin - 0.01 && corner.y() <= map->yMax + 0.01);
    }
    // Output pixels are about the source's size.
    QVERIFY(std::abs((map->xMax - map->xMin) / map->width - pixelM) < 0.1 * pixelM);
    // The red block's centre is red; two pixels outside it, grey; outside the raster, transparent.
    const std::uint32_t red = pixelAt(*map, at(0.5 * (t.c0 + t.c1), 0.5 * (t.r0 + t.r1)));
    QCOMPARE(qRed(red), 255);
    QCOMPARE(qGreen(red), 0);
    QCOMPARE(qAlpha(red), 255);
    const std::uint32_t grey = pixelAt(*map, at(t.c0 - 2.5, 0.5 * (t.r0 + t.r1)));
    QCOMPARE(qRed(grey), 100);
    QCOMPARE(qGreen(grey), 100);
    // The block's edges are where the raster puts them, within an output pixel: red inside, not outside.
    const Eigen::Vector2d inside = at(t.c0 + 0.75, t.r0 + 0.75);
    const Eigen::Vector2d outside = at(t.c0 - 0.75, t.r0 + 0.75);
    QVERIFY(qRed(pixelAt(*map, inside)) > 200 && qGreen(pixelAt(*map, inside)) < 60);
    QVERIFY(qGreen(pixelAt(*map, outside)) > 60);
}

} // namespace

class TestBasemap : public QObject
{
    Q_OBJECT

private slots:
    void utmRaster()
    {
        // 2 m pixels in UTM 17N around the frame origin (≈ 714,000 E, 3,960,000 N).
        const Eigen::Vector2d originUtm = [] {
            OGRSpatialReferenceH src = OSRNewSpatialReference(nullptr);
            OGRSpatialReferenceH dst = OSRNewSpatialReference(nullptr);
            OSRSetFromUserInput(src, "EPSG:4326");
            OSRSetFromUserInput(dst, "EPSG:32617");
            OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
            OSRSetAxisMappingStrategy(dst, OAMS_TRADITIONAL_GIS_ORDER);
            OGRCoordinateTransformationH t = OCTNewCoordinateTransformation(src, dst);
            double x = kOriginLon, y = kOriginLat;
            OCTTransform(t, 1, &x, &y, nullptr);
            OCTDestroyCoordinateTransformation(t);
            OSRDestroySpatialReference(src);
            OSRDestroySpatialReference(dst);
            return Eigen::Vector2d(x, y);
        }();
        TestRaster t;
        t.crs = QStringLiteral("EPSG:32617");
        t.geoTransform = { originUtm.x() - 200.0, 2.0, 0.0, originUtm.y() + 100.0, 0.0, -2.0 };
        checkRaster(t, 2.0);
    }

    void geographicRaster()
    {
        // 1e-5° pixels (≈ 1.1 m north, 0.9 m east) in WGS84 lon/lat.
        TestRaster t;
        t.crs = QStringLiteral("EPSG:4326");
        t.geoTransform = { kOriginLon - 0.001, 1e-5, 0.0, kOriginLat + 0.0005, 0.0, -1e-5 };
        // The output pixel is square, of the source's area: sqrt(0.90 × 1.11) m.
        const double pixelM = std::sqrt(
            1e-5 * M_PI / 180 * 6378137 * std::cos(kOriginLat * M_PI / 180) * 1e-5 * M_PI / 180 * 6356000);
        checkRaster(t, pixelM);
    }

    void sixteenBitRasterIsStretched()
    {
        // UInt16 samples 0 … 51,000: stretched to 0 … 255, so red stays 255 and grey 100.
        TestRaster t;
        t.sixteenBit = true;
        t.crs = QStringLiteral("EPSG:4326");
        t.geoTransform = { kOriginLon - 0.001, 1e-5, 0.0, kOriginLat + 0.0005, 0.0, -1e-5 };
        checkRaster(t, 1.0);
    }

    void errorsNameTheFile()
    {
        QTemporaryDir dir;
        const LocalFrame frame = enuFrame();
        TestRaster t;
        t.georeferenced = false;
        const QString plain = dir.filePath(QStringLiteral("plain.tif"));
        QVERIFY(skytrace::test::writeGeoTiff(plain, t));
        Expected<Basemap> a = loadBasemap(plain, frame);
        QVERIFY(!a);
        QVERIFY2(
            a.error().toString().contains(QStringLiteral("plain.tif")), qPrintable(a.error().toString()));
        QVERIFY(a.error().toString().contains(QStringLiteral("georeferencing")));

        const QString text = dir.filePath(QStringLiteral("notes.tif"));
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a raster\n");
        f.close();
        Expected<Basemap> b = loadBasemap(text, frame);
        QVERIFY(!b);
        QVERIFY(b.error().toString().contains(QStringLiteral("notes.tif")));

        TestRaster two;
        two.bands = 2;
        two.crs = QStringLiteral("EPSG:4326");
        two.geoTransform = { kOriginLon, 1e-5, 0.0, kOriginLat, 0.0, -1e-5 };
        const QString twoBands = dir.filePath(QStringLiteral("two.tif"));
        QVERIFY(skytrace::test::writeGeoTiff(twoBands, two));
        Expected<Basemap> c = loadBasemap(twoBands, frame);
        QVERIFY(!c);
        QVERIFY(c.error().toString().contains(QStringLiteral("bands")));

        // A FIFO blocked GDAL's open forever.
        const QString fifo = dir.filePath(QStringLiteral("pipe.tif"));
        QVERIFY(skytrace::test::makeFifo(fifo));
        Expected<Basemap> e = makeError(QStringLiteral("not run"));
        QVERIFY2(skytrace::test::finishesWithin([&] { e = loadBasemap(fifo, frame); }, 10, fifo),
            "loadBasemap blocked on a FIFO");
        QVERIFY(!e);
        QCOMPARE(e.error().toString(),
            fifo + QStringLiteral(": is not a regular file (a device, pipe or socket)"));

        Expected<Basemap> d = loadBasemap(dir.filePath(QStringLiteral("missing.tif")), frame);
        QVERIFY(!d);
        QVERIFY(d.error().toString().contains(QStringLiteral("missing.tif")));
    }
};

QTEST_GUILESS_MAIN(TestBasemap)
#include "tst_basemap.moc"
