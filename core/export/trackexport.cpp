#include "export/trackexport.h"

#include "export/atomicwrite.h"

#include <QAtomicInt>
#include <QDateTime>
#include <QDir>

#include "util/gdalhandles.h"
#include <cpl_vsi.h>

#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <memory>

namespace skytrace {

namespace {

using namespace gdal;

constexpr double kTruthGapS = 2.0; // a longer GPS dropout splits the truth line

QString lastGdalError()
{
    const QString msg = lastGdalMessage();
    return msg.isEmpty() ? QStringLiteral("unknown GDAL error") : msg;
}

// One feature to write: a point or a (multi) line in lon/lat, with a name, a kind and a time.
struct TrackFeature
{
    QString layer; // KML folder / GeoJSON "layer": "sensors", "truth", "rf", "ekf"
    QString name;
    QString description;
    QString kind; // "sensor", "rf", "rf_glitch", "truth", "ekf"
    std::optional<TimeNs> time;
    std::vector<std::vector<GeoPoint>> parts; // one part with one point = a point feature
    QString style; // OGR style string (KML)
    bool isPoint() const
    {
        return parts.size() == 1 && parts.front().size() == 1 && layer != QLatin1String("truth");
    }
};

std::vector<TrackFeature> collectFeatures(const AnalysisRun &run)
{
    std::vector<TrackFeature> out;
    const PreparedData &data = run.data;
    const LocalFrame &frame = *data.frame;

    for (std::size_t i = 0; i < data.sensorsLocal.size(); ++i) {
        TrackFeature f;
        f.layer = QStringLiteral("sensors");
        f.kind = QStringLiteral("sensor");
        f.name = i < data.sensorNames.size() && !data.sensorNames[i].isEmpty()
            ? data.sensorNames[i]
            : QStringLiteral("Sensor %1").arg(i + 1);
        f.description = QStringLiteral("RF sensor");
        f.parts = { { frame.toGeo(data.sensorsLocal[i].x(), data.sensorsLocal[i].y()) } };
        f.style = QStringLiteral("SYMBOL(c:#000000FF,s:1.2,id:\"http://maps.google.com/mapfiles/kml/shapes/"
                                 "square.png\");LABEL(c:#FFFFFFFF)");
        out.push_back(std::move(f));
    }
    for (const PointResult &p : run.result.points) {
        TrackFeature f;
        f.layer = QStringLiteral("rf");
        const bool glitch = !p.clean;
        f.kind = glitch ? QStringLiteral("rf_glitch") : QStringLiteral("rf");
        f.name = QStringLiteral("k=%1").arg(p.k);
        f.description = QStringLiteral("RF estimate, error %1 m%2")
                            .arg(p.rfError, 0, 'f', 2)
                            .arg(glitch ? QStringLiteral(" (over the cleaning threshold)") : QString());
        f.time = p.t;
        f.parts = { { frame.toGeo(p.rf.x(), p.rf.y()) } };
        f.style = glitch ? QStringLiteral("SYMBOL(c:#D62728FF,s:0.6,id:\"http://maps.google.com/mapfiles/kml/"
                                          "shapes/placemark_circle.png\");LABEL(s:0)")
                         : QStringLiteral("SYMBOL(c:#1F77B4FF,s:0.5,id:\"http://maps.google.com/mapfiles/kml/"
                                          "shapes/placemark_circle.png\");LABEL(s:0)");
        out.push_back(std::move(f));
    }
    {
        TrackFeature f;
        f.layer = QStringLiteral("truth");
        f.kind = QStringLiteral("truth");
        f.name = QStringLiteral("GPS truth");
        f.description = QStringLiteral("UAV GPS log");
        f.style = QStringLiteral("PEN(c:#1F1F1FFF,w:2px)");
        std::vector<GeoPoint> part;
        for (int i = 0; i < data.truthCount(); ++i) {
            if (i > 0 && data.truthT[std::size_t(i)] - data.truthT[std::size_t(i - 1)] > kTruthGapS
                && !part.empty())
                f.parts.push_back(std::exchange(part, {}));
            part.push_back(frame.toGeo(data.truthX[std::size_t(i)], data.truthY[std::size_t(i)]));
        }
        if (!part.empty())
            f.parts.push_back(std::move(part));
        if (!f.parts.empty())
            out.push_back(std::move(f));
    }
    {
        TrackFeature f;
        f.layer = QStringLiteral("ekf");
        f.kind = QStringLiteral("ekf");
        f.name = QStringLiteral("EKF");
        f.description = QStringLiteral("EKF track on the clean RF estimates, one part per segment");
        f.style = QStringLiteral("PEN(c:#2CA02CFF,w:3px)");
        std::vector<GeoPoint> part;
        int segment = -2;
        for (const PointResult &p : run.result.points) {
            if (!p.ekfClean || p.segment != segment) {
                if (part.size() >= 2)
                    f.parts.push_back(std::move(part));
                part.clear();
            }
            segment = p.segment;
            if (p.ekfClean)
                part.push_back(frame.toGeo(p.ekfClean->x(), p.ekfClean->y()));
        }
        if (part.size() >= 2)
            f.parts.push_back(std::move(part));
        if (!f.parts.empty())
            out.push_back(std::move(f));
    }
    return out;
}

GeometryPtr makeGeometry(const TrackFeature &f, bool multiLine)
{
    if (f.isPoint()) {
        GeometryPtr g(OGR_G_CreateGeometry(wkbPoint));
        OGR_G_SetPoint_2D(g.get(), 0, f.parts[0][0].lon, f.parts[0][0].lat);
        return g;
    }
    const auto line = [](const std::vector<GeoPoint> &pts) {
        OGRGeometryH l = OGR_G_CreateGeometry(wkbLineString);
        for (const GeoPoint &p : pts)
            OGR_G_AddPoint_2D(l, p.lon, p.lat);
        return l;
    };
    if (!multiLine && f.parts.size() == 1)
        return GeometryPtr(line(f.parts[0]));
    GeometryPtr g(OGR_G_CreateGeometry(wkbMultiLineString));
    for (const auto &part : f.parts)
        OGR_G_AddGeometryDirectly(g.get(), line(part));
    return g;
}

void setTime(OGRFeatureH feature, int field, TimeNs t)
{
    const QDateTime dt = QDateTime::fromMSecsSinceEpoch(t / 1'000'000, Qt::UTC);
    const QDate d = dt.date();
    const QTime tm = dt.time();
    OGR_F_SetFieldDateTimeEx(feature, field, d.year(), d.month(), d.day(), tm.hour(), tm.minute(),
        float(tm.second() + tm.msec() / 1000.0), 100 /* UTC */);
}

class TrackWriter
{
public:
    TrackWriter(TrackFormat format, const QString &vsiPath)
        : m_format(format)
        , m_path(vsiPath)
    { }

