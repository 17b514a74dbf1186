#include "io/inputquality.h"

#include "io/columnmatcher.h"
#include "io/trackreader.h"

#include <QFileInfo>
#include <QObject>

#include <algorithm>
#include <cmath>
#include <vector>

namespace skytrace {

namespace {

double median(std::vector<double> v)
{
    if (v.empty())
        return std::nan("");
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

QString percent(double fraction) { return QString::number(100.0 * fraction, 'f', 1); }

} // namespace

bool looksLikeGpsTrack(const Track &track, double *medianIntervalS)
{
    const auto &f = track.fixes;
    if (medianIntervalS)
        *medianIntervalS = 0.0;
    if (f.size() < 3)
        return false;
    std::vector<double> intervals, secondDifferences;
    intervals.reserve(f.size());
    secondDifferences.reserve(f.size());
    constexpr double kMetresPerDegree = 111'320.0; // equirectangular: enough to tell 0.1 m from 10 m
    const double cosLat = std::cos(f.front().lat * 3.14159265358979323846 / 180.0);
    for (std::size_t i = 1; i < f.size(); ++i)
        intervals.push_back(nsToSeconds(f[i].t - f[i - 1].t));
    for (std::size_t i = 1; i + 1 < f.size(); ++i) {
        const double dx = (f[i + 1].lon - 2.0 * f[i].lon + f[i - 1].lon) * cosLat * kMetresPerDegree;
        const double dy = (f[i + 1].lat - 2.0 * f[i].lat + f[i - 1].lat) * kMetresPerDegree;
        secondDifferences.push_back(std::hypot(dx, dy));
    }
    const double interval = median(std::move(intervals));
    if (medianIntervalS)
        *medianIntervalS = interval;
    return interval > 0.0 && interval <= 0.2 && median(std::move(secondDifferences)) < 1.0;
}

QString InputCheck::badRowsProblem() const
{
    if (!tooManyBad)
        return {};
    return QObject::tr("%1 of %2 rows invalid (%3 %, more than the %4 % allowed)")
        .arg(report.rowsSkipped)
        .arg(candidates)
        .arg(percent(badShare))
        .arg(100.0 * maxBadRows, 0, 'g', 3);
}

QString InputCheck::summary() const
{
    QStringList parts;
    parts << QObject::tr("%1 rows, %2 kept").arg(report.rowsRead).arg(fixes);
    parts << QObject::tr("%1 invalid (%2 %, max %3 %)")
                 .arg(report.rowsSkipped)
                 .arg(percent(badShare))
                 .arg(100.0 * maxBadRows, 0, 'g', 3);
    if (report.noFixDropped > 0)
        parts << QObject::tr("%1 rows without GPS fix dropped").arg(report.noFixDropped);
    if (last > first || fixes > 0) {
        if (first != 0 || last != 0) {
            parts << QObject::tr("start %1 UTC").arg(formatUtcMs(first));
            parts << QObject::tr("span %1 s").arg(nsToSeconds(last - first), 0, 'f', 1);
        }
        if (medianIntervalS > 0.0)
            parts << QObject::tr("%1 Hz").arg(1.0 / medianIntervalS, 0, 'g', 3);
    }
    if (!report.preset.isEmpty())
        parts << QObject::tr("preset %1").arg(report.preset);
    if (!report.timeFormat.isEmpty())
        parts << QObject::tr("time base/format %1").arg(report.timeFormat);
    if (!report.timezone.isEmpty())
        parts << QObject::tr("local times in %1").arg(report.timezone);
    return parts.join(QStringLiteral(" · "));
}

Expected<InputCheck> checkInputFile(const QString &path, InputRole role, const ReadOptions &options)
{
    InputCheck check;
    check.path = path;
    check.maxBadRows = options.maxBadRowFraction;
    ReadOptions unlimited = options;
    unlimited.maxBadRowFraction = 1.0;
    unlimited.progress = nullptr;
    if (role == InputRole::Sensors) {
        auto sensors = readSensors(path, unlimited, &check.report);
        if (!sensors)
            return sensors.error();
        check.fixes = qint64(sensors->size());
    } else {
        auto track = readTrack(path, role, unlimited, &check.report);
        if (!track)
            return track.error();
        check.fixes = qint64(track->fixes.size());
        if (!track->fixes.empty()) {
            check.first = track->fixes.front().t;
            check.last = track->fixes.back().t;
        }
        check.gpsLike = looksLikeGpsTrack(*track, &check.medianIntervalS);
    }
    check.candidates = check.report.rowsRead - check.report.noFixDropped;
    check.badShare = check.candidates > 0 ? double(check.report.rowsSkipped) / double(check.candidates) : 0.0;
    check.tooManyBad = double(check.report.rowsSkipped) > check.maxBadRows * double(check.candidates);
    return check;
}

TimedInput timedInput(const QString &path, TimeSpan span, const ReadReport &report)
{
    return { path, span, report.timezone, ColumnMatcher::presetTimezone(report.preset) };
}

std::optional<ClockMismatch> clockMismatch(const TimedInput &truth, const TimedInput &estimates)
{
    const std::optional<int> hours = wholeHourShift(truth.span, estimates.span);
    if (!hours)
        return std::nullopt;
    ClockMismatch m;
    m.hours = *hours;
    m.offsetS = -3600.0 * *hours; // the truth later = the estimates earlier
    const auto zoneFor = [](const TimedInput &input, int h) {
        return input.zone.isEmpty() ? QString()
                                    : zoneForShift(input.zone, h, input.span.first, input.formatZone);
    };
    const QString truthZone = zoneFor(truth, *hours), estimatesZone = zoneFor(estimates, -*hours);
    // The estimates' clock is the one off when only their times were read in a zone, or when both
    // were and only theirs would then be in their format's own.
    // Neither read in a zone (epoch times, times with their zone): a clock offset of the estimates.
    const bool estimatesOff = (truthZone.isEmpty() && estimatesZone.isEmpty())
        || (!estimatesZone.isEmpty()
            && (truthZone.isEmpty()
                || (estimatesZone == estimates.formatZone && truthZone != truth.formatZone)));
    m.truthShifted = !estimatesOff;
    m.hours = estimatesOff ? -*hours : *hours;
    m.zone = estimatesOff ? estimatesZone : truthZone;
    return m;
}

QString clockMismatchMessage(const ClockMismatch &m, const TimedInput &truth, const TimedInput &estimates)
{
    const QString truthName = QFileInfo(truth.path).fileName(),
                  estimatesName = QFileInfo(estimates.path).fileName();
    const QString what = m.truthShifted ? QStringLiteral("the truth") : QStringLiteral("the estimates");
    const QString hours
        = QStringLiteral("%1%2 h").arg(m.hours > 0 ? QStringLiteral("+") : QString()).arg(m.hours);
    QString fix;
    if (!m.zone.isEmpty())
        fix = QStringLiteral("its times were read in %1; set its zone (\"timezone\": \"%2\")")
                  .arg((m.truthShifted ? truth : estimates).zone, m.zone);
    else
        fix = QStringLiteral("set \"alignment.offset_s\": %1").arg(m.offsetS, 0, 'f', 0);
    return QStringLiteral("%1 and %2 do not overlap in time; they would after shifting %3 by %4: %5")
        .arg(truthName, estimatesName, what, hours, fix);
}

std::optional<ClockMismatch> clockMismatch(const InputCheck &truth, const InputCheck &estimates)
{
    if (truth.fixes == 0 || estimates.fixes == 0)
        return std::nullopt;
    return clockMismatch(timedInput(truth.path, { truth.first, truth.last }, truth.report),
        timedInput(estimates.path, { estimates.first, estimates.last }, estimates.report));
}

std::optional<QString> timeSpanProblem(const InputCheck &truth, const InputCheck &estimates)
{
    if (truth.fixes == 0 || estimates.fixes == 0)
        return std::nullopt;
    if (const std::optional<ClockMismatch> m = clockMismatch(truth, estimates)) {
        const QString truthName = QFileInfo(truth.path).fileName();
        const QString estimatesName = QFileInfo(estimates.path).fileName();
        const QString hours
            = QStringLiteral("%1%2").arg(m->hours > 0 ? QStringLiteral("+") : QString()).arg(m->hours);
        const QString zone = (m->truthShifted ? truth : estimates).report.timezone;
        if (m->zone.isEmpty())
            return QObject::tr("%1 and %2 do not overlap in time; they would after shifting the estimates "
                               "by %3 h: set the clock offset to %4 s")
                .arg(truthName, estimatesName, hours)
                .arg(m->offsetS, 0, 'f', 0);
        return m->truthShifted
            ? QObject::tr("%1 and %2 do not overlap in time; they would after shifting the truth by %3 h: "
                          "its times were read in %4; set its time zone to %5")
                  .arg(truthName, estimatesName, hours, zone, m->zone)
            : QObject::tr("%1 and %2 do not overlap in time; they would after shifting the estimates by %3 "
                          "h: their times were read in %4; set their time zone to %5")
                  .arg(truthName, estimatesName, hours, zone, m->zone);
    }
    if (estimates.last < truth.first || estimates.first > truth.last)
        return QObject::tr("the estimates (%1 – %2 UTC) do not overlap the truth (%3 – %4 UTC) in time; "
                           "check the time zone or the files")
            .arg(formatUtcMs(estimates.first), formatUtcMs(estimates.last), formatUtcMs(truth.first),
                formatUtcMs(truth.last));
    return std::nullopt;
}

} // namespace skytrace
