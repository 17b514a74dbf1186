#include "io/trackassembler.h"

#include "io/readersetup.h"
#include "util/oneline.h"
#include "util/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace skytrace {

namespace {

// Progress and cancel every kProgressEvery rows.
constexpr qint64 kProgressEvery = 4096;

} // namespace

double metresPerUnit(const QString &unit)
{
    if (unit == QLatin1String("feet") || unit == QLatin1String("ft") || unit == QLatin1String("foot"))
        return 0.3048;
    if (unit == QLatin1String("km"))
        return 1000.0;
    return 1.0;
}

double sigmaPerValue(const QString &name, const QString &unit)
{
    // A CEP holds the circular error probable: its σ is CEP / √(2 ln 2).
    const bool cep = name == QLatin1String("cep") || name == QLatin1String("cep_m");
    return metresPerUnit(unit) / (cep ? kCepPerSigma : 1.0);
}

TrackAssembler::TrackAssembler(QString path, const ReadOptions &options, ReadReport *report)
    : m_path(std::move(path))
    , m_options(options)
    , m_report(report ? report : &m_ownReport)
{ }

TrackAssembler::TrackAssembler(QString path, double maxBadFraction, ReadReport *report)
    : m_path(std::move(path))
    , m_report(report ? report : &m_ownReport)
{
    m_options.maxBadRowFraction = maxBadFraction;
}

void TrackAssembler::reserve(size_t n)
{
    // A hint from the reader's estimate: bounded, and never a reason to fail (the vector grows on
    // demand when a file really holds more).
    try {
        m_fixes.reserve(std::min(n, kMaxReservedFixes));
    } catch (const std::bad_alloc &) {
        return;
    }
#ifdef __linux__
    // A million fixes are ~48 MB of fresh memory: with 4 KiB pages the first-touch page faults cost
    // more than the parsing. Ask for transparent huge pages (a hint; harmless when unavailable).
    const size_t bytes = m_fixes.capacity() * sizeof(GeoFix);
    constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
    if (bytes >= 4 * kHugePage) {
        const auto start = reinterpret_cast<std::uintptr_t>(m_fixes.data());
        const std::uintptr_t begin = (start + kHugePage - 1) & ~(kHugePage - 1);
        const std::uintptr_t end = (start + bytes) & ~(kHugePage - 1);
        if (end > begin)
            madvise(reinterpret_cast<void *>(begin), end - begin, MADV_HUGEPAGE);
    }
#endif
}

Status TrackAssembler::setUpTime(const QString &timeField, const QString &formatZone)
{
    auto parser = makeTimeParser(m_options, m_path, formatZone);
    if (!parser)
        return parser.error();
    m_parser.emplace(std::move(parser).value());
    m_timeField = timeField;
    m_zone = effectiveTimezone(m_options, formatZone);
    m_timeFormatName = TimeParser::formatName(m_parser->format());
    return Ok {};
}

Status TrackAssembler::resolveTimeFormat(
    const std::vector<std::string_view> &samples, const QString &subject, qint64 line)
{
    if (Status s = m_parser->resolve(samples); !s)
        return makeError(
            QStringLiteral("%1: %2 (first value \"%3\")")
                .arg(subject, s.error().message,
                    excerpt(RowFacts::cellText(samples.empty() ? std::string_view() : samples.front()))),
            m_path, line);
    setTimeFormatName(TimeParser::formatName(m_parser->format()));
    return Ok {};
}

void TrackAssembler::setTimeFormatName(const QString &name)
{
    m_timeFormatName = name;
    m_report->timeFormat = name;
}

TimeFormat TrackAssembler::timeFormat() const noexcept
{
    return m_parser ? m_parser->format() : TimeFormat::Auto;
}

bool TrackAssembler::continueReading(qint64 done, qint64 total)
{
    ProgressReporter *const progress = m_options.progress;
    if (!progress || done % kProgressEvery != 0 || done == 0)
        return true;
    if (total > 0)
        progress->report(double(done) / double(total));
    return !progress->isCancelled();
}

