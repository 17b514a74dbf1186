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

TruthSeries::TruthSeries(const std::vector<LocalSample> &samples)
    : m_n(samples.size())
{
    m_ownT.reserve(m_n);
    m_ownX.reserve(m_n);
    m_ownY.reserve(m_n);
    for (const LocalSample &s : samples) {
        m_ownT.push_back(s.t);
        m_ownX.push_back(s.p.x());
        m_ownY.push_back(s.p.y());
    }
    m_t = m_ownT.data();
    m_x = m_ownX.data();
    m_y = m_ownY.data();
}

AlignmentResult alignEstimatesToTruth(
    const TruthSeries &truth, const std::vector<LocalSample> &estimates, const AlignmentSettings &settings)
{
    AlignmentResult result;
    result.pairs.reserve(estimates.size());
    const TimeNs offset = secondsToNs(settings.offsetS);
    const TimeNs tolerance = settings.mode == AlignmentMode::Exact ? TimeNs(500'000) // |Δt| < 0.5 ms
                                                                   : secondsToNs(settings.toleranceS);
    const TimeNs maxGap = secondsToNs(settings.maxGapS);
    const std::size_t n = truth.size();
    const TimeNs *times = truth.times();

    // Estimates are sorted: walk the truth with a moving lower bound instead of a fresh search each time.
    std::size_t cursor = 0;
    for (int i = 0; i < int(estimates.size()); ++i) {
        // Saturating: an offset that would carry the time beyond int64 leaves it unpaired (outside).
        const TimeNs t = saturatingAdd(estimates[std::size_t(i)].t, offset);
        const bool outside = n == 0 || t < times[0] || t > times[n - 1];
        if (!isTimeInRange(t)) {
            // Truth times are in range, so such an estimate has no partner; stopping here also
            // keeps every difference below within int64.
            ++result.unpaired;
            if (outside)
                ++result.outsideTruthSpan;
            continue;
        }
        cursor = std::size_t(std::lower_bound(times + cursor, times + n, t) - times);

        std::optional<Eigen::Vector2d> partner;
        if (settings.mode == AlignmentMode::Interpolate) {
            if (cursor < n && times[cursor] == t) {
                partner = truth.p(cursor);
            } else if (cursor < n && cursor > 0) {
                const TimeNs before = times[cursor - 1];
                const TimeNs after = times[cursor];
                if (after - before <= maxGap) {
                    const double w = double(t - before) / double(after - before);
                    const Eigen::Vector2d a = truth.p(cursor - 1);
                    partner = a + w * (truth.p(cursor) - a);
                }
            }
        } else {
            // Nearest of the two neighbours; strict for exact (< 0.5 ms), inclusive for nearest.
            std::size_t best = n;
            TimeNs bestDt = 0;
            // The earlier sample is tried first, so it wins a tie.
            for (const std::size_t j : { cursor == 0 ? n : cursor - 1, cursor }) {
                if (j >= n)
                    continue;
                const TimeNs dt = times[j] > t ? times[j] - t : t - times[j];
                if (best == n || dt < bestDt) {
                    best = j;
                    bestDt = dt;
                }
            }
            const bool within
                = settings.mode == AlignmentMode::Exact ? bestDt < tolerance : bestDt <= tolerance;
            if (best < n && within)
                partner = truth.p(best);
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
