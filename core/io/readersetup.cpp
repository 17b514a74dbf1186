#include "io/readersetup.h"

#include "data/timestamp.h"

namespace skytrace {

QString effectiveTimezone(const ReadOptions &options, const QString &formatZone)
{
    const QString zone = options.timezone.trimmed();
    if (zone.isEmpty() || zone.compare(QLatin1String("auto"), Qt::CaseInsensitive) == 0)
        return formatZone.isEmpty() ? QStringLiteral("UTC") : formatZone;
    return options.timezone;
}

Expected<TimeParser> makeTimeParser(
    const ReadOptions &options, const QString &path, const QString &formatZone)
{
    const auto format = TimeParser::formatFromName(options.timeFormat);
    if (!format)
        return makeError(QStringLiteral("unknown time_format \"%1\" (use %2)")
                             .arg(options.timeFormat, TimeParser::formatNames()),
            path);
    TimeParser::Settings settings;
    settings.format = *format;
    settings.timezone = effectiveTimezone(options, formatZone);
    settings.date = options.date;
    if (options.timeBase.isValid())
        settings.relativeBase = saturatingMul(options.timeBase.toMSecsSinceEpoch(), kNsPerMs);
    auto parser = TimeParser::create(settings);
    if (!parser) {
        Error e = parser.error();
        e.file = path;
        return e;
    }
    return parser;
}

} // namespace skytrace
