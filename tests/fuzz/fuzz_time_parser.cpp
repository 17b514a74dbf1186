// TimeParser on any text, in every format and kind of zone: never undefined behaviour (the ns
// arithmetic is checked), the same answer from a parser with a warm offset cache as from a fresh
// one, and — for a value that carries its own zone offset — the same instant whatever zone the
// parser is configured with. detectFormat / resolve on the input split into lines.
//   [0] format   [1] configured zone, date, relative base   rest: the text (lines = samples)

#include "data/timeparser.h"
#include "fuzzcommon.h"

#include <cstdlib>
#include <string_view>
#include <vector>

using namespace skytrace;

namespace {

TimeParser::Settings settingsFor(TimeFormat format, uint8_t b)
{
    static const char *const kZones[] = { "UTC", "+05:30", "UTC-5", "Europe/Berlin", "America/New_York",
        "Australia/Lord_Howe", "Pacific/Chatham", "Asia/Kathmandu" };
    TimeParser::Settings s;
    s.format = format;
    s.timezone = QLatin1String(kZones[b % 8]);
    if (b & 8)
        s.date = QDate(2024, 3, 31);
    if (b & 16)
        s.relativeBase = TimeNs(1715695200) * kNsPerSecond;
    return s;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 || size > 4096)
        return 0;
    const auto format = TimeFormat(data[0] % 7);
    const std::string_view text(reinterpret_cast<const char *>(data) + 2, size - 2);
    std::vector<std::string_view> lines;
    for (size_t start = 0; start <= text.size();) {
        const size_t nl = text.find('\n', start);
        const size_t end = nl == std::string_view::npos ? text.size() : nl;
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }

    // The building blocks directly.
    for (const std::string_view line : lines) {
        TimeNs ns = 0;
        (void)TimeParser::parseDecimal(line, kNsPerSecond, ns);
        (void)TimeParser::parseDecimal(line, kNsPerMs, ns);
        (void)TimeParser::parseDecimal(line, 1, ns);
        TimeParser::CivilTime civil;
        if (TimeParser::parseIsoLike(line, civil)) {
            fuzz::check(civil.nanos >= 0 && civil.nanos < 1000000000, "fraction out of range");
            fuzz::check(!civil.hasZone || std::abs(civil.zoneOffsetS) < 86400, "zone offset out of range");
        }
        if (TimeParser::parseHms(line, civil))
            fuzz::check(civil.nanos >= 0 && civil.nanos < 1000000000 && !civil.hasDate, "bad time of day");
    }
    (void)TimeParser::detectFormat(lines);

    Expected<TimeParser> parser = TimeParser::create(settingsFor(format, data[1]));
    if (!parser) {
        fuzz::checkError(parser.error());
        return 0;
    }
    if (format == TimeFormat::Auto) {
        if (const Status s = parser->resolve(lines); !s) {
            fuzz::checkError(s.error());
            return 0;
        }
    }
    Expected<TimeParser> fresh = TimeParser::create(settingsFor(format, data[1]));
    Expected<TimeParser> utc = TimeParser::create(settingsFor(format, data[1] & ~7)); // same, in UTC
    fuzz::check(bool(fresh) && bool(utc), "create() differs between equal settings");
    if (format == TimeFormat::Auto) {
        fuzz::check(bool(fresh->resolve(lines)) && bool(utc->resolve(lines)), "resolve() not repeatable");
        fuzz::check(fresh->format() == parser->format(), "resolve() picked another format");
    }
    for (const std::string_view line : lines) {
        TimeNs a = 0, b = 0;
        const bool okA = parser->parse(line, a);
        (void)parser->parse(line, a); // warm cache
        const bool okB = fresh->parse(line, b);
        fuzz::check(okA == okB && (!okA || a == b), "parse() depends on the offset cache");
        TimeParser::CivilTime civil;
        if (okA && utc->format() == parser->format()
            && (parser->format() == TimeFormat::Iso || parser->format() == TimeFormat::DateTime)
            && TimeParser::parseIsoLike(line, civil) && civil.hasZone) {
            TimeNs c = 0;
            fuzz::check(
                utc->parse(line, c) && c == a, "an explicit zone offset depends on the configured zone");
        }
    }
    return 0;
}
