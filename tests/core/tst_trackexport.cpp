// Track export, read back through OGR: the GPX, KML and GeoJSON files are opened again with GDAL and
// give back, in lossless mode (export.track_tolerance_m 0), exactly the lat/lon of the input files for
// the sensors, the RF estimates and every truth sample, and the EKF points within the printed 1e-9° of
// LocalFrame::toGeo — and, independently of that function, toLocal() of what was read lands within
// 1 cm of the points in the frame. Thinned (the default 0.1 m and a coarse 2 m), the truth read back
// is a subsequence of the samples and every sample lies within the tolerance of the segment between
// the kept samples around it. The files are well-formed XML / JSON.

#include "analysis/analysisrun.h"
#include "export/trackexport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QXmlStreamReader>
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

// Squared distance from p to the segment a–b in the plane (independent of the exporter's own).
double distanceToSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d d = b - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (a + t * d)).norm();
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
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
    void thinnedTruth_data();
    void thinnedTruth();
    void wellFormed_data();
    void wellFormed();
    void toleranceFromTheProject();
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
    QVERIFY(!m_run->data->sensorsLocal.empty());
    // A name from a user file with XML specials must survive every format.
    auto data = std::make_shared<PreparedData>(*m_run->data); // the run's inputs are const
    data->sensorNames[0] = QStringLiteral("S1 <north> & \"co\"");
    m_run->data = data;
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
    const Status s = exportTracks(*m_run, path, fmt, TrackExportOptions { 0.0 }); // lossless
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    const std::vector<ReadFeature> features = readAll(path);
    QVERIFY(!features.empty());

    const PreparedData &data = *m_run->data;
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
    // Truth: every sample, in order, exactly as read from the input.
    const auto same
        = [](const GeoPoint &read, const GeoFix &fix) { return read.lat == fix.lat && read.lon == fix.lon; };
    QCOMPARE(int(truth.size()), data.truthCount());
    for (int i = 0; i < data.truthCount(); ++i) {
        QVERIFY2(near(truth[std::size_t(i)], data.truthX[std::size_t(i)], data.truthY[std::size_t(i)]),
            qPrintable(QStringLiteral("truth %1").arg(i)));
        QVERIFY2(same(truth[std::size_t(i)], m_run->experiment->truth.fixes[std::size_t(i)]),
            qPrintable(QStringLiteral("truth %1 not exact").arg(i)));
    }
    // RF estimates: every paired point, exactly the estimate's lat/lon.
    const auto &points = m_run->result.points;
    QCOMPARE(rf.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        QVERIFY2(near(rf[i], points[i].rf.x(), points[i].rf.y()), qPrintable(QStringLiteral("rf %1").arg(i)));
        QVERIFY(same(rf[i], m_run->experiment->estimates.fixes[std::size_t(points[i].estimateIndex)]));
    }
    // EKF: the clean run's estimates, in order.
    std::vector<Eigen::Vector2d> expectedEkf;
    for (const PointResult &p : points)
        if (p.output(Estimator::EkfClean))
            expectedEkf.push_back(*p.output(Estimator::EkfClean));
    QVERIFY(!ekf.empty());
    QVERIFY(ekf.size() <= expectedEkf.size());
    QVERIFY(ekf.size() + 2 * m_run->result.segments.size() >= expectedEkf.size()); // single points dropped
    std::size_t j = 0;
    for (const GeoPoint &g : ekf) {
        while (j < expectedEkf.size() && !near(g, expectedEkf[j].x(), expectedEkf[j].y()))
            ++j;
        QVERIFY2(j < expectedEkf.size(), "EKF point not found in order");
        // Computed positions are printed to 1e-9°.
        const GeoPoint exact = frame.toGeo(expectedEkf[j].x(), expectedEkf[j].y());
        QVERIFY(std::abs(g.lat - exact.lat) <= 5.01e-10 && std::abs(g.lon - exact.lon) <= 5.01e-10);
        ++j;
    }
    // Sensors, with their names, exactly as given.
    QCOMPARE(sensors.size(), data.sensorsLocal.size());
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        QVERIFY(near(sensors[i], data.sensorsLocal[i].x(), data.sensorsLocal[i].y()));
        QCOMPARE(sensors[i].lat, m_run->experiment->sensors[i].lat);
        QCOMPARE(sensors[i].lon, m_run->experiment->sensors[i].lon);
    }
    QCOMPARE(sensorNames.first(), QStringLiteral("S1 <north> & \"co\""));
    // Atomic write: nothing but the file itself.
    QVERIFY(QDir(m_dir.path())
                .entryList({ QStringLiteral("*.tmp*"), QStringLiteral("*~") }, QDir::Files)
                .isEmpty());
}

