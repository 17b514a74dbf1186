#include "io/csvtrackreader.h"

#include "data/timeparser.h"
#include "io/columnmatcher.h"
#include "io/csvreader.h"
#include "io/inputfile.h"
#include "io/numberparser.h"
#include "io/readersetup.h"
#include "io/trackassembler.h"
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

QString cellText(std::string_view cell) { return excerpt(RowFacts::cellText(cell)); }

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
bool checkRagged(TrackAssembler &assembler, qint64 line, int count, int headerCount, FieldAt fieldAt)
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
        assembler.skip(line, RowProblem::RaggedRow, { .count = count, .expected = headerCount });
    return !ragged;
}

// A number cell; records the problem and returns false when the row must be skipped.
template<typename FieldAt>
bool numberCell(TrackAssembler &assembler, const QStringList &header, qint64 line, int column, bool required,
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
        assembler.skip(line, RowProblem::MissingValue, { .field = header.value(column) });
        return false;
    case NumberStatus::Bad:
        break;
    }
    assembler.skip(
        line, RowProblem::BadNumber, { .field = header.value(column), .value = RowFacts::cellText(cell) });
    return false;
}

// The time set-up of a CSV track: the parser in the preset's zone, the format detected from the
// stashed rows (or DJI AirData's own, see DjiAnchor), and what the report says of them.
Status setUpTime(const CsvSession &session, const ColumnLayout &layout, TrackAssembler &assembler)
{
    ReadReport &rep = assembler.report();
    rep.preset = layout.preset;
    rep.delimiter = QLatin1Char(session.csv->delimiter());
    assembler.setUnits(layout.altScale, layout.sigmaScale);
    const QString column = session.header.value(layout.time);
    if (Status s = assembler.setUpTime(column, layout.timezone); !s)
        return s;
    if (layout.djiTime) {
        rep.timeFormat
            = QStringLiteral("dji: datetime(utc) of the first row with a GPS fix + time(millisecond)");
        return Ok {};
    }
    std::vector<std::string_view> samples;
    for (const StashRow &r : session.stash)
        if (int(r.fields.size()) > layout.time)
            samples.emplace_back(r.fields[size_t(layout.time)]);
    if (Status s = assembler.resolveTimeFormat(
            samples, QStringLiteral("time column \"%1\"").arg(column), session.stash.front().line);
        !s)
        return s;
    rep.timezone = localTimesZone(assembler.timeFormat(), samples, assembler.timezone());
    return Ok {};
}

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

    // False when the row has no anchor to be timed by (error says why).
    bool anchor(std::string_view cell, qint64 line, TimeNs rowMs, const QString &path, ReadReport &report)
    {
        TimeParser::CivilTime civil;
        if (!TimeParser::parseIsoLike(cell, civil)) {
            error = makeError(QStringLiteral("DJI AirData: the first row with a GPS fix needs datetime(utc) "
                                             "(got \"%1\"); the absolute time is anchored on it")
                                  .arg(cellText(cell)),
                path, line);
            return false;
        }
        set = true;
        utc = saturatingAdd(
            saturatingMul(civil.localSeconds - (civil.hasZone ? civil.zoneOffsetS : 0), kNsPerSecond),
            civil.nanos);
        ms = rowMs;
        report.timeAnchor = QStringLiteral("line %1: datetime(utc) %2 at time(millisecond) %3")
                                .arg(line)
                                .arg(cellText(cell))
                                .arg(double(rowMs) / double(kNsPerMs), 0, 'f', 0);
        return true;
    }

    TimeNs timeOf(TimeNs rowMs) const
    {
        // Saturated: an absurd time(millisecond) becomes an out-of-range time, refused as such.
        TimeNs sinceAnchor = 0;
        if (__builtin_sub_overflow(rowMs, ms, &sinceAnchor))
            sinceAnchor
                = rowMs > ms ? std::numeric_limits<TimeNs>::max() : std::numeric_limits<TimeNs>::min();
        return saturatingAdd(utc, sinceAnchor);
    }
};