bool TrackAssembler::add(const SourceRow &row)
{
    if (!position(row.place, row.lat, row.lon))
        return false;
    GeoFix fix;
    fix.lat = row.lat;
    fix.lon = row.lon;
    fix.alt = row.alt;
    fix.sigma = row.sigma;
    fix.sourceLine = row.place.sourceLine();
    if (!time(row.place, row.time, fix.t) || !fixChecked(row.place, fix))
        return false;
    keep(fix);
    return true;
}

bool TrackAssembler::positionProblem(const RowPlace &place, double lat, double lon)
{
    RowFacts facts;
    if (!std::isfinite(lat) || !std::isfinite(lon)) {
        skip(place, RowProblem::CoordinatesNotNumbers);
    } else if (!(lat >= -90.0 && lat <= 90.0)) {
        facts.number = lat;
        skip(place, RowProblem::LatitudeOutOfRange, facts);
    } else {
        facts.number = lon;
        skip(place, RowProblem::LongitudeOutOfRange, facts);
    }
    return false;
}

bool TrackAssembler::time(const RowPlace &place, const RowTime &time, TimeNs &out)
{
    switch (time.kind) {
    case RowTime::Kind::Text:
        if (!textTime(place, time.text, out))
            return false;
        break;
    case RowTime::Kind::Civil:
        if (!m_parser->toUtc(time.civil, out)) {
            // A local time the clocks skip is no time.
            skip(place, RowProblem::TimeInDstGap,
                { .field = m_timeField, .value = RowFacts::cellText(time.text), .zone = m_zone });
            return false;
        }
        break;
    case RowTime::Kind::Utc:
        out = time.utc;
        break;
    case RowTime::Kind::Missing:
        return badTime(place, time.text);
    }
    return timeInRange(place, out);
}

bool TrackAssembler::textTime(const RowPlace &place, std::string_view text, TimeNs &out)
{
    const int day = m_parser->sequenceDay();
    if (m_parser->parseInSequence(text, out)) {
        if (m_parser->sequenceDay() > day && m_rolloverDay == 0) {
            m_rollover = place;
            m_rolloverDay = m_parser->sequenceDay();
        }
        return true;
    }
    if (m_parser->isInDstGap(text)) {
        skip(place, RowProblem::TimeInDstGap,
            { .field = m_timeField, .value = RowFacts::cellText(text), .zone = m_zone });
        return false;
    }
    return badTime(place, text);
}

bool TrackAssembler::badTime(const RowPlace &place, std::string_view text)
{
    skip(place, RowProblem::BadTime,
        { .field = m_timeField, .value = RowFacts::cellText(text), .format = m_timeFormatName });
    return false;
}

bool TrackAssembler::fixChecked(const RowPlace &place, GeoFix &fix)
{
    fix.alt *= m_altScale;
    fix.sigma *= m_sigmaScale;
    return checkSigma(place, fix.sigma);
}

bool TrackAssembler::checkSigma(const RowPlace &place, double sigma)
{
    if (std::isnan(sigma) || (sigma >= 0 && std::isfinite(sigma)))
        return true;
    skip(place, RowProblem::BadUncertainty, { .number = sigma });
    return false;
}

void TrackAssembler::skip(const RowPlace &place, RowProblem problem, const RowFacts &facts)
{
    const QString reason = rowProblemReason(problem);
    ++m_report->rowsSkipped;
    ++m_report->skippedByReason[reason];
    const bool first = !m_sawBadRow;
    if (!first && m_report->messages.size() >= ReadReport::kMaxMessages)
        return;
    const QString text = rowProblemText(problem, place, facts);
    if (first) {
        m_sawBadRow = true;
        m_firstBadLine = place.line;
        m_firstBadMessage = text;
    }
    if (m_report->messages.size() < ReadReport::kMaxMessages)
        m_report->messages << makeError(text, m_path, place.line).toString();
}

