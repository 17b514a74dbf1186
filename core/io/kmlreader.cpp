#include "io/kmlreader.h"

#include "data/timeparser.h"
#include "io/inputfile.h"
#include "io/numberparser.h"
#include "io/trackassembler.h"
#include "util/oneline.h"
#include "util/progress.h"

#include <QFile>
#include <QXmlStreamReader>

#include <string>

namespace skytrace {

namespace {

struct KmlPoint
{
    double lon = kNaN;
    double lat = kNaN;
    double alt = kNaN;
    bool valid = false;
};

struct TimedText
{
    QString when;
    qint64 whenLine = 0;
    QString coord;
};

struct KmlPlacemark
{
    QString name;
    qint64 line = 0;
    bool hasPoint = false;
    QString pointCoordinates;
    qint64 pointLine = 0;
    QString timeStamp; // <TimeStamp><when>
    qint64 timeStampLine = 0;
};

struct KmlContent
{
    std::vector<KmlPlacemark> placemarks;
    std::vector<TimedText> trackPoints; // from every gx:Track, in document order
    qint64 firstLineStringLine = 0;
    qint64 lineStrings = 0;
};

// "lon,lat[,alt]" (KML <coordinates>) or "lon lat [alt]" (gx:coord).
KmlPoint parseTuple(const QString &text, QChar separator)
{
    KmlPoint p;
    const QStringList parts = text.simplified().split(separator, Qt::SkipEmptyParts);
    if (parts.size() < 2)
        return p;
    auto number = [](const QString &s, double &out) {
        const QByteArray bytes = s.trimmed().toLatin1();
        return parseNumber(std::string_view(bytes.constData(), size_t(bytes.size())), false, out)
            == NumberStatus::Ok;
    };
    if (!number(parts[0], p.lon) || !number(parts[1], p.lat))
        return p;
    if (parts.size() >= 3 && !number(parts[2], p.alt))
        p.alt = kNaN;
    p.valid = true;
    return p;
}

// Progress and cancel every kProgressEvery XML tokens or points.
constexpr qint64 kProgressEvery = 4096;
// The share of the XML parse in a track read (the conversion of the points is the rest).
constexpr double kParseShare = 0.7;

// One pass of QXmlStreamReader over a KML file, collecting placemarks and gx:Track points.
class KmlParser
{
public:
    KmlParser(QFile &file, const QString &path, ProgressReporter *progress)
        : m_file(file)
        , m_xml(&file)
        , m_path(path)
        , m_progress(progress)
    { }

    Expected<KmlContent> parse()
    {
        qint64 tokens = 0;
        while (!m_xml.atEnd()) {
            if (!continueParsing(++tokens))
                return cancelledError(m_path);
            const QXmlStreamReader::TokenType token = m_xml.readNext();
            if (token == QXmlStreamReader::StartElement) {
                if (Status s = startElement(); !s)
                    return s.error();
            } else if (token == QXmlStreamReader::EndElement) {
                if (Status s = endElement(); !s)
                    return s.error();
            }
        }
        if (m_xml.hasError())
            return makeError(
                QStringLiteral("not valid KML/XML: %1").arg(m_xml.errorString()), m_path, m_xml.lineNumber());
        if (!m_sawKml)
            return makeError(QStringLiteral("the file is empty (no KML document)"), m_path);
        return std::move(m_content);
    }

private:
    bool continueParsing(qint64 tokens)
    {
        if (!m_progress || tokens % kProgressEvery != 0)
            return true;
        if (m_file.size() > 0)
            m_progress->report(double(m_file.pos()) / double(m_file.size()));
        return !m_progress->isCancelled();
    }

    Status startElement()
    {
        const QString name = m_xml.name().toString();
        const QString parent = m_stack.empty() ? QString() : m_stack.back();
        const qint64 line = m_xml.lineNumber();
        if (m_stack.empty()) {
            if (name != QLatin1String("kml"))
                return makeError(
                    QStringLiteral("not a KML document (root element <%1>)").arg(name), m_path, line);
            m_sawKml = true;
        }
        const Expected<bool> read = parent == QLatin1String("Track") ? readTrackText(name, line)
                                                                     : readPlacemarkText(name, parent, line);
        if (!read)
            return read.error();
        if (!*read)
            openElement(name, line);
        return Ok {};
    }

