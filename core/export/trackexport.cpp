#include "export/trackexport.h"

#include "util/atomicwrite.h"
#include "util/douglaspeucker.h"

#include <QDir>
#include <QJsonObject>

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace skytrace {

namespace {

constexpr double kTruthGapS = 2.0; // a longer GPS dropout splits the truth line

enum class Layer
{
    Sensors,
    Rf,
    Truth,
    Ekf
};

// One feature to write: a point or a (multi) line in lat/lon, with a name, a kind and a time.
std::string fixedDecimals(double v, int decimals)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    return std::string(buf, r.ptr);
}

struct TrackFeature
{
    Layer layer = Layer::Sensors;
    std::string_view kind; // "sensor", "rf", "rf_glitch", "truth", "ekf" (also the KML style id)
    std::string name;
    std::string_view description; // a literal; for RF points describe() makes it from rfError
    double rfError = 0.0; // RF points
    std::optional<TimeNs> time;
    GeoPoint point; // sensors and RF points (no vector each: a long flight has millions)
    std::vector<GeoPoint> points; // truth and EKF lines
    std::vector<std::size_t> partEnds; // end of each part in points
    bool exact = false; // input coordinates: shortest round-trip form; else 1e-9°

    bool isPoint() const { return layer == Layer::Sensors || layer == Layer::Rf; }
    // Made when written, not stored: a long flight has millions of RF points, and a stored string each
    // was a third of the export's memory.
    std::string describe() const
    {
        if (layer != Layer::Rf)
            return std::string(description);
        return "RF estimate, error " + fixedDecimals(rfError, 2) + " m"
            + (kind == "rf_glitch" ? " (over the max error)" : "");
    }
};

bool finite(const GeoPoint &p) { return std::isfinite(p.lat) && std::isfinite(p.lon); }

std::string_view layerName(Layer layer)
{
    switch (layer) {
    case Layer::Sensors:
        return "sensors";
    case Layer::Rf:
        return "rf";
    case Layer::Truth:
        return "truth";
    case Layer::Ekf:
        return "ekf";
    }
    return {};
}

std::vector<TrackFeature> collectFeatures(const AnalysisRun &run, const TrackExportOptions &options)
{
    std::vector<TrackFeature> out;
    out.reserve(run.data->sensorsLocal.size() + run.result.points.size() + 2); // no growth slack
    const PreparedData &data = *run.data;
    const LocalFrame &frame = *data.frame;
    const Experiment &experiment = *run.experiment;

    // The inputs' own lat/lon where the prepared data still lines up with them (it always does
    // after prepareData; a hand-built run falls back to the inverse transform).
    const bool sensorsKnown = experiment.sensors.size() == data.sensorsLocal.size();
    const bool estimatesKnown = experiment.estimates.fixes.size() == data.estimatesLocal.size();
    const bool truthKnown = experiment.truth.fixes.size() == std::size_t(data.truthCount());

    for (std::size_t i = 0; i < data.sensorsLocal.size(); ++i) {
        TrackFeature f;
        f.layer = Layer::Sensors;
        f.kind = "sensor";
        f.name = i < data.sensorNames.size() && !data.sensorNames[i].isEmpty()
            ? data.sensorNames[i].toStdString()
            : "Sensor " + std::to_string(i + 1);
        f.description = "RF sensor";
        f.exact = sensorsKnown;
        f.point = { sensorsKnown ? GeoPoint { experiment.sensors[i].lat, experiment.sensors[i].lon }
                                 : frame.toGeo(data.sensorsLocal[i].x(), data.sensorsLocal[i].y()) };
        out.push_back(std::move(f));
    }
    for (const PointResult &p : run.result.points) {
        TrackFeature f;
        f.layer = Layer::Rf;
        const bool glitch = !p.clean;
        f.kind = glitch ? "rf_glitch" : "rf";
        f.name = "k=" + std::to_string(p.k);
        f.rfError = p.rfError;
        f.time = p.t;
        const bool known = estimatesKnown && p.estimateIndex >= 0
            && std::size_t(p.estimateIndex) < experiment.estimates.fixes.size();
        f.exact = known;
        if (known) {
            const GeoFix &fix = experiment.estimates.fixes[std::size_t(p.estimateIndex)];
            f.point = { fix.lat, fix.lon };
        } else {
            f.point = frame.toGeo(p.rf.x(), p.rf.y());
        }
        out.push_back(std::move(f));
    }
    {
        TrackFeature f;
        f.layer = Layer::Truth;
        f.kind = "truth";
        f.name = "GPS truth";
        f.description = "UAV GPS log";
        f.exact = truthKnown;
        const int n = data.truthCount();
        const auto addPart = [&](int first, int last) {
            for (const std::size_t i : douglasPeucker(data.truthX.data(), data.truthY.data(),
                     std::size_t(first), std::size_t(last), options.truthToleranceM))
                f.points.push_back(truthKnown
                        ? GeoPoint { experiment.truth.fixes[i].lat, experiment.truth.fixes[i].lon }
                        : frame.toGeo(data.truthX[i], data.truthY[i]));
            f.partEnds.push_back(f.points.size());
        };
        int first = 0;
        for (int i = 1; i <= n; ++i) {
            if (i == n || data.truthT[std::size_t(i)] - data.truthT[std::size_t(i - 1)] > kTruthGapS) {
                addPart(first, i);
                first = i;
            }
        }
        if (!f.points.empty())
            out.push_back(std::move(f));
    }
    {
        TrackFeature f;
        f.layer = Layer::Ekf;
        f.kind = "ekf";
        f.name = "EKF";
        f.description = "EKF track on the clean RF estimates, one part per segment";
        std::size_t partStart = 0;
        int segment = -2;
        const auto endPart = [&] {
            if (f.points.size() - partStart >= 2)
                f.partEnds.push_back(f.points.size());
            else
                f.points.resize(partStart); // a single point is no line
            partStart = f.points.size();
        };
        for (const PointResult &p : run.result.points) {
            const OptionalPoint &ekf = p.output(Estimator::EkfClean);
            if (!ekf || p.segment != segment)
                endPart();
            segment = p.segment;
            if (ekf)
                f.points.push_back(frame.toGeo(ekf->x(), ekf->y()));
        }
        endPart();
        if (!f.points.empty())
            out.push_back(std::move(f));
    }
    return out;
}

// Appends text, numbers and times to an AtomicFile in the forms the three formats need.
class TrackText
{
public:
    explicit TrackText(AtomicFile &file)
        : m_file(file)
    { }

    TrackText &operator<<(std::string_view s)
    {
        m_file.append(s);
        return *this;
    }
    TrackText &operator<<(char c)
    {
        m_file.append(c);
        return *this;
    }

    void number(double v, bool exact)
    {
        char buf[64];
        char *end = nullptr;
        if (exact) {
            end = std::to_chars(buf, buf + sizeof buf, v).ptr;
        } else {
            end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 9).ptr;
            while (end[-1] == '0')
                --end;
            if (end[-1] == '.')
                --end;
        }
        m_file.append(buf, end - buf);
    }

    // "2024-05-14T14:00:05.900Z" (UTC, milliseconds; days from the epoch after H. Hinnant's
    // civil_from_days).
    void time(TimeNs t)
    {
        constexpr qint64 kMsPerDay = 86'400'000;
        const qint64 ms = t >= 0 ? t / kNsPerMs : -((-t + kNsPerMs - 1) / kNsPerMs);
        qint64 days = ms >= 0 ? ms / kMsPerDay : -((-ms + kMsPerDay - 1) / kMsPerDay);
        const qint64 inDay = ms - days * kMsPerDay;
        days += 719468;
        const qint64 era = (days >= 0 ? days : days - 146096) / 146097;
        const qint64 doe = days - era * 146097;
        const qint64 yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
        const qint64 doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
        const qint64 mp = (5 * doy + 2) / 153;
        const qint64 day = doy - (153 * mp + 2) / 5 + 1;
        const qint64 month = mp < 10 ? mp + 3 : mp - 9;
        const qint64 year = yoe + era * 400 + (month <= 2 ? 1 : 0);
        char buf[32];
        char *p = buf;
        const auto put = [&p](qint64 v, int width) {
            for (int i = width - 1; i >= 0; --i) {
                p[i] = char('0' + v % 10);
                v /= 10;
            }
            p += width;
        };
        put(year, 4);
        *p++ = '-';
        put(month, 2);
        *p++ = '-';
        put(day, 2);
        *p++ = 'T';
        put(inDay / 3'600'000, 2);
        *p++ = ':';
        put(inDay / 60'000 % 60, 2);
        *p++ = ':';
        put(inDay / 1000 % 60, 2);
        *p++ = '.';
        put(inDay % 1000, 3);
        *p++ = 'Z';
        m_file.append(buf, p - buf);
    }

    // XML character data and attribute values: the five specials escaped, the control characters
    // XML 1.0 forbids replaced by a space.
    void xml(std::string_view s)
    {
        std::size_t run = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const unsigned char c = static_cast<unsigned char>(s[i]);
            const char *replacement = nullptr;
            switch (c) {
            case '&':
                replacement = "&amp;";
                break;
            case '<':
                replacement = "&lt;";
                break;
            case '>':
                replacement = "&gt;";
                break;
            case '"':
                replacement = "&quot;";
                break;
            case '\'':
                replacement = "&apos;";
                break;
            default:
                if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
                    replacement = " ";
            }
            if (replacement) {
                m_file.append(s.substr(run, i - run));
                m_file.append(replacement);
                run = i + 1;
            }
        }
        m_file.append(s.substr(run));
    }

    // A JSON string with its quotes.
    void json(std::string_view s)
    {
        m_file.append('"');
        std::size_t run = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            const unsigned char c = static_cast<unsigned char>(s[i]);
            if (c != '"' && c != '\\' && c >= 0x20)
                continue;
            m_file.append(s.substr(run, i - run));
            char buf[8] = { '\\', char(c), 0 };
            std::size_t n = 2;
            if (c < 0x20) {
                static constexpr char kHex[] = "0123456789abcdef";
                const char u[] = { '\\', 'u', '0', '0', kHex[c >> 4], kHex[c & 15] };
                std::copy(std::begin(u), std::end(u), buf);
                n = 6;
            }
            m_file.append(buf, qsizetype(n));
            run = i + 1;
        }
        m_file.append(s.substr(run));
        m_file.append('"');
    }