void TrackAssembler::dropNoFix(qint64 line)
{
    if (m_report->noFixDropped == 0)
        m_firstNoFixLine = line;
    ++m_report->noFixDropped;
}

Status TrackAssembler::checkRows(qint64 kept) const
{
    const ReadReport &r = *m_report;
    const qint64 candidates = r.rowsRead - r.noFixDropped;
    if (r.rowsRead == 0)
        return makeError(QStringLiteral("no data rows"), m_path);
    if (kept == 0) {
        if (r.rowsSkipped == 0 && r.noFixDropped > 0)
            return makeError(QStringLiteral("no usable row: all %1 rows have no GPS fix (lat = lon = 0)")
                                 .arg(r.noFixDropped),
                m_path, m_firstNoFixLine);
        return makeError(QStringLiteral("no usable row: all %1 rows are invalid; the first: %2")
                             .arg(r.rowsSkipped)
                             .arg(m_firstBadMessage),
            m_path, m_firstBadLine);
    }
    const double maxBad = m_options.maxBadRowFraction;
    if (candidates > 0 && double(r.rowsSkipped) > maxBad * double(candidates)) {
        return makeError(
            QStringLiteral("%1 of %2 rows (%3 %) are invalid, more than the allowed %4 % (max_bad_rows); "
                           "the first: %5")
                .arg(r.rowsSkipped)
                .arg(candidates)
                .arg(100.0 * double(r.rowsSkipped) / double(candidates), 0, 'f', 1)
                .arg(100.0 * maxBad, 0, 'g', 3)
                .arg(m_firstBadMessage),
            m_path, m_firstBadLine);
    }
    return Ok {};
}

Expected<Track> TrackAssembler::finishTrack()
{
    if (m_options.progress)
        m_options.progress->finish();
    if (m_rolloverDay > 0)
        warn(
            QStringLiteral("%1: the times of day pass midnight at %2; the rows from there are taken "
                           "as on the next day (%3)")
                .arg(m_path, m_rollover.name(), m_options.date.addDays(m_rolloverDay).toString(Qt::ISODate)));
    if (Status s = checkRows(qint64(m_fixes.size())); !s)
        return s.error();
    ReadReport &r = *m_report;
    if (r.noFixDropped > 0)
        warn(QStringLiteral("%1: %2 rows without GPS fix (lat = lon = 0) dropped, the first at line %3")
                 .arg(m_path)
                 .arg(r.noFixDropped)
                 .arg(m_firstNoFixLine));
    const auto byTime = [](const GeoFix &a, const GeoFix &b) { return a.t < b.t; };
    if (!std::is_sorted(m_fixes.begin(), m_fixes.end(), byTime)) {
        std::stable_sort(m_fixes.begin(), m_fixes.end(), byTime);
        r.wasSorted = true;
        warn(QStringLiteral("%1: rows are not in time order; sorted by time").arg(m_path));
    }
    // Keep the first of equal timestamps (stable sort keeps file order among equals).
    const auto last = std::unique(
        m_fixes.begin(), m_fixes.end(), [](const GeoFix &a, const GeoFix &b) { return a.t == b.t; });
    const qint64 duplicates = qint64(m_fixes.end() - last);
    // Every row at one instant is not a track (it left one sample, and the run went on with it).
    if (duplicates > 0 && last - m_fixes.begin() == 1)
        return makeError(QStringLiteral("all %1 rows have the same time; a track needs at least two "
                                        "different times (is the time column the right one?)")
                             .arg(duplicates + 1),
            m_path, m_fixes.front().sourceLine);
    if (duplicates > 0) {
        m_fixes.erase(last, m_fixes.end());
        r.duplicatesDropped = duplicates;
        warn(QStringLiteral("%1: %2 rows with an already seen timestamp dropped (the first is kept)")
                 .arg(m_path)
                 .arg(duplicates));
    }
    r.rowsKept = qint64(m_fixes.size());
    Track track;
    track.sourcePath = m_path;
    track.fixes = std::move(m_fixes);
    m_fixes = {};
    return track;
}

} // namespace skytrace
