#include "io/fixcollector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace skytrace {

FixCollector::FixCollector(QString path, double maxBadFraction, ReadReport *report)
    : m_path(std::move(path))
    , m_maxBadFraction(maxBadFraction)
    , m_report(report ? report : &m_ownReport)
{ }

void FixCollector::reserve(size_t n)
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

void FixCollector::skipRow(qint64 line, const QString &reason, const QString &detail)
{
    ++m_report->rowsSkipped;
    ++m_report->skippedByReason[reason];
    const QString text = detail.isEmpty() ? reason : reason + QStringLiteral(": ") + detail;
    if (m_firstBadLine == 0) {
        m_firstBadLine = line;
        m_firstBadMessage = text;
    }
    if (m_report->messages.size() < ReadReport::kMaxMessages)
        m_report->messages << makeError(text, m_path, line).toString();
}

void FixCollector::dropNoFix(qint64 line)
{
    if (m_report->noFixDropped == 0)
        m_firstNoFixLine = line;
    ++m_report->noFixDropped;
}

bool FixCollector::checkPosition(qint64 line, double lat, double lon)
{
    if (!(lat >= -90.0 && lat <= 90.0)) {
        skipRow(
            line, QStringLiteral("latitude out of range"), QStringLiteral("%1 is not in [-90, 90]").arg(lat));
        return false;
    }
    if (!(lon >= -180.0 && lon <= 180.0)) {
        skipRow(line, QStringLiteral("longitude out of range"),
            QStringLiteral("%1 is not in [-180, 180]").arg(lon));
        return false;
    }
    return true;
}

bool FixCollector::checkSigma(qint64 line, double sigma, const QString &where)
{
    if (std::isnan(sigma) || (sigma >= 0 && std::isfinite(sigma)))
        return true;
    const QString detail = QStringLiteral("the uncertainty %1 m is not a length ≥ 0").arg(sigma);
    skipRow(line, QStringLiteral("bad uncertainty"),
        where.isEmpty() ? detail : where + QStringLiteral(": ") + detail);
    return false;
}

bool FixCollector::checkTime(qint64 line, TimeNs t, const QString &where)
{
    if (isTimeInRange(t))
        return true;
    const QString detail = QStringLiteral("the time is not between 1900-01-01 and 2099-12-31 UTC");
    skipRow(line, QStringLiteral("time out of range"),
        where.isEmpty() ? detail : where + QStringLiteral(": ") + detail);
    return false;
}

Status FixCollector::checkRows(qint64 kept) const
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
    if (candidates > 0 && double(r.rowsSkipped) > m_maxBadFraction * double(candidates)) {
        return makeError(
            QStringLiteral("%1 of %2 rows (%3 %) are invalid, more than the allowed %4 % (max_bad_rows); "
                           "the first: %5")
                .arg(r.rowsSkipped)
                .arg(candidates)
                .arg(100.0 * double(r.rowsSkipped) / double(candidates), 0, 'f', 1)
                .arg(100.0 * m_maxBadFraction, 0, 'g', 3)
                .arg(m_firstBadMessage),
            m_path, m_firstBadLine);
    }
    return Ok {};
}

Expected<Track> FixCollector::finishTrack()
{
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

void DayRollover::note(FixCollector &collector, const QDate &date, const QString &where) const
{
    if (at == 0)
        return;
    collector.warn(QStringLiteral("%1: the times of day pass midnight at %2; the rows from there are taken "
                                  "as on the next day (%3)")
                       .arg(collector.path(), where, date.addDays(day).toString(Qt::ISODate)));
}

} // namespace skytrace
