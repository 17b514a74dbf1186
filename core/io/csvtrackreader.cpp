#include "io/csvtrackreader.h"

#include "data/timeparser.h"
#include "io/columnmatcher.h"
#include "io/csvreader.h"
#include "io/fixcollector.h"
#include "io/inputfile.h"
#include "io/numberparser.h"
#include "io/readersetup.h"
#include "util/oneline.h"

#include <QFile>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace skytrace {

namespace {

// Rows kept in memory before streaming: the time format is detected from them.
constexpr int kStashRows = 20;

struct StashRow
{
    qint64 line = 0;
    std::vector<std::string> fields;
};

QString cellText(std::string_view cell)
{
    // Only the start of a huge cell is decoded: the message quotes 40 characters of it.
    return excerpt(QString::fromUtf8(cell.data(), qsizetype(std::min<size_t>(cell.size(), 400))));
}

bool isBlankRecord(const CsvReader &csv)
{
    if (csv.size() != 1 || csv.isQuoted(0))
        return false;
    for (char c : csv.field(0))
        if (c != ' ' && c != '\t')
            return false;
    return true;
}

char delimiterFromOption(const QString &option)
{
    const QString d = option.trimmed().toLower();
    if (d.isEmpty() || d == QLatin1String("auto"))
        return 0;
    if (d == QLatin1String("tab") || d == QLatin1String("\\t") || option == QLatin1String("\t"))
        return '\t';
    if (d == QLatin1String("comma"))
        return ',';
    if (d == QLatin1String("semicolon"))
        return ';';
    if (d == QLatin1String("pipe"))
        return '|';
    return d.size() == 1 && d[0].unicode() < 128 ? char(d[0].unicode()) : 0;
}

// Opening, header, column layout and the first rows: shared by tracks, sensors and the preview.
struct CsvSession
{
    QString path;
    std::unique_ptr<CsvReader> csv;
    QStringList header; // for a file without a header ColumnMatcher::indexName(i)
    qint64 headerLine = 0; // the first line (the first data row's when there is no header)
    bool headerless = false;
    QStringList firstRow; // the first data row when headerless
    std::vector<StashRow> stash;
    bool ended = false; // the stash holds every row

    Status open(QIODevice *device, const ReadOptions &options)
    {
        csv = std::make_unique<CsvReader>(device);
        csv->setProgress(options.progress);
        if (Status s = csv->start(delimiterFromOption(options.delimiter)); !s) {
            Error e = s.error();
            e.file = path;
            return e;
        }
        if (!csv->next()) {
            if (csv->error())
                return withFile(*csv->error());
            return makeError(QStringLiteral("the file is empty (no header, no data)"), path);
        }
        headerLine = csv->line();
        StashRow first;
        first.line = csv->line();
        for (int i = 0; i < csv->size(); ++i) {
            header << QString::fromUtf8(csv->field(i).data(), qsizetype(csv->field(i).size())).trimmed();
            first.fields.emplace_back(csv->field(i));
        }
        // No header (the AERPAW vehicle log, any file of numbers): the first row is data, and the
        // columns have only their positions for names.
        headerless = options.header ? !*options.header : ColumnMatcher::looksLikeData(header);
        if (headerless) {
            firstRow = header;
            header.clear();
            for (qsizetype i = 0; i < firstRow.size(); ++i)
                header << ColumnMatcher::indexName(int(i));
            stash.push_back(std::move(first));
        }
        while (int(stash.size()) < kStashRows) {
            if (!csv->next()) {
                if (csv->error())
                    return withFile(*csv->error());
                ended = true;
                break;
            }
            if (isBlankRecord(*csv))
                continue;
            StashRow row;
            row.line = csv->line();
            row.fields.reserve(size_t(csv->size()));
            for (int i = 0; i < csv->size(); ++i)
                row.fields.emplace_back(csv->field(i));
            stash.push_back(std::move(row));
        }
        return Ok {};
    }

    CsvHead head() const { return { header, headerless, firstRow }; }

    // The layout of the columns, with the file and the header's line in the Error.
    Expected<ColumnLayout> layout(InputRole role, const ReadOptions &options) const
    {
        auto layoutOr = ColumnMatcher::match(head(), role, options.columns, options.columnIndices);
        if (!layoutOr) {
            Error e = layoutOr.error();
            e.file = path;
            e.line = headerLine;
            return e;
        }
        return layoutOr;
    }