    // An element whose text is read at once (which consumes its end): true when it was one.
    bool readPlacemarkText(const QString &name, const QString &parent, qint64 line)
    {
        if (!m_placemark)
            return false;
        if (name == QLatin1String("name") && parent == QLatin1String("Placemark")) {
            m_placemark->name = m_xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
        } else if (name == QLatin1String("coordinates") && parent == QLatin1String("Point")) {
            m_placemark->hasPoint = true;
            m_placemark->pointLine = line;
            m_placemark->pointCoordinates = m_xml.readElementText();
        } else if (name == QLatin1String("when") && parent == QLatin1String("TimeStamp")) {
            m_placemark->timeStamp = m_xml.readElementText().trimmed();
            m_placemark->timeStampLine = line;
        } else {
            return false;
        }
        return true;
    }

    Expected<bool> readTrackText(const QString &name, qint64 line)
    {
        if (name == QLatin1String("when")) {
            TimedText t;
            t.when = m_xml.readElementText().trimmed();
            t.whenLine = line;
            m_content.trackPoints.push_back(t);
            return true;
        }
        if (name != QLatin1String("coord"))
            return false;
        // The <gx:coord> elements follow the <when> elements of their track, in the same order.
        if (m_coordIndex >= m_content.trackPoints.size())
            return makeError(
                QStringLiteral("gx:Track has more <gx:coord> than <when> elements"), m_path, line);
        m_content.trackPoints[m_coordIndex++].coord = m_xml.readElementText();
        return true;
    }

    void openElement(const QString &name, qint64 line)
    {
        if (name == QLatin1String("Placemark")) {
            m_content.placemarks.emplace_back();
            m_placemark = &m_content.placemarks.back();
            m_placemark->line = line;
        } else if (name == QLatin1String("LineString")) {
            if (m_content.lineStrings++ == 0)
                m_content.firstLineStringLine = line;
        } else if (name == QLatin1String("Track")) {
            m_trackStart = m_coordIndex = m_content.trackPoints.size();
            m_trackLine = line;
        }
        m_stack.push_back(name);
    }

    Status endElement()
    {
        if (m_stack.empty())
            return Ok {};
        if (m_stack.back() == QLatin1String("Placemark"))
            m_placemark = nullptr;
        if (m_stack.back() == QLatin1String("Track") && m_coordIndex != m_content.trackPoints.size())
            return makeError(QStringLiteral("gx:Track has %1 <when> but %2 <gx:coord> elements")
                                 .arg(m_content.trackPoints.size() - m_trackStart)
                                 .arg(m_coordIndex - m_trackStart),
                m_path, m_trackLine);
        m_stack.pop_back();
        return Ok {};
    }

    QFile &m_file;
    QXmlStreamReader m_xml;
    const QString &m_path;
    ProgressReporter *m_progress;
    KmlContent m_content;
    std::vector<QString> m_stack;
    KmlPlacemark *m_placemark = nullptr;
    bool m_sawKml = false;
    size_t m_trackStart = 0;
    size_t m_coordIndex = 0;
    qint64 m_trackLine = 0;
};

Expected<KmlContent> parseKml(const QString &path, ProgressReporter *progress)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(file.errorString()), path);
    return KmlParser(file, path, progress).parse();
}

// The timed points of a track: every gx:Track's, then the Points with a TimeStamp; an Error when
// there are none (saying so for a KML of LineStrings, which have no times).
Expected<std::vector<TimedText>> timedPoints(const KmlContent &content, const QString &path)
{
    std::vector<TimedText> timed = content.trackPoints;
    for (const KmlPlacemark &p : content.placemarks)
        if (p.hasPoint && !p.timeStamp.isEmpty())
            timed.push_back({ p.timeStamp, p.timeStampLine, p.pointCoordinates });
    if (!timed.empty())
        return timed;
    if (content.lineStrings > 0)
        return makeError(
            QStringLiteral("KML has no timestamps (LineString); export a gx:Track or use CSV/GPX"), path,
            content.firstLineStringLine);
    return makeError(
        QStringLiteral("KML has no timed positions (no gx:Track, no Placemark with a TimeStamp)"), path);
}

