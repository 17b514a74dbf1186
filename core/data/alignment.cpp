#include "data/alignment.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

QString alignmentModeName(AlignmentMode mode)
{
    switch (mode) {
    case AlignmentMode::Exact:
        return QStringLiteral("exact");
    case AlignmentMode::Nearest:
        return QStringLiteral("nearest");
    case AlignmentMode::Interpolate:
        return QStringLiteral("interpolate");
    }
    return {};
}

std::optional<AlignmentMode> parseAlignmentMode(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("exact"))
        return AlignmentMode::Exact;
    if (n == QLatin1String("nearest"))
        return AlignmentMode::Nearest;
    if (n == QLatin1String("interpolate"))
        return AlignmentMode::Interpolate;
    return std::nullopt;
}

AlignmentResult alignEstimatesToTruth(const std::vector<LocalSample> &truth,
    const std::vector<LocalSample> &estimates, const AlignmentSettings &settings)
{
    AlignmentResult result;
    result.pairs.reserve(estimates.size());
    const TimeNs offset = secondsToNs(settings.offsetS);
    const TimeNs tolerance = settings.mode == AlignmentMode::Exact ? TimeNs(500'000) // |Δt| < 0.5 ms
                                                                   : secondsToNs(settings.toleranceS);
    const TimeNs maxGap = secondsToNs(settings.maxGapS);
    const auto byTime = [](const LocalSample &s, TimeNs t) { return s.t < t; };

    // Estimates are sorted: walk the truth with a moving lower bound instead of a fresh search each time.
    auto cursor = truth.begin();
    for (int i = 0; i < int(estimates.size()); ++i) {
        // Saturating: an offset that would carry the time beyond int64 leaves it unpaired (outside).
        const TimeNs t = saturatingAdd(estimates[std::size_t(i)].t, offset);
        const bool outside = truth.empty() || t < truth.front().t || t > truth.back().t;
        if (!isTimeInRange(t)) {
            // Truth times are in range, so such an estimate has no partner; stopping here also
            // keeps every difference below within int64.
            ++result.unpaired;
            if (outside)
                ++result.outsideTruthSpan;
            continue;
        }
        cursor = std::lower_bound(cursor, truth.end(), t, byTime);

        std::optional<Eigen::Vector2d> partner;
        if (settings.mode == AlignmentMode::Interpolate) {
            if (cursor != truth.end() && cursor->t == t) {
                partner = cursor->p;
            } else if (cursor != truth.end() && cursor != truth.begin()) {
                const LocalSample &after = *cursor;
                const LocalSample &before = *(cursor - 1);
                if (after.t - before.t <= maxGap) {
                    const double w = double(t - before.t) / double(after.t - before.t);
                    partner = before.p + w * (after.p - before.p);
                }
            }
        } else {
            // Nearest of the two neighbours; strict for exact (< 0.5 ms), inclusive for nearest.
            const LocalSample *best = nullptr;
            TimeNs bestDt = 0;
            // The earlier sample is tried first, so it wins a tie.
            for (auto it : { cursor == truth.begin() ? truth.end() : cursor - 1, cursor }) {
                if (it == truth.end())
                    continue;
                const TimeNs dt = it->t > t ? it->t - t : t - it->t;
                if (!best || dt < bestDt) {
                    best = &*it;
                    bestDt = dt;
                }
            }
            const bool within
                = settings.mode == AlignmentMode::Exact ? bestDt < tolerance : bestDt <= tolerance;
            if (best && within)
                partner = best->p;
        }

        if (partner) {
            result.pairs.push_back({ i, t, *partner, estimates[std::size_t(i)].p });
        } else {
            ++result.unpaired;
            if (outside)
                ++result.outsideTruthSpan;
        }
    }
    return result;
}

} // namespace skytrace
