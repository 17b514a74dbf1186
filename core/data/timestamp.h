#pragma once

// Time is kept as int64 nanoseconds since the Unix epoch, UTC: no float drift at 1e9 s epochs.
// Views and the filter work in double seconds relative to t0 (the first kept truth sample).

#include <QtGlobal>

#include <cmath>

namespace skytrace {

using TimeNs = qint64;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
inline constexpr TimeNs kNsPerMs = 1'000'000;

inline double nsToSeconds(TimeNs ns) noexcept { return double(ns) * 1e-9; }
inline TimeNs secondsToNs(double s) noexcept { return TimeNs(std::llround(s * 1e9)); }

} // namespace skytrace

#include <QString>

namespace skytrace {
// "YYYY-MM-DDThh:mm:ss.sssZ" (milliseconds, truncated toward the past).
QString formatUtcMs(TimeNs t);
} // namespace skytrace
