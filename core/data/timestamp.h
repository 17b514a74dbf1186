#pragma once

// Time is kept as int64 nanoseconds since the Unix epoch, UTC: no float drift at 1e9 s epochs.
// Views and the filter work in double seconds relative to t0 (the first kept truth sample).
//
// int64 nanoseconds reach only 1677-09-21 … 2262-04-11, so the readers accept times in
// [kEarliestTimeNs, kLatestTimeNs) = 1900-01-01 … 2099-12-31 (UTC) and skip other rows as "time out
// of range". Inside that window the difference of two times, and a time plus an offset of at most
// kMaxOffsetSeconds, always fit in int64. The arithmetic that builds a time from text saturates
// instead of wrapping (signed overflow is undefined behaviour), so an absurd value lands outside the
// window and is refused rather than turned into a plausible-looking wrong time.

#include <QtGlobal>

#include <cmath>
#include <cstddef>
#include <limits>

namespace skytrace {

using TimeNs = qint64;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
inline constexpr TimeNs kNsPerMs = 1'000'000;

inline constexpr TimeNs kEarliestTimeNs = -2'208'988'800LL * kNsPerSecond; // 1900-01-01T00:00:00Z
inline constexpr TimeNs kLatestTimeNs = 4'102'444'800LL * kNsPerSecond; // 2100-01-01T00:00:00Z
// Largest |alignment.offset_s| (and tolerance_s, max_gap_s) the project accepts: about 31.7 years.
inline constexpr double kMaxOffsetSeconds = 1e9;

constexpr bool isTimeInRange(TimeNs t) noexcept { return t >= kEarliestTimeNs && t < kLatestTimeNs; }

constexpr TimeNs saturatingAdd(TimeNs a, TimeNs b) noexcept
{
    TimeNs out = 0;
    if (__builtin_add_overflow(a, b, &out))
        return b > 0 ? std::numeric_limits<TimeNs>::max() : std::numeric_limits<TimeNs>::min();
    return out;
}

constexpr TimeNs saturatingMul(qint64 a, qint64 b) noexcept
{
    TimeNs out = 0;
    if (__builtin_mul_overflow(a, b, &out))
        return (a < 0) != (b < 0) ? std::numeric_limits<TimeNs>::min() : std::numeric_limits<TimeNs>::max();
    return out;
}

inline double nsToSeconds(TimeNs ns) noexcept { return double(ns) * 1e-9; }

// Seconds from `from` to `to`: exact to the nanosecond when the difference fits in int64, else
// computed in double (where ns no longer matter).
inline double secondsBetween(TimeNs from, TimeNs to) noexcept
{
    TimeNs d = 0;
    if (__builtin_sub_overflow(to, from, &d))
        return (double(to) - double(from)) * 1e-9;
    return nsToSeconds(d);
}

// Rounded to the nanosecond; saturates at the int64 limits (±292 years), NaN gives 0. llround of a
// value beyond int64 is undefined (it returned INT64_MIN, so tolerance_s 1e300 paired nothing).
inline TimeNs secondsToNs(double s) noexcept
{
    if (std::isnan(s))
        return 0;
    const double ns = s * 1e9;
    // 2^63 is exactly representable; every double below it converts without overflow.
    constexpr double kLimit = 9223372036854775808.0;
    if (ns >= kLimit)
        return std::numeric_limits<TimeNs>::max();
    if (ns <= -kLimit)
        return std::numeric_limits<TimeNs>::min();
    return TimeNs(std::llround(ns));
}

// A time in seconds at the nearest nanosecond, as the nearest double to that decimal (a division:
// nsToSeconds' × 1e-9 may land an ulp beside it): a boundary computed by arithmetic (a start less the
// 1 ms gap) is then the decimal it stands for — 49.599, not 49.599000000000004 — in memory and, as
// JSON writes the shortest decimal, in the project file (issue #28). Times of 104 days or more (where
// a double no longer holds every nanosecond) and non-finite ones unchanged.
inline double roundedToNs(double s) noexcept
{
    constexpr double kExactS = 9.0e6; // 9e15 ns < 2^53
    return std::abs(s) < kExactS ? double(secondsToNs(s)) / 1e9 : s;
}

} // namespace skytrace

#include <QString>

namespace skytrace {
// "YYYY-MM-DDThh:mm:ss.sssZ" (milliseconds, truncated toward the past).
QString formatUtcMs(TimeNs t);
// The same 24 characters (YYYY-MM-DDThh:mm:ss.sssZ) into out, without QDateTime (the points table of
// a long flight formats millions); returns 24, or 0 for a year outside 0–9999 (out untouched).
std::size_t formatUtcMs(TimeNs t, char *out) noexcept;
} // namespace skytrace