    Status open()
    {
        const char *driverName = m_format == TrackFormat::Gpx ? "GPX"
            : m_format == TrackFormat::Kml                    ? "KML"
                                                              : "GeoJSON";
        GDALDriverH driver = GDALGetDriverByName(driverName);
        if (!driver)
            return makeError(QStringLiteral("GDAL has no %1 driver").arg(QLatin1String(driverName)));
        CPLErrorReset();
        m_ds.reset(GDALCreate(driver, m_path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!m_ds)
            return makeError(lastGdalError());
        m_srs.reset(OSRNewSpatialReference(nullptr));
        OSRImportFromEPSG(m_srs.get(), 4326);
        OSRSetAxisMappingStrategy(m_srs.get(), OAMS_TRADITIONAL_GIS_ORDER); // lon, lat
        return Ok {};
    }

    OGRLayerH layer(const QString &name, OGRwkbGeometryType type)
    {
        OGRLayerH l = GDALDatasetGetLayerByName(m_ds.get(), name.toUtf8().constData());
        if (l)
            return l;
        l = GDALDatasetCreateLayer(m_ds.get(), name.toUtf8().constData(), m_srs.get(), type, nullptr);
        if (!l)
            return nullptr;
        const auto field = [&](const char *fieldName, OGRFieldType fieldType) {
            OGRFieldDefnH fd = OGR_Fld_Create(fieldName, fieldType);
            OGR_L_CreateField(l, fd, TRUE);
            OGR_Fld_Destroy(fd);
        };
        if (m_format == TrackFormat::Kml) {
            field("Name", OFTString);
            field("Description", OFTString);
        } else {
            field("name", OFTString);
            field("desc", OFTString);
            field("type", OFTString);
            if (m_format != TrackFormat::Gpx || type == wkbPoint) // GPX tracks have no <time>
                field("time", OFTDateTime);
            if (m_format == TrackFormat::GeoJson)
                field("layer", OFTString);
        }
        return l;
    }

    Status write(const TrackFeature &f)
    {
        QString layerName;
        OGRwkbGeometryType type = wkbUnknown;
        switch (m_format) {
        case TrackFormat::Gpx:
            layerName = f.isPoint() ? QStringLiteral("waypoints") : QStringLiteral("tracks");
            type = f.isPoint() ? wkbPoint : wkbMultiLineString;
            break;
        case TrackFormat::Kml:
            // Folder names must be XML names (the driver would rename "RF sensors").
            layerName = f.layer == QLatin1String("sensors") ? QStringLiteral("RF_sensors")
                : f.layer == QLatin1String("rf")            ? QStringLiteral("RF_estimates")
                : f.layer == QLatin1String("truth")         ? QStringLiteral("GPS_truth")
                                                            : QStringLiteral("EKF_track");
            break;
        case TrackFormat::GeoJson:
            layerName = QStringLiteral("skytrace");
            break;
        }
        OGRLayerH l = layer(layerName, type);
        if (!l)
            return makeError(lastGdalError());
        FeaturePtr feature(OGR_F_Create(OGR_L_GetLayerDefn(l)));
        const auto setString = [&](const char *field, const QString &value) {
            const int i = OGR_F_GetFieldIndex(feature.get(), field);
            if (i >= 0)
                OGR_F_SetFieldString(feature.get(), i, value.toUtf8().constData());
        };
        if (m_format == TrackFormat::Kml) {
            setString("Name", f.name);
            setString("Description", f.description);
            OGR_F_SetStyleString(feature.get(), f.style.toUtf8().constData());
        } else {
            setString("name", f.name);
            setString("desc", f.description);
            setString("type", f.kind);
            setString("layer", f.layer);
            const int ti = OGR_F_GetFieldIndex(feature.get(), "time");
            if (f.time && ti >= 0)
                setTime(feature.get(), ti, *f.time);
        }
        GeometryPtr g = makeGeometry(f, m_format == TrackFormat::Gpx);
        OGR_F_SetGeometry(feature.get(), g.get());
        if (OGR_L_CreateFeature(l, feature.get()) != OGRERR_NONE)
            return makeError(lastGdalError());
        return Ok {};
    }

    Expected<QByteArray> finish()
    {
        CPLErrorReset();
        m_ds.reset(); // GDALClose flushes into /vsimem
        if (CPLGetLastErrorType() >= CE_Failure)
            return makeError(lastGdalError());
        vsi_l_offset length = 0;
        GByte *buffer = VSIGetMemFileBuffer(m_path.toUtf8().constData(), &length, TRUE);
        if (!buffer)
            return makeError(QStringLiteral("GDAL wrote nothing"));
        QByteArray bytes(reinterpret_cast<const char *>(buffer), qsizetype(length));
        VSIFree(buffer);
        return bytes;
    }

    ~TrackWriter()
    {
        m_ds.reset();
        VSIUnlink(m_path.toUtf8().constData());
    }

private:
    TrackFormat m_format;
    QString m_path;
    DatasetPtr m_ds;
    SrsPtr m_srs;
};

} // namespace

QString trackFormatSuffix(TrackFormat format)
{
    switch (format) {
    case TrackFormat::Gpx:
        return QStringLiteral("gpx");
    case TrackFormat::Kml:
        return QStringLiteral("kml");
    case TrackFormat::GeoJson:
        return QStringLiteral("geojson");
    }
    return {};
}

Status exportTracks(const AnalysisRun &run, const QString &path, TrackFormat format)
{
    if (!run.data.frame)
        return makeError(QStringLiteral("no local frame to convert the tracks back to WGS84"), path);
    ensureGdalRegistered();
    static QAtomicInt counter;
    const QString vsiPath = QStringLiteral("/vsimem/skytrace-track-%1.%2")
                                .arg(counter.fetchAndAddRelaxed(1))
                                .arg(trackFormatSuffix(format));
    TrackWriter writer(format, vsiPath);
    if (Status s = writer.open(); !s)
        return makeError(s.error().message, path);
    // GPX wants its waypoints before its tracks: points first in every format.
    const std::vector<TrackFeature> features = collectFeatures(run);
    for (bool points : { true, false })
        for (const TrackFeature &f : features)
            if (f.isPoint() == points)
                if (Status s = writer.write(f); !s)
                    return makeError(
                        QStringLiteral("cannot write %1: %2").arg(f.name, s.error().message), path);
    const Expected<QByteArray> bytes = writer.finish();
    if (!bytes)
        return makeError(bytes.error().message, path);
    return writeFileAtomically(path, *bytes);
}

Status exportAllTracks(const AnalysisRun &run, const QString &dir, QStringList *written)
{
    for (TrackFormat format : { TrackFormat::Gpx, TrackFormat::Kml, TrackFormat::GeoJson }) {
        const QString name = QStringLiteral("tracks.") + trackFormatSuffix(format);
        if (Status s = exportTracks(run, QDir(dir).absoluteFilePath(name), format); !s)
            return s;
        if (written)
            *written << name;
    }
    return Ok {};
}

} // namespace skytrace
