#include "io/kmlreader.h"

#include "data/timeparser.h"
#include "io/fixcollector.h"
#include "io/inputfile.h"
#include "io/numberparser.h"
#include "io/readersetup.h"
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

Expected<KmlContent> parseKml(const QString &path, ProgressReporter *progress)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(file.errorString()), path);
    QXmlStreamReader xml(&file);
    KmlContent content;
    std::vector<QString> stack;
    KmlPlacemark *placemark = nullptr;
    bool sawKml = false;
    size_t trackStart = 0, coordIndex = 0;
    qint64 trackLine = 0;
    const qint64 fileSize = file.size();
    qint64 tokens = 0;
    while (!xml.atEnd()) {
        if (progress && ++tokens % kProgressEvery == 0) {
            if (fileSize > 0)
                progress->report(double(file.pos()) / double(fileSize));
            if (progress->isCancelled())
                return cancelledError(path);
        }
        const QXmlStreamReader::TokenType token = xml.readNext();
        if (token == QXmlStreamReader::StartElement) {
            const QString name = xml.name().toString();
            const QString parent = stack.empty() ? QString() : stack.back();
            const qint64 line = xml.lineNumber();
            if (stack.empty()) {
                if (name != QLatin1String("kml"))
                    return makeError(
                        QStringLiteral("not a KML document (root element <%1>)").arg(name), path, line);
                sawKml = true;
            }
            if (name == QLatin1String("Placemark")) {
                content.placemarks.emplace_back();
                placemark = &content.placemarks.back();
                placemark->line = line;
            } else if (name == QLatin1String("name") && parent == QLatin1String("Placemark") && placemark) {
                placemark->name = xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
                continue;
            } else if (name == QLatin1String("coordinates") && parent == QLatin1String("Point")
                && placemark) {
                placemark->hasPoint = true;
                placemark->pointLine = line;
                placemark->pointCoordinates = xml.readElementText();
                continue;
            } else if (name == QLatin1String("LineString")) {
                if (content.lineStrings++ == 0)
                    content.firstLineStringLine = line;
            } else if (name == QLatin1String("when") && parent == QLatin1String("Track")) {
                TimedText t;
                t.when = xml.readElementText().trimmed();
                t.whenLine = line;
                content.trackPoints.push_back(t);
                continue;
            } else if (name == QLatin1String("when") && parent == QLatin1String("TimeStamp") && placemark) {
                placemark->timeStamp = xml.readElementText().trimmed();
                placemark->timeStampLine = line;
                continue;
            } else if (name == QLatin1String("coord") && parent == QLatin1String("Track")) {
                // The <gx:coord> elements follow the <when> elements of their track, in the same order.
                if (coordIndex >= content.trackPoints.size())
                    return makeError(
                        QStringLiteral("gx:Track has more <gx:coord> than <when> elements"), path, line);
                content.trackPoints[coordIndex++].coord = xml.readElementText();
                continue;
            } else if (name == QLatin1String("Track")) {
                trackStart = coordIndex = content.trackPoints.size();
                trackLine = line;
            }
            stack.push_back(name);
        } else if (token == QXmlStreamReader::EndElement) {
            if (!stack.empty()) {
                if (stack.back() == QLatin1String("Placemark"))
                    placemark = nullptr;
                if (stack.back() == QLatin1String("Track") && coordIndex != content.trackPoints.size())
                    return makeError(QStringLiteral("gx:Track has %1 <when> but %2 <gx:coord> elements")
                                         .arg(content.trackPoints.size() - trackStart)
                                         .arg(coordIndex - trackStart),
                        path, trackLine);
                stack.pop_back();
            }
        }
    }
    if (xml.hasError())
        return makeError(
            QStringLiteral("not valid KML/XML: %1").arg(xml.errorString()), path, xml.lineNumber());
    if (!sawKml)
        return makeError(QStringLiteral("the file is empty (no KML document)"), path);
    return content;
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
    std::vector<TimedText> timed = content->trackPoints;
    for (const KmlPlacemark &p : content->placemarks)
        if (p.hasPoint && !p.timeStamp.isEmpty())
            timed.push_back({ p.timeStamp, p.timeStampLine, p.pointCoordinates });
    if (timed.empty()) {
        if (content->lineStrings > 0)
            return makeError(
                QStringLiteral("KML has no timestamps (LineString); export a gx:Track or use CSV/GPX"), path,
                content->firstLineStringLine);
        return makeError(
            QStringLiteral("KML has no timed positions (no gx:Track, no Placemark with a TimeStamp)"), path);
    }

    auto parserOr = makeTimeParser(options, path);
    if (!parserOr)
        return parserOr.error();
    TimeParser parser = std::move(parserOr).value();
    std::vector<QByteArray> whenBytes;
    whenBytes.reserve(timed.size());
    for (const TimedText &t : timed)
        whenBytes.push_back(t.when.toUtf8());
    std::vector<std::string_view> samples;
    for (size_t i = 0; i < whenBytes.size() && i < 20; ++i)
        samples.emplace_back(whenBytes[i].constData(), size_t(whenBytes[i].size()));
    if (Status s = parser.resolve(samples); !s)
        return makeError(QStringLiteral("<when>: %1 (first value \"%2\")")
                             .arg(s.error().message, excerpt(timed.front().when)),
            path, timed.front().whenLine);

    FixCollector collector(path, options.maxBadRowFraction, report);
    collector.report().preset = QStringLiteral("kml");
    collector.report().timeFormat = TimeParser::formatName(parser.format());
    collector.reserve(timed.size());
    ProgressReporter::Range converting(progress, kParseShare, 1.0);
    for (size_t i = 0; i < timed.size(); ++i) {
        if (progress && i % kProgressEvery == 0 && i > 0) {
            progress->report(double(i) / double(timed.size()));
            if (progress->isCancelled())
                return cancelledError(path);
        }
        const TimedText &t = timed[i];
        collector.countRow();
        const bool isTrack = i < content->trackPoints.size();
        const KmlPoint p = parseTuple(t.coord, isTrack ? QLatin1Char(' ') : QLatin1Char(','));
        if (!p.valid) {
            collector.skipRow(t.whenLine, QStringLiteral("bad number"),
                QStringLiteral("coordinates \"%1\" are not lon lat [alt]")
                    .arg(excerpt(t.coord.simplified())));
            continue;
        }
        if (!collector.checkPosition(t.whenLine, p.lat, p.lon))
            continue;
        GeoFix fix;
        fix.lat = p.lat;
        fix.lon = p.lon;
        fix.alt = p.alt;
        fix.sourceLine = t.whenLine;
        const QByteArray &w = whenBytes[i];
        const std::string_view whenText(w.constData(), size_t(w.size()));
        if (!parser.parse(whenText, fix.t)) {
            if (parser.isInDstGap(whenText)) {
                collector.skipRow(t.whenLine, QStringLiteral("local time in a daylight-saving gap"),
                    QStringLiteral("<when> \"%1\" does not exist in %2 (the clocks skip it)")
                        .arg(excerpt(t.when), oneLine(effectiveTimezone(options), 60)));
                continue;
            }
            collector.skipRow(t.whenLine, QStringLiteral("bad time"),
                QStringLiteral("<when> \"%1\" is not a time").arg(excerpt(t.when)));
            continue;
        }
        if (!collector.checkTime(t.whenLine, fix.t))
            continue;
        collector.add(fix);
    }
    if (progress)
        progress->finish();
    return collector.finishTrack();
}