private:
    AtomicFile &m_file;
};

template<typename Part>
void forEachPart(const TrackFeature &f, Part &&part)
{
    if (f.isPoint()) {
        part(&f.point, &f.point + 1);
        return;
    }
    std::size_t start = 0;
    for (std::size_t end : f.partEnds) {
        part(f.points.data() + start, f.points.data() + end);
        start = end;
    }
}

bool writable(const TrackFeature &f) { return f.isPoint() ? finite(f.point) : !f.points.empty(); }

void writeGpx(TrackText &out, const std::vector<TrackFeature> &features, const QString &title)
{
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<gpx version=\"1.1\" creator=\"Skytrace\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
           "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
           "xsi:schemaLocation=\"http://www.topografix.com/"
           "GPX/1/1 http://www.topografix.com/GPX/1/1/gpx.xsd\">\n<metadata><name>";
    out.xml(title.toStdString());
    out << "</name>";
    double minLat = INFINITY, minLon = INFINITY, maxLat = -INFINITY, maxLon = -INFINITY;
    for (const TrackFeature &f : features)
        forEachPart(f, [&](const GeoPoint *begin, const GeoPoint *end) {
            for (const GeoPoint *q = begin; q != end; ++q) {
                const GeoPoint &p = *q;
                if (!finite(p))
                    continue;
                minLat = std::min(minLat, p.lat);
                maxLat = std::max(maxLat, p.lat);
                minLon = std::min(minLon, p.lon);
                maxLon = std::max(maxLon, p.lon);
            }
        });
    if (minLat <= maxLat) {
        out << "<bounds minlat=\"";
        out.number(minLat, true);
        out << "\" minlon=\"";
        out.number(minLon, true);
        out << "\" maxlat=\"";
        out.number(maxLat, true);
        out << "\" maxlon=\"";
        out.number(maxLon, true);
        out << "\"/>";
    }
    out << "</metadata>\n";
    const auto position = [&](const GeoPoint &p, bool exact) {
        out << " lat=\"";
        out.number(p.lat, exact);
        out << "\" lon=\"";
        out.number(p.lon, exact);
        out << '"';
    };
    const auto header = [&](const TrackFeature &f) {
        out << "<name>";
        out.xml(f.name);
        out << "</name><desc>";
        out.xml(f.describe());
        out << "</desc><type>" << f.kind << "</type>";
    };
    // GPX wants its waypoints before its tracks.
    for (const TrackFeature &f : features) {
        if (!f.isPoint() || !writable(f))
            continue;
        out << "<wpt";
        position(f.point, f.exact);
        out << '>';
        if (f.time) {
            out << "<time>";
            out.time(*f.time);
            out << "</time>";
        }
        header(f);
        out << "</wpt>\n";
    }
    for (const TrackFeature &f : features) {
        if (f.isPoint() || !writable(f))
            continue;
        out << "<trk>";
        header(f);
        out << '\n';
        forEachPart(f, [&](const GeoPoint *begin, const GeoPoint *end) {
            out << "<trkseg>\n";
            for (const GeoPoint *p = begin; p != end; ++p) {
                if (!finite(*p))
                    continue;
                out << "<trkpt";
                position(*p, f.exact);
                out << "/>\n";
            }
            out << "</trkseg>\n";
        });
        out << "</trk>\n";
    }
    out << "</gpx>\n";
}