    Error withFile(Error e) const
    {
        e.file = path;
        return e;
    }

    Error headerOnly() const
    {
        return makeError(QStringLiteral("only a header, no data rows"), path, headerLine);
    }

    // Calls row(line, count, fieldAt) for every data row: the stash first, then the stream.
    template<typename RowFunction>
    Status forEachRow(RowFunction &&row)
    {
        for (const StashRow &r : stash) {
            row(r.line, int(r.fields.size()), [&r](int i) { return std::string_view(r.fields[size_t(i)]); });
        }
        if (ended)
            return Ok {};
        CsvReader &reader = *csv;
        const auto fieldAt = [&reader](int i) { return reader.field(i); };
        while (reader.next()) {
            if (isBlankRecord(reader))
                continue;
            row(reader.line(), reader.size(), fieldAt);
        }
        if (reader.error())
            return withFile(*reader.error());
        return Ok {};
    }

    size_t estimatedRows(qint64 deviceSize) const
    {
        if (stash.empty() || deviceSize <= 0)
            return stash.size();
        const double perRow = double(csv->bytesConsumed()) / double(stash.size() + 1);
        return size_t(double(deviceSize) / std::max(perRow, 8.0) * 1.05) + 16;
    }
};

// The zone times of `format` are read in when they carry none of their own (ReadReport::timezone):
// `zone` for dates and times of day without a zone, empty for absolute times (epoch, relative, ISO
// with Z or an offset; judged by the first sample that parses).
QString localTimesZone(TimeFormat format, const std::vector<std::string_view> &samples, const QString &zone)
{
    if (format != TimeFormat::Iso && format != TimeFormat::DateTime && format != TimeFormat::Hms)
        return {};
    for (const std::string_view sample : samples) {
        TimeParser::CivilTime civil;
        if (TimeParser::parseIsoLike(sample, civil))
            return civil.hasZone ? QString() : zone;
        if (TimeParser::parseHms(sample, civil))
            return zone;
    }
    return zone;
}

// Ragged = fewer fields than the header, or more with a non-empty extra one.
template<typename FieldAt>
bool checkRagged(FixCollector &collector, qint64 line, int count, int headerCount, FieldAt fieldAt)
{
    bool ragged = count < headerCount;
    for (int i = headerCount; i < count && !ragged; ++i) {
        for (char c : fieldAt(i))
            if (c != ' ' && c != '\t') {
                ragged = true;
                break;
            }
    }
    if (ragged)
        collector.skipRow(line, QStringLiteral("ragged row"),
            QStringLiteral("%1 fields, the header has %2").arg(count).arg(headerCount));
    return !ragged;
}

// A number cell; records the problem and returns false when the row must be skipped.
template<typename FieldAt>
bool numberCell(FixCollector &collector, const QStringList &header, qint64 line, int column, bool required,
    bool decimalComma, FieldAt fieldAt, double &out)
{
    const std::string_view cell = fieldAt(column);
    switch (parseNumber(cell, decimalComma, out)) {
    case NumberStatus::Ok:
        return true;
    case NumberStatus::Missing:
        out = kNaN;
        if (!required)
            return true;
        collector.skipRow(
            line, QStringLiteral("missing value"), QStringLiteral("%1 is empty").arg(header.value(column)));
        return false;
    case NumberStatus::Bad:
        break;
    }
    collector.skipRow(line, QStringLiteral("bad number"),
        QStringLiteral("%1 \"%2\" is not a number").arg(header.value(column), cellText(cell)));
    return false;
}

} // namespace

Expected<Track> CsvTrackReader::readTrack(
    const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(file.errorString()), path);
    return readTrack(&file, path, role, options, report);
}

