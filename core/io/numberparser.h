#pragma once

// Fast number parsing for cell text (std::from_chars, no locale, no allocation). Accepts
// surrounding spaces, a leading '+', and — when decimalComma is set — ',' as the decimal separator.
// Empty cells and NaN / NA / null are "missing", not errors.

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace skytrace {

enum class NumberStatus
{
    Ok,
    Missing,
    Bad
};

inline NumberStatus parseNumber(std::string_view s, bool decimalComma, double &out) noexcept
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    if (s.empty())
        return NumberStatus::Missing;
    if (s.front() == '+')
        s.remove_prefix(1);
    char local[64];
    if (decimalComma && s.size() < sizeof local && s.find(',') != std::string_view::npos) {
        std::memcpy(local, s.data(), s.size());
        for (size_t i = 0; i < s.size(); ++i)
            if (local[i] == ',')
                local[i] = '.';
        s = std::string_view(local, s.size());
    }
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    if (r.ec == std::errc() && r.ptr == s.data() + s.size()) {
        if (std::isnan(out))
            return NumberStatus::Missing;
        return std::isfinite(out) ? NumberStatus::Ok : NumberStatus::Bad;
    }
    auto equalsNoCase = [s](std::string_view word) {
        if (s.size() != word.size())
            return false;
        for (size_t i = 0; i < s.size(); ++i)
            if ((s[i] | 0x20) != word[i])
                return false;
        return true;
    };
    if (equalsNoCase("na") || equalsNoCase("n/a") || equalsNoCase("null") || equalsNoCase("none"))
        return NumberStatus::Missing;
    return NumberStatus::Bad;
}

} // namespace skytrace
