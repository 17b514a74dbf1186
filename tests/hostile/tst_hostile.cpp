// Hostile input against the real `skytrace --headless` binary (issue #14): every case is generated
// here at test time (no large files in the repository). Each asserts the exit code and the stderr
// contract of DESIGN §9 for bad input: exactly one line, at most ~300 characters, no control
// characters, naming the right file and key; no output folder left behind; no hang (a FIFO or a
// device must be refused, never read).

#include "geotiff.h"
#include "hostilerun.h"
#include "smalltmpfs.h"
#include "specialfiles.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <sys/stat.h>

namespace {

using namespace skytrace::test;
using skytrace::test::SmallTmpfs;

// A GeoPackage point track (the test flight at 1 Hz) whose stored feature_count is forged to 2^62.
bool writeForgedGeoPackage(const QString &path)
{
    GDALAllRegister();
    GDALDriverH driver = GDALGetDriverByName("GPKG");
    if (!driver)
        return false;
    GDALDatasetH ds = GDALCreate(driver, path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr);
    if (!ds)
        return false;
    OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(wgs84, 4326);
    OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER);
    OGRLayerH layer = GDALDatasetCreateLayer(ds, "track", wgs84, wkbPoint, nullptr);
    OGRFieldDefnH timeDefn = OGR_Fld_Create("time", OFTString);
    OGR_L_CreateField(layer, timeDefn, TRUE);
    OGR_Fld_Destroy(timeDefn);
    for (int i = 0; i <= 60; ++i) {
        OGRFeatureH f = OGR_F_Create(OGR_L_GetLayerDefn(layer));
        OGR_F_SetFieldString(
            f, 0, QStringLiteral("2024-05-14T14:00:%1Z").arg(i, 2, 10, QLatin1Char('0')).toUtf8());
        OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint);
        OGR_G_SetPoint_2D(g, 0, -78.66 + i * 10.0 / 90000.0, 35.77);
        OGR_F_SetGeometryDirectly(f, g);
        const OGRErr created = OGR_L_CreateFeature(layer, f);
        OGR_F_Destroy(f);
        if (created != OGRERR_NONE)
            return false;
    }
    OSRRelease(wgs84);
    GDALClose(ds);
    ds = GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_UPDATE, nullptr, nullptr, nullptr);
    if (!ds)
        return false;
    GDALDatasetExecuteSQL(
        ds, "UPDATE gpkg_ogr_contents SET feature_count = 4611686018427387904", nullptr, nullptr);
    GDALClose(ds);
    return true;
}

// A good 3-band GeoTIFF in WGS84 under the test flight (Raleigh), 200 x 100 pixels.
skytrace::test::TestRaster flightRaster()
{
    skytrace::test::TestRaster t;
    t.geoTransform = { -78.665, 0.00005, 0, 35.7725, 0, -0.00005 };
    t.crs = QStringLiteral("EPSG:4326");
    return t;
}

// A GeoTIFF whose header declares side x side pixels and holds none of them (sparse, a few hundred
// bytes): a basemap that would take hours to decode.
bool writeHugeDeclaredGeoTiff(const QString &path, int side)
{
    GDALAllRegister();
    GDALDriverH driver = GDALGetDriverByName("GTiff");
    const char *options[] = { "SPARSE_OK=TRUE", "TILED=YES", "COMPRESS=DEFLATE", "BIGTIFF=YES", nullptr };
    GDALDatasetH ds = driver
        ? GDALCreate(driver, path.toUtf8().constData(), side, side, 3, GDT_Byte, const_cast<char **>(options))
        : nullptr;
    if (!ds)
        return false;
    double gt[6] = { -78.665, 0.01 / side, 0, 35.7725, 0, -0.005 / side };
    GDALSetGeoTransform(ds, gt);
    OGRSpatialReferenceH srs = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(srs, 4326);
    char *wkt = nullptr;
    OSRExportToWkt(srs, &wkt);
    GDALSetProjection(ds, wkt);
    CPLFree(wkt);
    OSRRelease(srs);
    GDALClose(ds);
    return QFileInfo(path).size() < 1 << 20;
}

