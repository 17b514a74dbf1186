#include "data/timestamp.h"

#include <QDateTime>

namespace skytrace {

std::size_t formatUtcMs(TimeNs t, char *out) noexcept
{
    qint64 ms = t / kNsPerMs;
    if (t % kNsPerMs < 0)
        --ms; // floor for times before 1970
    qint64 days = ms / 86'400'000;
    qint64 msOfDay = ms % 86'400'000;
    if (msOfDay < 0) {
        msOfDay += 86'400'000;
        --days;
    }
    // civil_from_days (H. Hinnant, "chrono-compatible low-level date algorithms"), proleptic Gregorian.
    const qint64 z = days + 719'468;
    const qint64 era = (z >= 0 ? z : z - 146'096) / 146'097;
    const qint64 doe = z - era * 146'097;
    const qint64 yoe = (doe - doe / 1460 + doe / 36'524 - doe / 146'096) / 365;
    const qint64 doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const qint64 mp = (5 * doy + 2) / 153;
    const qint64 day = doy - (153 * mp + 2) / 5 + 1;
    const qint64 month = mp < 10 ? mp + 3 : mp - 9;
    const qint64 year = yoe + era * 400 + (month <= 2);
    const auto digits = [](char *p, qint64 v, int n) {
        for (int i = n - 1; i >= 0; --i, v /= 10)
            p[i] = char('0' + v % 10);
    };
    if (year < 0 || year > 9999)
        return 0; // outside what the readers accept (1900–2099) by far
    digits(out, year, 4);
    out[4] = '-';
    digits(out + 5, month, 2);
    out[7] = '-';
    digits(out + 8, day, 2);
    out[10] = 'T';
    digits(out + 11, msOfDay / 3'600'000, 2);
    out[13] = ':';
    digits(out + 14, msOfDay / 60'000 % 60, 2);
    out[16] = ':';
    digits(out + 17, msOfDay / 1000 % 60, 2);
    out[19] = '.';
    digits(out + 20, msOfDay % 1000, 3);
    out[23] = 'Z';
    return 24;
}

QString formatUtcMs(TimeNs t)
{
    char buf[24];
    const std::size_t n = formatUtcMs(t, buf);
    if (n == 0) {
        TimeNs ms = t / kNsPerMs;
        if (t % kNsPerMs < 0)
            --ms;
        return QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC)
            .toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
    }
    return QString::fromLatin1(buf, qsizetype(n));
}

} // namespace skytrace