Expected<Track> CsvTrackReader::readTrack(
    QIODevice *device, const QString &path, InputRole role, const ReadOptions &options, ReadReport *report)
{
    CsvSession session;
    session.path = path;
    if (Status s = session.open(device, options); !s)
        return s.error();
    auto layoutOr = session.layout(role, options);
    if (!layoutOr)
        return layoutOr.error();
    const ColumnLayout layout = *layoutOr;
    if (session.stash.empty())
        return session.headerOnly();

    FixCollector collector(path, options.maxBadRowFraction, report);
    ReadReport &rep = collector.report();
    rep.preset = layout.preset;
    rep.delimiter = QLatin1Char(session.csv->delimiter());
    const bool decimalComma = session.csv->delimiter() != ',';
    const int headerCount = int(session.header.size());

    const QString zone = effectiveTimezone(options, layout.timezone);
    auto parserOr = makeTimeParser(options, path, layout.timezone);
    if (!parserOr)
        return parserOr.error();
    TimeParser parser = std::move(parserOr).value();
    // DJI AirData (DESIGN §2): absolute time = datetime(utc) of the first row WITH a GPS fix +
    // (time(millisecond) − that row's time(millisecond)). datetime(utc) is truncated to the second
    // and, before the first fix, runs on another clock: anchoring on the log's first row put the
    // shared air-2s log 0.6 s behind AirData's own GPX of the same flight. The anchor is found while
    // streaming (the first fix may be thousands of rows in), so rows are timed relative to it.
    struct DjiAnchor
    {
        bool set = false;
        TimeNs utc = 0; // datetime(utc) of the anchor row
        TimeNs ms = 0; // its time(millisecond), in ns
        std::optional<Error> error;
    } dji;
    if (layout.djiTime) {
        rep.timeFormat
            = QStringLiteral("dji: datetime(utc) of the first row with a GPS fix + time(millisecond)");
    } else {
        std::vector<std::string_view> samples;
        for (const StashRow &r : session.stash)
            if (int(r.fields.size()) > layout.time)
                samples.emplace_back(r.fields[size_t(layout.time)]);
        if (Status s = parser.resolve(samples); !s)
            return makeError(QStringLiteral("time column \"%1\": %2 (first value \"%3\")")
                                 .arg(session.header.value(layout.time), s.error().message,
                                     cellText(samples.empty() ? std::string_view() : samples.front())),
                path, session.stash.front().line);
        rep.timeFormat = TimeParser::formatName(parser.format());
        rep.timezone = localTimesZone(parser.format(), samples, zone);
    }

    collector.reserve(session.estimatedRows(device->size()));
    const QString timeFormatName = TimeParser::formatName(parser.format());
    DayRollover rollover; // times of day that pass midnight (TimeParser::parseInSequence)
    std::vector<FixDetail> details; // in file order, so sorted by line
    QString lastSensorNames;
    const Status streamed = session.forEachRow([&](qint64 line, int count, auto fieldAt) {
        collector.countRow();
        if (!checkRagged(collector, line, count, headerCount, fieldAt))
            return;
        GeoFix fix;
        fix.sourceLine = line;
        if (!numberCell(collector, session.header, line, layout.lat, true, decimalComma, fieldAt, fix.lat)
            || !numberCell(collector, session.header, line, layout.lon, true, decimalComma, fieldAt, fix.lon))
            return;
        if (layout.djiNoFixRows && fix.lat == 0.0 && fix.lon == 0.0) {
            collector.dropNoFix(line);
            return;
        }
        if (!collector.checkPosition(line, fix.lat, fix.lon))
            return;
        const std::string_view timeCell = fieldAt(layout.time);
        bool timeOk = false;
        if (layout.djiTime) {
            TimeNs ms = 0;
            timeOk = TimeParser::parseDecimal(timeCell, kNsPerMs, ms);
            if (timeOk && !dji.set) {
                if (dji.error)
                    return;
                const std::string_view cell = fieldAt(layout.djiDateTime);
                TimeParser::CivilTime civil;
                if (!TimeParser::parseIsoLike(cell, civil)) {
                    dji.error = makeError(
                        QStringLiteral("DJI AirData: the first row with a GPS fix needs datetime(utc) "
                                       "(got \"%1\"); the absolute time is anchored on it")
                            .arg(cellText(cell)),
                        path, line);
                    return;
                }
                dji.set = true;
                dji.utc = saturatingAdd(
                    saturatingMul(civil.localSeconds - (civil.hasZone ? civil.zoneOffsetS : 0), kNsPerSecond),
                    civil.nanos);
                dji.ms = ms;
                rep.timeAnchor = QStringLiteral("line %1: datetime(utc) %2 at time(millisecond) %3")
                                     .arg(line)
                                     .arg(cellText(cell))
                                     .arg(double(ms) / double(kNsPerMs), 0, 'f', 0);
            }
            // Saturated: an absurd time(millisecond) becomes an out-of-range time, refused below.
            TimeNs sinceAnchor = 0;
            if (__builtin_sub_overflow(ms, dji.ms, &sinceAnchor))
                sinceAnchor
                    = ms > dji.ms ? std::numeric_limits<TimeNs>::max() : std::numeric_limits<TimeNs>::min();
            fix.t = saturatingAdd(dji.utc, sinceAnchor);
        } else {
            const int day = parser.sequenceDay();
            timeOk = parser.parseInSequence(timeCell, fix.t);
            if (parser.sequenceDay() > day && rollover.at == 0)
                rollover = { line, parser.sequenceDay() };
        }
        if (!timeOk && !layout.djiTime && parser.isInDstGap(timeCell)) {
            collector.skipRow(line, QStringLiteral("local time in a daylight-saving gap"),
                QStringLiteral("%1 \"%2\" does not exist in %3 (the clocks skip it)")
                    .arg(session.header.value(layout.time), cellText(timeCell), oneLine(zone, 60)));
            return;
        }
        if (!timeOk) {
            collector.skipRow(line, QStringLiteral("bad time"),
                QStringLiteral("%1 \"%2\" does not parse as a time (format %3)")
                    .arg(session.header.value(layout.time), cellText(timeCell),
                        layout.djiTime ? QStringLiteral("millisecond") : timeFormatName));
            return;
        }
        if (!collector.checkTime(line, fix.t))
            return;
        if (layout.alt >= 0) {
            if (!numberCell(
                    collector, session.header, line, layout.alt, false, decimalComma, fieldAt, fix.alt))
                return;
            fix.alt *= layout.altScale;
        }
        if (layout.sigma >= 0) {
            if (!numberCell(
                    collector, session.header, line, layout.sigma, false, decimalComma, fieldAt, fix.sigma))
                return;
            fix.sigma *= layout.sigmaScale;
            if (!collector.checkSigma(line, fix.sigma))
                return;
        }
        if (layout.validSensors >= 0 || layout.sensorNames >= 0) {
            FixDetail detail;
            detail.sourceLine = line;
            if (layout.validSensors >= 0) {
                double valid = kNaN;
                if (!numberCell(collector, session.header, line, layout.validSensors, false, decimalComma,
                        fieldAt, valid))
                    return;
                if (!std::isnan(valid) && !(valid >= 0 && valid <= 1e6 && valid == std::floor(valid))) {
                    collector.skipRow(line, QStringLiteral("bad sensor count"),
                        QStringLiteral("%1 %2 is not a number of sensors")
                            .arg(session.header.value(layout.validSensors))
                            .arg(valid));
                    return;
                }
                detail.validSensors = std::isnan(valid) ? -1 : int(valid);
            }
            if (layout.sensorNames >= 0) {
                const std::string_view cell = fieldAt(layout.sensorNames);
                detail.sensorNames = QString::fromUtf8(cell.data(), qsizetype(cell.size())).trimmed();
                // The same sensors row after row: one shared string (QString is implicitly shared).
                if (detail.sensorNames == lastSensorNames)
                    detail.sensorNames = lastSensorNames;
                else
                    lastSensorNames = detail.sensorNames;
            }
            if (detail.validSensors >= 0 || !detail.sensorNames.isEmpty())
                details.push_back(std::move(detail));
        }
        collector.add(fix);
    });
    if (!streamed)
        return streamed.error();
    if (dji.error)
        return *dji.error;
    rollover.note(collector, options.date, QStringLiteral("line %1").arg(rollover.at));
    auto track = collector.finishTrack();
    if (track)
        track->details = std::move(details);
    return track;
}

