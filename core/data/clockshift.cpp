#include "data/clockshift.h"

#include "data/timeparser.h"

#include <QDateTime>
#include <QTimeZone>

#include <algorithm>
#include <cstdlib>

namespace skytrace {

namespace {

constexpr TimeNs kNsPerHour = 3600 * kNsPerSecond;

// floor(a / b) for b > 0.
qint64 floorDiv(qint64 a, qint64 b) { return a / b - (a % b != 0 && a < 0 ? 1 : 0); }

} // namespace

std::optional<int> wholeHourShift(TimeSpan a, TimeSpan b)
{
    if (a.last < a.first || b.last < b.first)
        return std::nullopt;
    if (a.first <= b.last && b.first <= a.last)
        return std::nullopt; // they overlap
    const TimeNs shorter = std::min(a.last - a.first, b.last - b.first);
    std::optional<int> best;
    TimeNs bestOverlap = -1;
    for (int magnitude = 1; magnitude <= kMaxZoneShiftHours; ++magnitude) {
        for (const int h : { magnitude, -magnitude }) {
            const TimeNs shift = TimeNs(h) * kNsPerHour;
            const TimeNs overlap = std::min(a.last + shift, b.last) - std::max(a.first + shift, b.first);
            // Strictly longer: of equal overlaps the smaller |h| (tried first) stays.
            if (overlap >= 0 && 2 * overlap >= shorter && overlap > bestOverlap) {
                best = h;
                bestOverlap = overlap;
            }
        }
    }
    return best;
}

std::optional<int> zoneOffsetAt(const QString &zone, TimeNs at)
{
    TimeParser::Settings settings;
    settings.timezone = zone;
    const auto parser = TimeParser::create(settings);
    if (!parser)
        return std::nullopt;
    // An IANA zone's offset at the instant; a fixed offset ("+02:00", "UTC-5") is the same at every
    // local time, read back from the parser.
    const QTimeZone named(zone.trimmed().toUtf8());
    if (named.isValid())
        return named.offsetFromUtc(QDateTime::fromMSecsSinceEpoch(floorDiv(at, kNsPerMs), QTimeZone::utc()));
    TimeParser::CivilTime civil;
    civil.localSeconds = floorDiv(at, kNsPerSecond);
    return int(civil.localSeconds - floorDiv(parser->toUtc(civil), kNsPerSecond));
}

QString zoneForShift(const QString &zone, int hours, TimeNs at, const QString &preferred)
{
    const std::optional<int> current = zoneOffsetAt(zone, at);
    if (!current)
        return {};
    // Local times L read in offset o are L − o UTC; `hours` later is L − (o − hours) UTC.
    const int needed = *current - hours * 3600;
    if (!preferred.isEmpty()) {
        const TimeNs shifted = at + TimeNs(hours) * kNsPerHour;
        if (zoneOffsetAt(preferred, shifted) == needed)
            return preferred;
    }
    if (needed == 0)
        return QStringLiteral("UTC");
    const int minutes = std::abs(needed) / 60;
    return QStringLiteral("%1%2:%3")
        .arg(needed < 0 ? QLatin1Char('-') : QLatin1Char('+'))
        .arg(minutes / 60, 2, 10, QLatin1Char('0'))
        .arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

} // namespace skytrace