void TestTrackExport::thinnedTruth_data()
{
    QTest::addColumn<int>("format");
    QTest::addColumn<double>("tolerance");
    for (const double tolerance : { kDefaultTrackToleranceM, 2.0 }) {
        const QByteArray t = QByteArray::number(tolerance);
        QTest::newRow("gpx " + t) << int(TrackFormat::Gpx) << tolerance;
        QTest::newRow("kml " + t) << int(TrackFormat::Kml) << tolerance;
        QTest::newRow("geojson " + t) << int(TrackFormat::GeoJson) << tolerance;
    }
}

void TestTrackExport::thinnedTruth()
{
    QFETCH(int, format);
    QFETCH(double, tolerance);
    const auto fmt = TrackFormat(format);
    const QString path = m_dir.filePath(QStringLiteral("thinned.") + trackFormatSuffix(fmt));
    const Status s = exportTracks(*m_run, path, fmt, TrackExportOptions { tolerance });
    QVERIFY2(s, s ? "" : qPrintable(s.error().toString()));
    std::vector<std::vector<GeoPoint>> parts;
    for (const ReadFeature &f : readAll(path))
        if (f.name == QLatin1String("GPS truth"))
            parts = f.parts;
    QVERIFY(!parts.empty());
    const PreparedData &data = *m_run->data;
    const std::vector<GeoFix> &fixes = m_run->experiment->truth.fixes;
    // Each kept point is one of the samples (exact lat/lon), in order; map it back to its index.
    std::size_t next = 0;
    std::size_t kept = 0;
    for (const auto &part : parts) {
        std::vector<std::size_t> indices;
        for (const GeoPoint &g : part) {
            while (next < fixes.size() && !(fixes[next].lat == g.lat && fixes[next].lon == g.lon))
                ++next;
            QVERIFY2(next < fixes.size(), "a truth point written that is not a sample, or out of order");
            indices.push_back(next++);
        }
        kept += indices.size();
        // Every sample between two kept ones is within the tolerance of the segment joining them.
        for (std::size_t k = 0; k + 1 < indices.size(); ++k) {
            const Eigen::Vector2d a(data.truthX[indices[k]], data.truthY[indices[k]]);
            const Eigen::Vector2d b(data.truthX[indices[k + 1]], data.truthY[indices[k + 1]]);
            for (std::size_t i = indices[k] + 1; i < indices[k + 1]; ++i) {
                const double d = distanceToSegment({ data.truthX[i], data.truthY[i] }, a, b);
                QVERIFY2(
                    d <= tolerance + 1e-9, qPrintable(QStringLiteral("sample %1 is %2 m off").arg(i).arg(d)));
            }
        }
    }
    // The parts start and end on the first and last samples and the line got shorter.
    QCOMPARE(parts.front().front().lat, fixes.front().lat);
    QCOMPARE(parts.back().back().lon, fixes.back().lon);
    QVERIFY2(kept < fixes.size() * (tolerance > 1 ? 0.5 : 0.95),
        qPrintable(QStringLiteral("%1 of %2 kept").arg(kept).arg(fixes.size())));
}

void TestTrackExport::wellFormed_data() { roundTrip_data(); }