// A zip archive holding `member` with the bytes of `source`, written through GDAL's /vsizip/.
bool zipFile(const QString &zip, const QString &member, const QString &source)
{
    QFile in(source);
    if (!in.open(QIODevice::ReadOnly))
        return false;
    const QByteArray data = in.readAll();
    VSILFILE *f = VSIFOpenL(QStringLiteral("/vsizip/%1/%2").arg(zip, member).toUtf8().constData(), "wb");
    if (!f)
        return false;
    const bool ok = VSIFWriteL(data.constData(), 1, size_t(data.size()), f) == size_t(data.size());
    return VSIFCloseL(f) == 0 && ok;
}

} // namespace

class TestHostile : public QObject
{
    Q_OBJECT
    CaseFolders m_root;

    // A fresh folder with a good truth and estimates file.
    QString caseDir() { return m_root.next(); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_root.isValid());
        QVERIFY2(QFile::exists(kBinary), qPrintable(kBinary));
    }

    void badInput_data()
    {
        QTest::addColumn<QString>("project"); // path given to --project
        QTest::addColumn<QString>("file"); // the line must name it
        QTest::addColumn<QString>("problem"); // and say this

        // Regular files only: a FIFO blocked forever, /dev/zero grew to gigabytes.
        {
            const QString d = caseDir();
            QVERIFY(skytrace::test::makeFifo(d + QStringLiteral("/fifo.csv")));
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("fifo.csv")));
            QTest::newRow("fifo as truth") << d + QStringLiteral("/p.skytrace.json") << "fifo.csv"
                                           << "not a regular file";
        }
        {
            const QString d = caseDir();
            QVERIFY(skytrace::test::makeFifo(d + QStringLiteral("/p.skytrace.json")));
            QTest::newRow("fifo as project") << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                                             << "not a regular file";
        }
        QTest::newRow("/dev/zero as project") << "/dev/zero"
                                              << "/dev/zero"
                                              << "not a regular file";
        {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("/dev/zero")));
            QTest::newRow("/dev/zero as truth") << d + QStringLiteral("/p.skytrace.json") << "/dev/zero"
                                                << "not a regular file";
        }
        {
            const QString d = caseDir();
            QVERIFY(skytrace::test::makeFifo(d + QStringLiteral("/map.tif")));
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(
                    QStringLiteral("gps.csv"), QStringLiteral(R"(, "basemap": {"path": "map.tif"})")));
            QTest::newRow("fifo as basemap") << d + QStringLiteral("/p.skytrace.json") << "map.tif"
                                             << "basemap: is not a regular file";
        }
        {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/map.tif"), "not a raster\n");
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(
                    QStringLiteral("gps.csv"), QStringLiteral(R"(, "basemap": {"path": "map.tif"})")));
            QTest::newRow("corrupt basemap") << d + QStringLiteral("/p.skytrace.json") << "map.tif"
                                             << "basemap: ";
        }

        // The basemap goes to GDAL only as a regular local GeoTIFF, PNG or JPEG of bounded size.
        const auto withBasemap = [this](const QString &basemapPath) {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(QStringLiteral("gps.csv"),
                    QStringLiteral(R"(, "basemap": {"path": "%1"})").arg(basemapPath)));
            return d;
        };
        {
            // Before: the first bytes of /etc/passwd were drawn into trajectory.png as raw pixels.
            const QString d = withBasemap(QStringLiteral("passwd.vrt"));
            writeFile(d + QStringLiteral("/passwd.vrt"), R"(<VRTDataset rasterXSize="16" rasterYSize="16">
  <SRS>EPSG:4326</SRS>
  <GeoTransform>-78.665, 0.001, 0, 35.7725, 0, -0.0005</GeoTransform>
  <VRTRasterBand dataType="Byte" band="1" subClass="VRTRawRasterBand">
    <SourceFilename relativeToVRT="0">/etc/passwd</SourceFilename>
    <ImageOffset>0</ImageOffset><PixelOffset>1</PixelOffset><LineOffset>16</LineOffset>
  </VRTRasterBand>
</VRTDataset>
)");
            QTest::newRow("VRT over /etc/passwd as basemap")
                << d + QStringLiteral("/p.skytrace.json") << "passwd.vrt"
                << "basemap: VRT rasters are not accepted";
        }
        {
            // Before: GDAL made an HTTP request (here to the discard port on loopback).
            const QString d = withBasemap(QStringLiteral("/vsicurl/http://127.0.0.1:9/map.tif"));
            QTest::newRow("/vsicurl/ basemap") << d + QStringLiteral("/p.skytrace.json") << "/vsicurl/"
                                               << "basemap: GDAL virtual file systems";
        }
        {
            // Before: a good GeoTIFF inside a zip archive was read and drawn.
            const QString d = caseDir();
            QVERIFY(skytrace::test::writeGeoTiff(d + QStringLiteral("/inner.tif"), flightRaster()));
            QVERIFY(zipFile(d + QStringLiteral("/maps.zip"), QStringLiteral("map.tif"),
                d + QStringLiteral("/inner.tif")));
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(QStringLiteral("gps.csv"),
                    QStringLiteral(R"(, "basemap": {"path": "/vsizip/%1/maps.zip/map.tif"})").arg(d)));
            QTest::newRow("/vsizip/ basemap") << d + QStringLiteral("/p.skytrace.json") << "/vsizip/"
                                              << "basemap: GDAL virtual file systems";
        }
        {
            const QString d = withBasemap(QStringLiteral("maps"));
            QDir().mkpath(d + QStringLiteral("/maps"));
            QTest::newRow("directory as basemap") << d + QStringLiteral("/p.skytrace.json") << "maps"
                                                  << "basemap: is a directory";
        }
        {
            const QString d = withBasemap(QStringLiteral("map.tif"));
            skytrace::test::TestRaster t = flightRaster();
            t.width = 400;
            t.height = 300;
            QVERIFY(skytrace::test::writeGeoTiff(d + QStringLiteral("/map.tif"), t));
            QFile f(d + QStringLiteral("/map.tif"));
            QVERIFY(f.open(QIODevice::ReadWrite) && f.resize(f.size() / 2));
            QTest::newRow("truncated GeoTIFF basemap") << d + QStringLiteral("/p.skytrace.json") << "map.tif"
                                                       << "basemap: ";
        }
        {
            // Before: decoded for hours (2^32 pixels, reduced on read but every tile visited).
            const QString d = withBasemap(QStringLiteral("huge.tif"));
            QVERIFY(writeHugeDeclaredGeoTiff(d + QStringLiteral("/huge.tif"), 65536));
            QTest::newRow("basemap declaring 65536 x 65536 pixels")
                << d + QStringLiteral("/p.skytrace.json") << "huge.tif"
                << "basemap: the raster declares 65536 x 65536 pixels";
        }

        // Times beyond int64 nanoseconds: a row problem; when most rows have one, a file error.
        {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/gps.csv"), truthCsv(400, "1000-01-01T00:00:00Z"));
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
            QTest::newRow("year 1000 in most rows") << d + QStringLiteral("/p.skytrace.json") << "gps.csv:"
                                                    << "time out of range";
        }

        // Every truth row at one instant: one sample was kept and the run exited 0.
        {
            const QString d = caseDir();
            QByteArray csv = "time,lat,lon,alt\n";
            for (int i = 0; i <= 600; ++i)
                csv += "2024-05-14T14:00:00Z,35.77," + QByteArray::number(-78.66 + i * 1e-5, 'f', 9)
                    + ",100\n";
            writeFile(d + QStringLiteral("/gps.csv"), csv);
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
            QTest::newRow("all-identical truth timestamps")
                << d + QStringLiteral("/p.skytrace.json") << "gps.csv:2"
                << "all 601 rows have the same time";
        }

        // Settings out of range: a project error naming the key.
        const struct
        {
            const char *name;
            const char *json;
            const char *key;
        } settings[] = {
            { "offset_s 9e9", R"(, "alignment": {"offset_s": 9e9})", "alignment.offset_s" },
            { "tolerance_s 1e300", R"(, "alignment": {"mode": "nearest", "tolerance_s": 1e300})",
                "alignment.tolerance_s" },
            { "max_gap_s 1e11", R"(, "alignment": {"max_gap_s": 1e11})", "alignment.max_gap_s" },
            { "sigma_a 0", R"(, "filter": {"init": {"sigma_a": 0}})", "filter.init.sigma_a" },
            { "sigma_v 1e308", R"(, "filter": {"init": {"sigma_v": 1e308}})", "filter.init.sigma_v" },
            { "q 1e308",
                R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 59, "q": {"x": 1e308, "y": 1}}])",
                "q values" },
            { "r 1e308",
                R"(, "segments": [{"name": "S1", "start_s": 0, "end_s": 59, "r": {"x": 1e308, "y": 1}}])",
                "r values" },
            { "max_consecutive 1e300",
                R"(, "filter": {"gating": {"enabled": true, "max_consecutive": 1e300}})",
                "filter.gating.max_consecutive" },
            { "utm zone 1e20", R"(, "frame": {"type": "utm", "zone": 1e20})", "frame.zone" },
        };
        for (const auto &s : settings) {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(QStringLiteral("gps.csv"), QString::fromUtf8(s.json)));
            QTest::newRow(s.name) << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                                  << QString::fromUtf8(s.key);
        }
        {
            const QString d = caseDir();
            QByteArray json = projectJson(QStringLiteral("gps.csv"));
            json.replace("\"skytrace\": 1", "\"skytrace\": 1e10");
            writeFile(d + QStringLiteral("/p.skytrace.json"), json);
            QTest::newRow("version 1e10") << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                                          << "version 10000000000 is newer";
        }

        // The stderr contract: content with newlines, huge values, NULs.
        {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/gps.csv"), "\"ti\nme\",lat,lon\n\"12:00\n13:00\",35.77,-78.66\n");
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
            QTest::newRow("quoted newline in header") << d + QStringLiteral("/p.skytrace.json") << "gps.csv:1"
                                                      << "time";
        }
        {
            const QString d = caseDir();
            QByteArray header = "time";
            for (int i = 0; i < 200000; ++i)
                header += ",c" + QByteArray::number(i);
            writeFile(d + QStringLiteral("/gps.csv"), header + "\n1,2,3\n");
            writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
            QTest::newRow("1.5 MB header without lat")
                << d + QStringLiteral("/p.skytrace.json") << "gps.csv:1"
                << "no latitude column";
        }
        {
            const QString d = caseDir();
            const QString name = QString(1 << 20, QLatin1Char('n')) + QStringLiteral("\nsecond line");
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(QStringLiteral("gps.csv"),
                    QStringLiteral(R"(, "segments": [{"name": "%1", "start_s": 5, "end_s": 1}])")
                        .arg(QString(name).replace(QLatin1Char('\n'), QStringLiteral("\\n")))));
            QTest::newRow("1 MB segment name") << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                                               << "segments[0]";
        }
        {
            const QString d = caseDir();
            writeFile(d + QStringLiteral("/p.skytrace.json"),
                projectJson(QStringLiteral(R"({"path": "gps.csv", "timezone": "Europe/Berlin\nINJECTED"})")));
            QTest::newRow("newline in a time zone")
                << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                << "\"truth.timezone\": unknown time zone";
        }
        {
            const QString d = caseDir();
            writeFile(
                d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral(R"(gps\u0000\n.csv)")));
            QTest::newRow("NUL and newline in a path")
                << d + QStringLiteral("/p.skytrace.json") << "p.skytrace.json"
                << "\"truth.path\" contains a NUL character";
        }
    }

    void badInput()
    {
        QFETCH(QString, project);
        QFETCH(QString, file);
        QFETCH(QString, problem);
        const QString out = m_root.filePath(QStringLiteral("out-%1").arg(
            QString::fromUtf8(QTest::currentDataTag()).replace(QLatin1Char('/'), QLatin1Char('_'))));
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"), project,
                                      QStringLiteral("--out"), out },
            30000);
        QVERIFY2(r.exitCode != -1, "hung (killed after 30 s)");
        QVERIFY2(
            r.exitCode == 2, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err.left(600))));
        checkOneLine(r, file, problem);
        QVERIFY2(!QFileInfo::exists(out), "an output folder was left behind");
        QVERIFY2(r.ms < 20000, qPrintable(QStringLiteral("%1 ms").arg(r.ms)));
    }

    // Legal but suspicious input: the run succeeds and says, in one line per file, what it left out.
    void skippedRowsAreWarnedAbout()
    {
        const QString d = caseDir();
        writeFile(
            d + QStringLiteral("/gps.csv"), truthCsv(3, "2600-01-01T00:00:00Z")); // wrapped to 2015 before
        writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        const QString out = d + QStringLiteral("/out");
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out, QStringLiteral("--formats"),
            QStringLiteral("svg") });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("warning: ") + d
                     + QStringLiteral("/gps.csv: 3 of 601 rows skipped (time out of range: 3); the first: ")),
            qPrintable(r.err));
        QVERIFY(QFile::exists(out + QStringLiteral("/report.json")));
    }

    // The control for the basemap cases above: a good local GeoTIFF is read and the run succeeds.
    void goodBasemapIsAccepted()
    {
        const QString d = caseDir();
        QVERIFY(skytrace::test::writeGeoTiff(d + QStringLiteral("/map.tif"), flightRaster()));
        writeFile(d + QStringLiteral("/p.skytrace.json"),
            projectJson(QStringLiteral("gps.csv"), QStringLiteral(R"(, "basemap": {"path": "map.tif"})")));
        const QString out = d + QStringLiteral("/out");
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out, QStringLiteral("--formats"),
            QStringLiteral("png") });
        QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err)));
        QVERIFY(QFile::exists(out + QStringLiteral("/report.json")));
    }

    // A forged stored feature count made the reader reserve 2^62 fixes: SIGABRT.
    void forgedGeoPackageFeatureCount()
    {
        const QString d = caseDir();
        QVERIFY(writeForgedGeoPackage(d + QStringLiteral("/gps.gpkg")));
        writeFile(d + QStringLiteral("/p.skytrace.json"),
            projectJson(QStringLiteral("gps.gpkg"), QStringLiteral(R"(, "alignment": {"max_gap_s": 2})")));
        const QString out = d + QStringLiteral("/out");
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out, QStringLiteral("--formats"),
            QStringLiteral("svg") });
        QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err)));
    }

    // Outputs are staged beside a new --out and renamed in at the end: a run that cannot finish
    // leaves neither a partial --out nor its staging folder.
    void noPartialOutputFolder()
    {
        const SmallTmpfs mountPoint("size=128k");
        if (!mountPoint.mounted())
            QSKIP("cannot mount a tmpfs here (needs root)");
        const QString d = caseDir();
        writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        const QString out = mountPoint.path() + QStringLiteral("/new/out");
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out, QStringLiteral("--formats"),
            QStringLiteral("png,pdf,svg") });
        QCOMPARE(r.exitCode, 3);
        checkOneLine(r, out + QLatin1Char('/'), QString::fromLocal8Bit(strerror(ENOSPC)));
        QVERIFY2(!QFileInfo::exists(out), "a partial output folder was left");
        QCOMPARE(QDir(mountPoint.path() + QStringLiteral("/new"))
                     .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
            QStringList());

        // With room, the same run creates --out complete, with the permissions of a new folder.
        const QString roomy = m_root.filePath(QStringLiteral("roomy/out"));
        const QStringList args { QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), roomy,
            QStringLiteral("--formats"), QStringLiteral("svg") };
        const Run ok = runSkytrace(args);
        QVERIFY2(ok.exitCode == 0, qPrintable(ok.err));
        QVERIFY(QFile::exists(roomy + QStringLiteral("/report.json")));
        QVERIFY(QFile::exists(roomy + QStringLiteral("/tracks.gpx")));
        const auto entries = [](const QString &folder) {
            return QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
        };
        QCOMPARE(entries(m_root.filePath(QStringLiteral("roomy"))), QStringList { QStringLiteral("out") });
        QVERIFY(QFileInfo(roomy).permissions() & QFile::ExeOther);
        // A second run over it replaces the files and leaves no staging folder inside.
        const QStringList first = entries(roomy);
        const Run again = runSkytrace(args);
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QCOMPARE(entries(roomy), first);
    }

    // kill -9 at 50 moments spread over a run into an existing --out (the folder of an earlier run
    // with other settings and formats, plus a file and a folder of the user's): afterwards every file
    // in --out is complete, the earlier run's or the new run's, and the user's file and folder are
    // there (issue #14 item 7). --out holds exactly one run's outputs except after a kill inside the
    // final loop of renames (microseconds of a run: DESIGN §9, issue #29 traded the folder swap's
    // all-or-nothing set for never touching what is not ours); such a mix is counted and the next run
    // leaves exactly its own outputs.
    void killedRunNeverMixesOutputs()
    {
        const QString d = caseDir();
        writeFile(d + QStringLiteral("/old.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        writeFile(d + QStringLiteral("/new.skytrace.json"),
            projectJson(QStringLiteral("gps.csv"), QStringLiteral(R"(, "alignment": {"offset_s": 0.2})")));
        const auto args = [&](const QString &project, const QString &out, const QString &formats) {
            return QStringList { QStringLiteral("--headless"), QStringLiteral("--project"), d + project,
                QStringLiteral("--out"), out, QStringLiteral("--formats"), formats };
        };
        const QString refOld = d + QStringLiteral("/ref-old");
        const QStringList oldArgs = args(QStringLiteral("/old.skytrace.json"), refOld, QStringLiteral("png"));
        // Each run's files, name → bytes.
        const auto snapshot = [](const QString &folder) {
            QMap<QString, QByteArray> files;
            for (const QString &name : QDir(folder).entryList(QDir::Files | QDir::NoDotAndDotDot)) {
                QFile f(folder + QLatin1Char('/') + name);
                if (f.open(QIODevice::ReadOnly))
                    files.insert(name, f.readAll());
            }
            return files;
        };
        QVERIFY(runSkytrace(oldArgs).exitCode == 0);
        const QString refNew = d + QStringLiteral("/ref-new");
        const QStringList newArgsRef
            = args(QStringLiteral("/new.skytrace.json"), refNew, QStringLiteral("svg"));
        const Run full = runSkytrace(newArgsRef);
        QVERIFY2(full.exitCode == 0, qPrintable(full.err));
        QMap<QString, QByteArray> before = snapshot(refOld);
        QMap<QString, QByteArray> after = snapshot(refNew);
        const QByteArray notes = "the user's own notes\n";
        before.insert(QStringLiteral("notes.txt"), notes);
        after.insert(QStringLiteral("notes.txt"), notes);
        QVERIFY(before.size() > 10 && after.size() > 10);
        QVERIFY(before.value(QStringLiteral("report.json")) != after.value(QStringLiteral("report.json")));

#if defined(__SANITIZE_ADDRESS__)
        const int trials = 12; // each run is ~5x slower under the sanitizers
#else
        const int trials = 50;
#endif
        QRandomGenerator random(14);
        const QString parent = d + QStringLiteral("/trials");
        const QString out = parent + QStringLiteral("/out");
        int ended[2] = { 0, 0 };
        int mixed = 0;
        for (int trial = 0; trial < trials; ++trial) {
            QDir(parent).removeRecursively();
            QVERIFY(QDir().mkpath(out + QStringLiteral("/mine")));
            // The earlier run's files as that run left them: hard links keep the identity its
            // manifest recorded (device, inode, size, time), the manifest itself is copied.
            for (const QString &name :
                QDir(refOld).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot)) {
                const QByteArray from = QFile::encodeName(refOld + QLatin1Char('/') + name);
                const QByteArray to = QFile::encodeName(out + QLatin1Char('/') + name);
                if (name.startsWith(QLatin1Char('.')))
                    QVERIFY(QFile::copy(QString::fromUtf8(from), QString::fromUtf8(to)));
                else
                    QVERIFY(::link(from.constData(), to.constData()) == 0);
            }
            writeFile(out + QStringLiteral("/notes.txt"), notes);
            writeFile(out + QStringLiteral("/mine/data.txt"), notes);
            // Moments from the start of the process to twice a whole run, every other one near the
            // end, where the outputs are put in place.
            const double span = double(full.ms);
            const int delayMs
                = trial % 2 ? int(span * (0.85 + random.bounded(0.2))) : int(random.bounded(span * 2.0));
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
            p.setProcessEnvironment(env);
            p.start(kBinary, args(QStringLiteral("/new.skytrace.json"), out, QStringLiteral("svg")));
            QVERIFY(p.waitForStarted());
            if (!p.waitForFinished(delayMs)) {
                p.kill(); // SIGKILL
                p.waitForFinished();
            }
            const QMap<QString, QByteArray> now = snapshot(out);
            for (auto it = now.begin(); it != now.end(); ++it)
                QVERIFY2(before.value(it.key()) == it.value() || after.value(it.key()) == it.value(),
                    qPrintable(QStringLiteral("trial %1 (kill after %2 ms): %3 is neither run's")
                                   .arg(trial)
                                   .arg(delayMs)
                                   .arg(it.key())));
            const bool isOld = now == before;
            const bool isNew = now == after;
            if (!isOld && !isNew) {
                ++mixed;
                const Run again
                    = runSkytrace(args(QStringLiteral("/new.skytrace.json"), out, QStringLiteral("svg")));
                QVERIFY2(again.exitCode == 0, qPrintable(again.err));
                QVERIFY2(snapshot(out) == after,
                    qPrintable(QStringLiteral("trial %1: the next run left a mix").arg(trial)));
            } else {
                ++ended[isNew ? 1 : 0];
            }
            QCOMPARE(readFileBytes(out + QStringLiteral("/mine/data.txt")), notes);
        }
        qInfo("%d killed runs: %d left the earlier outputs, %d the new ones, %d a mix (then repaired)",
            trials, ended[0], ended[1], mixed);
        QVERIFY(ended[0] > 0);
        if (ended[1] == 0)
            qWarning("no kill landed after the commit: the runs were slower than the reference run");
    }

    // --out . (the folder the user is in) is filled, not swapped away: the folder is still the same
    // one afterwards (its inode), with the user's file and the outputs in it.
    void outputIntoTheCurrentFolder()
    {
        const QString d = caseDir();
        writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        const QString out = d + QStringLiteral("/here");
        QVERIFY(QDir().mkpath(out));
        writeFile(out + QStringLiteral("/notes.txt"), "mine\n");
        struct stat before
        { };
        QVERIFY(::stat(QFile::encodeName(out).constData(), &before) == 0);
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        p.setProcessEnvironment(env);
        p.setWorkingDirectory(out);
        p.start(kBinary,
            { QStringLiteral("--headless"), QStringLiteral("--project"),
                d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), QStringLiteral("."),
                QStringLiteral("--formats"), QStringLiteral("svg") });
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        struct stat after
        { };
        QVERIFY(::stat(QFile::encodeName(out).constData(), &after) == 0);
        QCOMPARE(after.st_ino, before.st_ino);
        QVERIFY(QFile::exists(out + QStringLiteral("/notes.txt")));
        QVERIFY(QFile::exists(out + QStringLiteral("/report.json")));
        QVERIFY(QFile::exists(out + QStringLiteral("/trajectory.svg")));
    }

    // A full disk: exit 3, one line naming what could not be written, and the previous report is
    // still the previous report (it used to be replaced by an empty file).
    void fullDisk()
    {
        const SmallTmpfs mountPoint("size=64k");
        if (!mountPoint.mounted())
            QSKIP("cannot mount a tmpfs here (needs root)");
        const QString d = caseDir();
        writeFile(d + QStringLiteral("/p.skytrace.json"), projectJson(QStringLiteral("gps.csv")));
        const QString out = mountPoint.path() + QStringLiteral("/out");
        QVERIFY(QDir().mkpath(out));
        writeFile(out + QStringLiteral("/report.json"), "{\"previous\": true}\n");
        {
            QFile filler(mountPoint.path() + QStringLiteral("/filler"));
            QVERIFY(filler.open(QIODevice::WriteOnly | QIODevice::Unbuffered));
            const QByteArray block(512, 'x');
            while (filler.write(block) == block.size()) { }
        }
        const Run r = runSkytrace({ QStringLiteral("--headless"), QStringLiteral("--project"),
            d + QStringLiteral("/p.skytrace.json"), QStringLiteral("--out"), out, QStringLiteral("--formats"),
            QStringLiteral("svg") });
        QCOMPARE(r.exitCode, 3);
        // report.json, or the staging folder inside --out, whichever the full disk refuses first.
        checkOneLine(r, out, QString::fromLocal8Bit(strerror(ENOSPC)));
        QFile report(out + QStringLiteral("/report.json"));
        QVERIFY(report.open(QIODevice::ReadOnly));
        QCOMPARE(report.readAll(), QByteArray("{\"previous\": true}\n"));
    }
};

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