void writeKml(TrackText &out, const std::vector<TrackFeature> &features, const QString &title)
{
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
           "<Document><name>";
    out.xml(title.toStdString());
    // KML colours are aabbggrr.
    out << "</name>\n"
           "<Style id=\"sensor\"><IconStyle><color>ff000000</color><scale>1.2</scale><Icon><href>http://"
           "maps.google.com/mapfiles/kml/shapes/square.png</href></Icon></IconStyle>"
           "<LabelStyle><color>ffffffff</color></LabelStyle></Style>\n"
           "<Style id=\"rf\"><IconStyle><color>ffb4771f</color><scale>0.5</scale><Icon><href>http://"
           "maps.google.com/mapfiles/kml/shapes/placemark_circle.png</href></Icon></IconStyle>"
           "<LabelStyle><scale>0</scale></LabelStyle></Style>\n"
           "<Style id=\"rf_glitch\"><IconStyle><color>ff2827d6</color><scale>0.6</scale><Icon><href>http://"
           "maps.google.com/mapfiles/kml/shapes/placemark_circle.png</href></Icon></IconStyle>"
           "<LabelStyle><scale>0</scale></LabelStyle></Style>\n"
           "<Style id=\"truth\"><LineStyle><color>ff1f1f1f</color><width>2</width></LineStyle></Style>\n"
           "<Style id=\"ekf\"><LineStyle><color>ff2ca02c</color><width>3</width></LineStyle></Style>\n";
    const auto coordinates = [&](const GeoPoint *begin, const GeoPoint *end, bool exact) {
        out << "<coordinates>";
        bool first = true;
        for (const GeoPoint *p = begin; p != end; ++p) {
            if (!finite(*p))
                continue;
            if (!first)
                out << ' ';
            first = false;
            out.number(p->lon, exact);
            out << ',';
            out.number(p->lat, exact);
        }
        out << "</coordinates>";
    };
    std::optional<Layer> folder;
    for (const TrackFeature &f : features) {
        if (!writable(f))
            continue;
        if (folder != f.layer) {
            if (folder)
                out << "</Folder>\n";
            folder = f.layer;
            // Folder names stay XML names, as GDAL's KML driver wrote them.
            out << "<Folder><name>";
            switch (f.layer) {
            case Layer::Sensors:
                out << "RF_sensors";
                break;
            case Layer::Rf:
                out << "RF_estimates";
                break;
            case Layer::Truth:
                out << "GPS_truth";
                break;
            case Layer::Ekf:
                out << "EKF_track";
                break;
            }
            out << "</name>\n";
        }
        out << "<Placemark><name>";
        out.xml(f.name);
        out << "</name><description>";
        out.xml(f.describe());
        out << "</description>";
        if (f.time) {
            out << "<TimeStamp><when>";
            out.time(*f.time);
            out << "</when></TimeStamp>";
        }
        out << "<styleUrl>#" << f.kind << "</styleUrl>";
        if (f.isPoint()) {
            out << "<Point>";
            coordinates(&f.point, &f.point + 1, f.exact);
            out << "</Point>";
        } else {
            const bool multi = f.partEnds.size() > 1;
            if (multi)
                out << "<MultiGeometry>";
            forEachPart(f, [&](const GeoPoint *begin, const GeoPoint *end) {
                out << "<LineString><tessellate>1</tessellate>";
                coordinates(begin, end, f.exact);
                out << "</LineString>";
            });
            if (multi)
                out << "</MultiGeometry>";
        }
        out << "</Placemark>\n";
    }
    if (folder)
        out << "</Folder>\n";
    out << "</Document></kml>\n";
}