void TestTrackExport::wellFormed()
{
    QFETCH(int, format);
    const auto fmt = TrackFormat(format);
    const QString path = m_dir.filePath(QStringLiteral("valid.") + trackFormatSuffix(fmt));
    QVERIFY(exportTracks(*m_run, path, fmt));
    const QByteArray bytes = fileBytes(path);
    if (fmt == TrackFormat::GeoJson) {
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        const QJsonObject root = doc.object();
        QCOMPARE(root.value(QStringLiteral("type")).toString(), QStringLiteral("FeatureCollection"));
        const QJsonArray features = root.value(QStringLiteral("features")).toArray();
        QCOMPARE(qsizetype(features.size()),
            qsizetype(m_run->data->sensorsLocal.size() + m_run->result.points.size() + 2));
        QCOMPARE(features.at(0)
                     .toObject()
                     .value(QStringLiteral("properties"))
                     .toObject()
                     .value(QStringLiteral("name"))
                     .toString(),
            QStringLiteral("S1 <north> & \"co\""));
        return;
    }
    QXmlStreamReader xml(bytes);
    QStringList order; // top-level GPX elements / KML folders
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()
            && (xml.name() == QLatin1String("wpt") || xml.name() == QLatin1String("trk")))
            if (order.isEmpty() || order.back() != xml.name())
                order << xml.name().toString();
    }
    QVERIFY2(!xml.hasError(),
        qPrintable(QStringLiteral("%1 at line %2").arg(xml.errorString()).arg(xml.lineNumber())));
    if (fmt == TrackFormat::Gpx)
        QCOMPARE(order, QStringList({ QStringLiteral("wpt"), QStringLiteral("trk") })); // waypoints first
}

void TestTrackExport::toleranceFromTheProject()
{
    Project project = m_run->project;
    QCOMPARE(trackExportOptions(project)->truthToleranceM, kDefaultTrackToleranceM);
    ExportSettings lossless;
    lossless.trackToleranceM = 0.0;
    project.exportSettings = lossless;
    QCOMPARE(trackExportOptions(project)->truthToleranceM, 0.0);
    // A bad value is refused when the project is read (issue #30: the "export" keys are checked with
    // the others), naming the key and the file.
    QJsonObject json = QJsonDocument::fromJson(serializeProject(m_run->project, project.filePath)).object();
    for (const QJsonValue &bad : { QJsonValue(-0.5), QJsonValue(1e6), QJsonValue(QStringLiteral("fine")) }) {
        json.insert(QStringLiteral("export"), QJsonObject { { QStringLiteral("track_tolerance_m"), bad } });
        const auto read = parseProject(QJsonDocument(json).toJson(), project.filePath);
        QVERIFY(!read);
        QVERIFY2(read.error().toString().contains(QStringLiteral("export.track_tolerance_m")),
            qPrintable(read.error().toString()));
        QVERIFY(read.error().toString().contains(project.filePath));
    }
    json.insert(QStringLiteral("export"),
        QJsonObject { { QStringLiteral("segment_colours"), QStringLiteral("rainbow") } });
    const auto colours = parseProject(QJsonDocument(json).toJson(), project.filePath);
    QVERIFY(!colours);
    QVERIFY2(colours.error().toString().contains(QStringLiteral("export.segment_colours")),
        qPrintable(colours.error().toString()));
    json.insert(QStringLiteral("export"), 3);
    QVERIFY(!parseProject(QJsonDocument(json).toJson(), project.filePath));
    // Lossless from the project: every sample written.
    AnalysisRun run = *m_run;
    run.project.exportSettings = lossless;
    const QString path = m_dir.filePath(QStringLiteral("lossless.geojson"));
    QVERIFY(exportTracks(run, path, TrackFormat::GeoJson));
    std::size_t truth = 0;
    for (const ReadFeature &f : readAll(path))
        if (f.name == QLatin1String("GPS truth"))
            truth = flatten(f.parts).size();
    QCOMPARE(int(truth), run.data->truthCount());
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
        >= int(m_run->data->sensorsLocal.size() + m_run->result.points.size()));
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