Expected<std::vector<Sensor>> KmlReader::readSensors(
    const QString &path, const ReadOptions &options, ReadReport *report)
{
    auto content = parseKml(path, options.progress);
    if (!content)
        return content.error();
    FixCollector collector(path, options.maxBadRowFraction, report);
    collector.report().preset = QStringLiteral("kml");
    std::vector<Sensor> sensors;
    for (const KmlPlacemark &pm : content->placemarks) {
        if (!pm.hasPoint)
            continue;
        collector.countRow();
        const KmlPoint p = parseTuple(pm.pointCoordinates, QLatin1Char(','));
        if (!p.valid) {
            collector.skipRow(pm.pointLine, QStringLiteral("bad number"),
                QStringLiteral("coordinates \"%1\" are not lon,lat[,alt]")
                    .arg(excerpt(pm.pointCoordinates.simplified())));
            continue;
        }
        if (!collector.checkPosition(pm.pointLine, p.lat, p.lon))
            continue;
        Sensor s;
        s.name = pm.name.isEmpty() ? QStringLiteral("S%1").arg(sensors.size() + 1) : pm.name;
        s.lat = p.lat;
        s.lon = p.lon;
        s.alt = p.alt;
        sensors.push_back(s);
    }
    if (collector.report().rowsRead == 0)
        return makeError(QStringLiteral("KML has no Placemark points"), path);
    if (Status s = collector.checkRows(qint64(sensors.size())); !s)
        return s.error();
    collector.report().rowsKept = qint64(sensors.size());
    if (options.progress)
        options.progress->finish();
    return sensors;
}

} // namespace skytrace
