// Track export through OGR: the GPX, KML and GeoJSON files are opened again with OGR and give back
// the truth, RF and EKF points within 1e-7° of LocalFrame::toGeo, and — independently of that
// function — toLocal() of what was read lands within 1 cm of the points in the frame.

#include "analysis/analysisrun.h"
#include "export/trackexport.h"

#include <QTemporaryDir>
#include <QtTest>

#include <gdal.h>
#include <ogr_api.h>

#include <memory>

using namespace skytrace;

namespace {

struct DatasetCloser
{
    void operator()(GDALDatasetH h) const { GDALClose(h); }
};
using DatasetPtr = std::unique_ptr<std::remove_pointer_t<GDALDatasetH>, DatasetCloser>;
struct FeatureDestroyer
{
    void operator()(OGRFeatureH h) const { OGR_F_Destroy(h); }
};
using FeaturePtr = std::unique_ptr<std::remove_pointer_t<OGRFeatureH>, FeatureDestroyer>;

struct ReadFeature
{
    QString layer, name, kind;
    std::vector<std::vector<GeoPoint>> parts;
};

void collectParts(OGRGeometryH g, std::vector<std::vector<GeoPoint>> &parts)
{
    const OGRwkbGeometryType t = wkbFlatten(OGR_G_GetGeometryType(g));
    if (t == wkbPoint || t == wkbLineString) {
        std::vector<GeoPoint> pts;
        for (int i = 0; i < OGR_G_GetPointCount(g); ++i)
            pts.push_back({ OGR_G_GetY(g, i), OGR_G_GetX(g, i) });
        parts.push_back(std::move(pts));
        return;
    }
    for (int i = 0; i < OGR_G_GetGeometryCount(g); ++i)
        collectParts(OGR_G_GetGeometryRef(g, i), parts);
}

std::vector<ReadFeature> readAll(const QString &path)
{
    std::vector<ReadFeature> out;
    DatasetPtr ds(GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
    if (!ds)
        return out;
    for (int l = 0; l < GDALDatasetGetLayerCount(ds.get()); ++l) {
        OGRLayerH layer = GDALDatasetGetLayer(ds.get(), l);
        const QString layerName = QString::fromUtf8(OGR_L_GetName(layer));
        if (layerName.endsWith(QLatin1String("_points")))
            continue; // GPX: track_points / route_points repeat the tracks point by point
        OGR_L_ResetReading(layer);
        while (OGRFeatureH raw = OGR_L_GetNextFeature(layer)) {
            FeaturePtr f(raw);
            ReadFeature r;
            r.layer = layerName;
            for (const char *field : { "name", "Name" }) {
                const int i = OGR_F_GetFieldIndex(f.get(), field);
                if (i >= 0 && OGR_F_IsFieldSetAndNotNull(f.get(), i))
                    r.name = QString::fromUtf8(OGR_F_GetFieldAsString(f.get(), i));
            }
            const int k = OGR_F_GetFieldIndex(f.get(), "type");
            if (k >= 0 && OGR_F_IsFieldSetAndNotNull(f.get(), k))
                r.kind = QString::fromUtf8(OGR_F_GetFieldAsString(f.get(), k));
            if (OGRGeometryH g = OGR_F_GetGeometryRef(f.get()))
                collectParts(g, r.parts);
            out.push_back(std::move(r));
        }
    }
    return out;
}

std::vector<GeoPoint> flatten(const std::vector<std::vector<GeoPoint>> &parts)
{
    std::vector<GeoPoint> all;
    for (const auto &p : parts)
        all.insert(all.end(), p.begin(), p.end());
    return all;
}

} // namespace

class TestTrackExport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void roundTrip_data();
    void roundTrip();
    void kmlHasSensorPlacemarks();
    void unwritablePathIsAnError();

private:
    std::unique_ptr<AnalysisRun> m_run;
    QTemporaryDir m_dir;
};

void TestTrackExport::initTestCase()
{
    GDALAllRegister();
    auto project = loadProject(QStringLiteral(SKYTRACE_SOURCE_DIR "/resources/demo/demo.skytrace.json"));
    QVERIFY2(project, project ? "" : qPrintable(project.error().toString()));
    auto run = runAnalysis(*project);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    m_run = std::make_unique<AnalysisRun>(std::move(*run));
    QVERIFY(!m_run->data.sensorsLocal.empty());
    // A name from a user file with XML specials must survive every format.
    m_run->data.sensorNames[0] = QStringLiteral("S1 <north> & \"co\"");
}

void TestTrackExport::roundTrip_data()
{
    QTest::addColumn<int>("format");
    QTest::newRow("gpx") << int(TrackFormat::Gpx);
    QTest::newRow("kml") << int(TrackFormat::Kml);
    QTest::newRow("geojson") << int(TrackFormat::GeoJson);
}