Expected<std::vector<Sensor>> CsvTrackReader::readSensors(
    const QString &path, const ReadOptions &options, ReadReport *report)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(file.errorString()), path);
    return readSensors(&file, path, options, report);
}

Expected<std::vector<Sensor>> CsvTrackReader::readSensors(
    QIODevice *device, const QString &path, const ReadOptions &options, ReadReport *report)
{
    CsvSession session;
    session.path = path;
    if (Status s = session.open(device, options); !s)
        return s.error();
    auto layoutOr = session.layout(InputRole::Sensors, options);
    if (!layoutOr)
        return layoutOr.error();
    const ColumnLayout layout = *layoutOr;
    if (session.stash.empty())
        return session.headerOnly();
    FixCollector collector(path, options.maxBadRowFraction, report);
    ReadReport &rep = collector.report();
    rep.preset = layout.preset;
    rep.delimiter = QLatin1Char(session.csv->delimiter());
    const bool decimalComma = session.csv->delimiter() != ',';
    const int headerCount = int(session.header.size());
    std::vector<Sensor> sensors;
    const Status streamed = session.forEachRow([&](qint64 line, int count, auto fieldAt) {
        collector.countRow();
        if (!checkRagged(collector, line, count, headerCount, fieldAt))
            return;
        Sensor sensor;
        if (!numberCell(collector, session.header, line, layout.lat, true, decimalComma, fieldAt, sensor.lat)
            || !numberCell(
                collector, session.header, line, layout.lon, true, decimalComma, fieldAt, sensor.lon)
            || !collector.checkPosition(line, sensor.lat, sensor.lon))
            return;
        if (layout.alt >= 0) {
            if (!numberCell(
                    collector, session.header, line, layout.alt, false, decimalComma, fieldAt, sensor.alt))
                return;
            sensor.alt *= layout.altScale;
        }
        if (layout.name >= 0) {
            const std::string_view cell = fieldAt(layout.name);
            sensor.name = QString::fromUtf8(cell.data(), qsizetype(cell.size())).trimmed();
        }
        if (sensor.name.isEmpty())
            sensor.name = QStringLiteral("S%1").arg(sensors.size() + 1);
        sensors.push_back(sensor);
    });
    if (!streamed)
        return streamed.error();
    if (Status s = collector.checkRows(qint64(sensors.size())); !s)
        return s.error();
    rep.rowsKept = qint64(sensors.size());
    return sensors;
}