// The CSV adapter of a track: a record's cells into the assembler's steps, in the order their
// problems are reported (ragged, lat, lon, no fix, position, time, alt, σ, sensors).
class CsvTrackRows
{
public:
    CsvTrackRows(const CsvSession &session, const ColumnLayout &layout, TrackAssembler &assembler)
        : m_header(session.header)
        , m_layout(layout)
        , m_assembler(assembler)
        , m_decimalComma(session.csv->delimiter() != ',')
        , m_headerCount(int(session.header.size()))
    { }

    template<typename FieldAt>
    void row(qint64 line, int count, FieldAt fieldAt)
    {
        m_assembler.countRow();
        GeoFix fix;
        fix.sourceLine = line;
        if (!checkRagged(m_assembler, line, count, m_headerCount, fieldAt)
            || !number(line, m_layout.lat, true, fieldAt, fix.lat)
            || !number(line, m_layout.lon, true, fieldAt, fix.lon))
            return;
        if (m_layout.djiNoFixRows && fix.lat == 0.0 && fix.lon == 0.0)
            return m_assembler.dropNoFix(line);
        if (!m_assembler.position(line, fix.lat, fix.lon) || !time(line, fieldAt, fix.t)
            || !number(line, m_layout.alt, false, fieldAt, fix.alt)
            || !number(line, m_layout.sigma, false, fieldAt, fix.sigma) || !m_assembler.fixChecked(line, fix))
            return;
        if ((m_layout.validSensors >= 0 || m_layout.sensorNames >= 0) && !keepDetail(line, fieldAt))
            return;
        m_assembler.keep(fix);
    }

    const std::optional<Error> &djiError() const { return m_dji.error; }
    std::vector<FixDetail> takeDetails() { return std::move(m_details); }

private:
    // An absent optional column (index −1) reads as NaN.
    template<typename FieldAt>
    bool number(qint64 line, int column, bool required, FieldAt fieldAt, double &out)
    {
        if (column < 0)
            return true;
        return numberCell(m_assembler, m_header, line, column, required, m_decimalComma, fieldAt, out);
    }

    template<typename FieldAt>
    bool time(qint64 line, FieldAt fieldAt, TimeNs &t)
    {
        const std::string_view cell = fieldAt(m_layout.time);
        if (!m_layout.djiTime)
            return m_assembler.time(line, RowTime::fromText(cell), t);
        TimeNs ms = 0;
        if (!TimeParser::parseDecimal(cell, kNsPerMs, ms)) {
            m_assembler.skip(line, RowProblem::BadTime,
                { .field = m_header.value(m_layout.time),
                    .value = RowFacts::cellText(cell),
                    .format = QStringLiteral("millisecond") });
            return false;
        }
        if (!m_dji.set
            && (m_dji.error
                || !m_dji.anchor(
                    fieldAt(m_layout.djiDateTime), line, ms, m_assembler.path(), m_assembler.report())))
            return false;
        t = m_dji.timeOf(ms);
        return m_assembler.timeInRange(line, t);
    }

    // The Keysight columns kept per estimate (FixDetail); false when the row must be skipped.
    template<typename FieldAt>
    bool keepDetail(qint64 line, FieldAt fieldAt)
    {
        FixDetail detail;
        detail.sourceLine = line;
        double valid = kNaN;
        if (!number(line, m_layout.validSensors, false, fieldAt, valid))
            return false;
        if (!std::isnan(valid) && !(valid >= 0 && valid <= 1e6 && valid == std::floor(valid))) {
            m_assembler.skip(line, RowProblem::BadSensorCount,
                { .field = m_header.value(m_layout.validSensors), .number = valid });
            return false;
        }
        detail.validSensors = std::isnan(valid) ? -1 : int(valid);
        if (m_layout.sensorNames >= 0) {
            const std::string_view cell = fieldAt(m_layout.sensorNames);
            detail.sensorNames = QString::fromUtf8(cell.data(), qsizetype(cell.size())).trimmed();
            // The same sensors row after row: one shared string (QString is implicitly shared).
            if (detail.sensorNames == m_lastSensorNames)
                detail.sensorNames = m_lastSensorNames;
            else
                m_lastSensorNames = detail.sensorNames;
        }
        if (detail.validSensors >= 0 || !detail.sensorNames.isEmpty())
            m_details.push_back(std::move(detail));
        return true;
    }