void writeGeoJson(TrackText &out, const std::vector<TrackFeature> &features)
{
    // RFC 7946: WGS84 lon/lat is the only CRS, so no "crs" member.
    out << "{\"type\":\"FeatureCollection\",\"name\":\"skytrace\",\"features\":[\n";
    bool first = true;
    const auto position = [&](const GeoPoint &p, bool exact) {
        out << '[';
        out.number(p.lon, exact);
        out << ',';
        out.number(p.lat, exact);
        out << ']';
    };
    for (const TrackFeature &f : features) {
        if (!writable(f))
            continue;
        out << (first ? "" : ",\n") << "{\"type\":\"Feature\",\"properties\":{\"name\":";
        first = false;
        out.json(f.name);
        out << ",\"desc\":";
        out.json(f.describe());
        out << ",\"type\":\"" << f.kind << '"';
        if (f.time) {
            out << ",\"time\":\"";
            out.time(*f.time);
            out << '"';
        }
        out << ",\"layer\":\"" << layerName(f.layer) << "\"},\"geometry\":";
        if (f.isPoint()) {
            out << "{\"type\":\"Point\",\"coordinates\":";
            position(f.point, f.exact);
            out << "}}"; // geometry, feature
            continue;
        }
        const bool multi = f.partEnds.size() > 1;
        out << (multi ? "{\"type\":\"MultiLineString\",\"coordinates\":["
                      : "{\"type\":\"LineString\",\"coordinates\":");
        bool firstPart = true;
        forEachPart(f, [&](const GeoPoint *begin, const GeoPoint *end) {
            out << (firstPart ? "[" : ",\n[");
            firstPart = false;
            bool firstPoint = true;
            for (const GeoPoint *p = begin; p != end; ++p) {
                if (!finite(*p))
                    continue;
                if (!firstPoint)
                    out << ',';
                firstPoint = false;
                position(*p, f.exact);
            }
            out << ']';
        });
        out << (multi ? "]}}" : "}}");
    }
    out << "\n]}\n";
}