void TestTrackExport::roundTrip()
{
    QFETCH(int, format);
    const auto fmt = TrackFormat(format);
    const QString path = m_dir.filePath(QStringLiteral("tracks.") + trackFormatSuffix(fmt));
    const Status s = exportTracks(*m_run, path, fmt);
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    const std::vector<ReadFeature> features = readAll(path);
    QVERIFY(!features.empty());

    const PreparedData &data = m_run->data;
    const LocalFrame &frame = *data.frame;
    const auto near = [&](const GeoPoint &read, double x, double y) {
        const GeoPoint expected = frame.toGeo(x, y);
        if (std::abs(read.lat - expected.lat) > 1e-7 || std::abs(read.lon - expected.lon) > 1e-7)
            return false;
        const Eigen::Vector2d back = frame.toLocal(read.lat, read.lon);
        return (back - Eigen::Vector2d(x, y)).norm() < 0.01;
    };

    std::vector<GeoPoint> rf, sensors, truth, ekf;
    QStringList sensorNames;
    for (const ReadFeature &f : features) {
        const QString key = f.name;
        if (key == QLatin1String("GPS truth"))
            truth = flatten(f.parts);
        else if (key == QLatin1String("EKF"))
            ekf = flatten(f.parts);
        else if (key.startsWith(QLatin1String("k=")))
            rf.push_back(f.parts.at(0).at(0));
        else {
            sensors.push_back(f.parts.at(0).at(0));
            sensorNames << key;
        }
    }
    // Truth: every sample, in order.
    QCOMPARE(int(truth.size()), data.truthCount());
    for (int i = 0; i < data.truthCount(); ++i)
        QVERIFY2(near(truth[std::size_t(i)], data.truthX[std::size_t(i)], data.truthY[std::size_t(i)]),
            qPrintable(QStringLiteral("truth %1").arg(i)));
    // RF estimates: every paired point.
    const auto &points = m_run->result.points;
    QCOMPARE(rf.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        QVERIFY2(near(rf[i], points[i].rf.x(), points[i].rf.y()), qPrintable(QStringLiteral("rf %1").arg(i)));
    // EKF: the clean run's estimates, in order.
    std::vector<Eigen::Vector2d> expectedEkf;
    for (const PointResult &p : points)
        if (p.ekfClean)
            expectedEkf.push_back(*p.ekfClean);
    QVERIFY(!ekf.empty());
    QVERIFY(ekf.size() <= expectedEkf.size());
    QVERIFY(ekf.size() + 2 * m_run->result.segments.size() >= expectedEkf.size()); // single points dropped
    std::size_t j = 0;
    for (const GeoPoint &g : ekf) {
        while (j < expectedEkf.size() && !near(g, expectedEkf[j].x(), expectedEkf[j].y()))
            ++j;
        QVERIFY2(j < expectedEkf.size(), "EKF point not found in order");
        ++j;
    }
    // Sensors, with their names.
    QCOMPARE(sensors.size(), data.sensorsLocal.size());
    for (std::size_t i = 0; i < sensors.size(); ++i)
        QVERIFY(near(sensors[i], data.sensorsLocal[i].x(), data.sensorsLocal[i].y()));
    QCOMPARE(sensorNames.first(), QStringLiteral("S1 <north> & \"co\""));
    // Atomic write: nothing but the file itself.
    QVERIFY(QDir(m_dir.path())
                .entryList({ QStringLiteral("*.tmp*"), QStringLiteral("*~") }, QDir::Files)
                .isEmpty());
}

void TestTrackExport::kmlHasSensorPlacemarks()
{
    const QString path = m_dir.filePath(QStringLiteral("placemarks.kml"));
    QVERIFY(exportTracks(*m_run, path, TrackFormat::Kml));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString kml = QString::fromUtf8(f.readAll());
    QVERIFY(kml.contains(QLatin1String("<kml")));
    QVERIFY(kml.contains(QLatin1String("<Folder><name>RF_sensors</name>")));
    QVERIFY(kml.contains(QLatin1String("<name>S1 &lt;north&gt; &amp; &quot;co&quot;</name>"))
        || kml.contains(QLatin1String("<name>S1 &lt;north&gt; &amp; \"co\"</name>")));
    QVERIFY(kml.count(QLatin1String("<Placemark"))
        >= int(m_run->data.sensorsLocal.size() + m_run->result.points.size()));
    QVERIFY(kml.contains(QLatin1String("<LineString>")));
    QVERIFY(kml.contains(QLatin1String("<LineStyle>")));
}

void TestTrackExport::unwritablePathIsAnError()
{
    const QString path = m_dir.filePath(QStringLiteral("missing/dir/tracks.gpx"));
    const Status s = exportTracks(*m_run, path, TrackFormat::Gpx);
    QVERIFY(!s);
    QVERIFY(s.error().toString().contains(path));
    QVERIFY(!QFileInfo::exists(path));
    QTemporaryDir dir;
    QStringList written;
    QVERIFY(exportAllTracks(*m_run, dir.path(), &written));
    QCOMPARE(written,
        QStringList({ QStringLiteral("tracks.gpx"), QStringLiteral("tracks.kml"),
            QStringLiteral("tracks.geojson") }));
}

QTEST_GUILESS_MAIN(TestTrackExport)
#include "tst_trackexport.moc"