    const QStringList &m_header;
    const ColumnLayout &m_layout;
    TrackAssembler &m_assembler;
    const bool m_decimalComma;
    const int m_headerCount;
    DjiAnchor m_dji;
    std::vector<FixDetail> m_details; // in file order, so sorted by line
    QString m_lastSensorNames;
};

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
    auto layout = session.layout(role, options);
    if (!layout)
        return layout.error();
    if (session.stash.empty())
        return session.headerOnly();
    TrackAssembler assembler(path, options, report);
    if (Status s = setUpTime(session, *layout, assembler); !s)
        return s.error();
    assembler.reserve(session.estimatedRows(device->size()));
    CsvTrackRows rows(session, *layout, assembler);
    const Status streamed = session.forEachRow(
        [&rows](qint64 line, int count, auto fieldAt) { rows.row(line, count, fieldAt); });
    if (!streamed)
        return streamed.error();
    if (rows.djiError())
        return *rows.djiError();
    auto track = assembler.finishTrack();
    if (track)
        track->details = rows.takeDetails();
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
    TrackAssembler assembler(path, options.maxBadRowFraction, report);
    ReadReport &rep = assembler.report();
    rep.preset = layout.preset;
    rep.delimiter = QLatin1Char(session.csv->delimiter());
    const bool decimalComma = session.csv->delimiter() != ',';
    const int headerCount = int(session.header.size());
    std::vector<Sensor> sensors;
    const Status streamed = session.forEachRow([&](qint64 line, int count, auto fieldAt) {
        assembler.countRow();
        if (!checkRagged(assembler, line, count, headerCount, fieldAt))
            return;
        Sensor sensor;
        if (!numberCell(assembler, session.header, line, layout.lat, true, decimalComma, fieldAt, sensor.lat)
            || !numberCell(
                assembler, session.header, line, layout.lon, true, decimalComma, fieldAt, sensor.lon)
            || !assembler.position(line, sensor.lat, sensor.lon))
            return;
        if (layout.alt >= 0) {
            if (!numberCell(
                    assembler, session.header, line, layout.alt, false, decimalComma, fieldAt, sensor.alt))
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
    if (Status s = assembler.checkRows(qint64(sensors.size())); !s)
        return s.error();
    rep.rowsKept = qint64(sensors.size());
    return sensors;
}

namespace {

// The first maxRows rows as text: the stash first, then from the stream.
void addPreviewRows(CsvSession &session, int maxRows, CsvPreview &out)
{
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
}

// The detected preset, the column of each role, the time format and zone.
void describeLayout(
    const CsvSession &session, const ColumnLayout &layout, const ReadOptions &options, CsvPreview &out)
{
    out.preset = layout.preset;
    out.timezone = effectiveTimezone(options, layout.timezone);
    for (const QString &role : ColumnMatcher::roleNames()) {
        const int index = ColumnMatcher::roleColumn(layout, role);
        if (index >= 0)
            out.columns.insert(role, session.header.value(index));
    }
    if (layout.djiTime) {
        out.timeFormat = QStringLiteral("dji");
        out.timezone.clear(); // datetime(utc)
        return;
    }
    if (layout.time < 0) {
        out.timezone.clear(); // no times
        return;
    }
    std::vector<std::string_view> samples;
    for (const StashRow &r : session.stash)
        if (int(r.fields.size()) > layout.time)
            samples.emplace_back(r.fields[size_t(layout.time)]);
    if (const auto format = TimeParser::detectFormat(samples)) {
        out.timeFormat = TimeParser::formatName(*format);
        out.timezone = localTimesZone(*format, samples, out.timezone); // empty for absolute times
    } else if (!samples.empty()) {
        out.problem = QStringLiteral("time format of column \"%1\" not recognised")
                          .arg(session.header.value(layout.time));
    }
}

} // namespace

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
    addPreviewRows(session, maxRows, out);
    out.headerless = session.headerless;
    auto layout = ColumnMatcher::match(session.head(), role, options.columns, options.columnIndices);
    if (!layout)
        out.problem = layout.error().message;
    else
        describeLayout(session, *layout, options, out);
    return out;
}

} // namespace skytrace