// The <when> texts as UTF-8 (what TimeParser reads), the format detected from the first of them.
Expected<std::vector<QByteArray>> setUpTime(const std::vector<TimedText> &timed, TrackAssembler &assembler)
{
    if (Status s = assembler.setUpTime(QStringLiteral("<when>")); !s)
        return s.error();
    std::vector<QByteArray> whenBytes;
    whenBytes.reserve(timed.size());
    for (const TimedText &t : timed)
        whenBytes.push_back(t.when.toUtf8());
    std::vector<std::string_view> samples;
    for (size_t i = 0; i < whenBytes.size() && i < 20; ++i)
        samples.emplace_back(whenBytes[i].constData(), size_t(whenBytes[i].size()));
    if (Status s = assembler.resolveTimeFormat(samples, QStringLiteral("<when>"), timed.front().whenLine); !s)
        return s.error();
    return whenBytes;
}

} // namespace

Expected<Track> KmlReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    Q_UNUSED(role);
    ProgressReporter *const progress = options.progress;
    Expected<KmlContent> content = [&] {
        ProgressReporter::Range parsing(progress, 0.0, kParseShare);
        return parseKml(path, progress);
    }();
    if (!content)
        return content.error();
    auto timed = timedPoints(*content, path);
    if (!timed)
        return timed.error();
    TrackAssembler assembler(path, options, report);
    assembler.report().preset = QStringLiteral("kml");
    const auto whenBytes = setUpTime(*timed, assembler);
    if (!whenBytes)
        return whenBytes.error();
    assembler.reserve(timed->size());
    ProgressReporter::Range converting(progress, kParseShare, 1.0);
    for (size_t i = 0; i < timed->size(); ++i) {
        if (!assembler.continueReading(qint64(i), qint64(timed->size())))
            return cancelledError(path);
        assembler.countRow();
        const TimedText &t = (*timed)[i];
        // gx:coord is "lon lat [alt]", a Point's coordinates "lon,lat[,alt]".
        const bool isTrack = i < content->trackPoints.size();
        const KmlPoint p = parseTuple(t.coord, isTrack ? QLatin1Char(' ') : QLatin1Char(','));
        if (!p.valid) {
            assembler.skip(t.whenLine, RowProblem::BadCoordinates,
                { .field = QStringLiteral("lon lat [alt]"), .value = t.coord });
            continue;
        }
        const QByteArray &w = (*whenBytes)[i];
        assembler.add({ .place = t.whenLine,
            .lat = p.lat,
            .lon = p.lon,
            .alt = p.alt,
            .time = RowTime::fromText(std::string_view(w.constData(), size_t(w.size()))) });
    }
    return assembler.finishTrack();
}

Expected<std::vector<Sensor>> KmlReader::readSensors(
    const QString &path, const ReadOptions &options, ReadReport *report)
{
    auto content = parseKml(path, options.progress);
    if (!content)
        return content.error();
    TrackAssembler assembler(path, options.maxBadRowFraction, report);
    assembler.report().preset = QStringLiteral("kml");
    std::vector<Sensor> sensors;
    for (const KmlPlacemark &pm : content->placemarks) {
        if (!pm.hasPoint)
            continue;
        assembler.countRow();
        const KmlPoint p = parseTuple(pm.pointCoordinates, QLatin1Char(','));
        if (!p.valid) {
            assembler.skip(pm.pointLine, RowProblem::BadCoordinates,
                { .field = QStringLiteral("lon,lat[,alt]"), .value = pm.pointCoordinates });
            continue;
        }
        if (!assembler.position(pm.pointLine, p.lat, p.lon))
            continue;
        Sensor s;
        s.name = pm.name.isEmpty() ? QStringLiteral("S%1").arg(sensors.size() + 1) : pm.name;
        s.lat = p.lat;
        s.lon = p.lon;
        s.alt = p.alt;
        sensors.push_back(s);
    }
    if (assembler.report().rowsRead == 0)
        return makeError(QStringLiteral("KML has no Placemark points"), path);
    if (Status s = assembler.checkRows(qint64(sensors.size())); !s)
        return s.error();
    assembler.report().rowsKept = qint64(sensors.size());
    if (options.progress)
        options.progress->finish();
    return sensors;
}

} // namespace skytrace