Expected<CsvPreview> CsvTrackReader::preview(
    const QString &path, int maxRows, InputRole role, const ReadOptions &options)
{
    if (Status s = checkInputFile(path); !s)
        return s.error();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(QStringLiteral("cannot open: %1").arg(file.errorString()), path);
    CsvSession session;
    session.path = path;
    if (Status s = session.open(&file, options); !s)
        return s.error();
    CsvPreview out;
    out.delimiter = QLatin1Char(session.csv->delimiter());
    out.header = session.header;
    auto addRow = [&out](qint64 line, const std::vector<std::string> &fields) {
        QStringList row;
        for (const std::string &f : fields)
            row << QString::fromStdString(f);
        out.rows << row;
        out.lines << line;
    };
    for (const StashRow &r : session.stash) {
        if (out.rows.size() >= maxRows)
            break;
        addRow(r.line, r.fields);
    }
    while (!session.ended && out.rows.size() < maxRows && session.csv->next()) {
        if (isBlankRecord(*session.csv))
            continue;
        std::vector<std::string> fields;
        for (int i = 0; i < session.csv->size(); ++i)
            fields.emplace_back(session.csv->field(i));
        addRow(session.csv->line(), fields);
    }
    out.headerless = session.headerless;
    auto layout = ColumnMatcher::match(session.head(), role, options.columns, options.columnIndices);
    if (!layout) {
        out.problem = layout.error().message;
        return out;
    }
    out.preset = layout->preset;
    out.timezone = effectiveTimezone(options, layout->timezone);
    auto roleColumn = [&](const char *role, int index) {
        if (index >= 0)
            out.columns.insert(QLatin1String(role), session.header.value(index));
    };
    roleColumn("time", layout->time);
    roleColumn("lat", layout->lat);
    roleColumn("lon", layout->lon);
    roleColumn("alt", layout->alt);
    roleColumn("sigma", layout->sigma);
    roleColumn("name", layout->name);
    roleColumn("valid_sensors", layout->validSensors);
    roleColumn("sensor_names", layout->sensorNames);
    if (layout->djiTime) {
        out.timeFormat = QStringLiteral("dji");
        out.timezone.clear(); // datetime(utc)
    } else if (layout->time >= 0) {
        std::vector<std::string_view> samples;
        for (const StashRow &r : session.stash)
            if (int(r.fields.size()) > layout->time)
                samples.emplace_back(r.fields[size_t(layout->time)]);
        if (const auto format = TimeParser::detectFormat(samples)) {
            out.timeFormat = TimeParser::formatName(*format);
            out.timezone = localTimesZone(*format, samples, out.timezone); // empty for absolute times
        } else if (!samples.empty()) {
            out.problem = QStringLiteral("time format of column \"%1\" not recognised")
                              .arg(session.header.value(layout->time));
        }
    } else {
        out.timezone.clear(); // no times
    }
    return out;
}

} // namespace skytrace