Status writeTracks(
    const std::vector<TrackFeature> &features, const QString &title, const QString &path, TrackFormat format)
{
    AtomicFile file(path);
    if (Status s = file.open(); !s)
        return s;
    TrackText out(file);
    switch (format) {
    case TrackFormat::Gpx:
        writeGpx(out, features, title);
        break;
    case TrackFormat::Kml:
        writeKml(out, features, title);
        break;
    case TrackFormat::GeoJson:
        writeGeoJson(out, features);
        break;
    }
    return file.commit();
}

Expected<std::vector<TrackFeature>> features(
    const AnalysisRun &run, const TrackExportOptions &options, const QString &path)
{
    if (!run.data->frame)
        return makeError(QStringLiteral("no local frame to convert the tracks back to WGS84"), path);
    return collectFeatures(run, options);
}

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

Expected<TrackExportOptions> trackExportOptions(const Project &project)
{
    TrackExportOptions options;
    if (project.exportSettings)
        options.truthToleranceM = project.exportSettings->trackToleranceOrDefault();
    return options;
}

Status exportTracks(
    const AnalysisRun &run, const QString &path, TrackFormat format, const TrackExportOptions &options)
{
    const auto collected = features(run, options, path);
    if (!collected)
        return collected.error();
    return writeTracks(*collected, run.project.displayName(), path, format);
}

Status exportTracks(const AnalysisRun &run, const QString &path, TrackFormat format)
{
    const Expected<TrackExportOptions> options = trackExportOptions(run.project);
    if (!options)
        return options.error();
    return exportTracks(run, path, format, *options);
}

Status exportAllTracks(const AnalysisRun &run, const QString &dir, QStringList *written)
{
    const Expected<TrackExportOptions> options = trackExportOptions(run.project);
    if (!options)
        return options.error();
    const QString first = QDir(dir).absoluteFilePath(QStringLiteral("tracks.gpx"));
    const auto collected = features(run, *options, first);
    if (!collected)
        return collected.error();
    for (TrackFormat format : { TrackFormat::Gpx, TrackFormat::Kml, TrackFormat::GeoJson }) {
        const QString name = QStringLiteral("tracks.") + trackFormatSuffix(format);
        if (Status s
            = writeTracks(*collected, run.project.displayName(), QDir(dir).absoluteFilePath(name), format);
            !s)
            return s;
        if (written)
            *written << name;
    }
    return Ok {};
}

} // namespace skytrace
