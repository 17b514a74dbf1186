#include "analysis/autosegmenter.h"

#include "analysis/prepareddata.h"
#include "analysis/rfsegmenter.h"
#include "analysis/tuning.h"
#include "data/timestamp.h"

#include "tracking/immmode.h"
#include "tracking/modelregistry.h"
#include "util/progress.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>

namespace skytrace {

namespace {

constexpr int kFeatures = AutoSegmentFeatures::kFeatures;
// Noise floors of the features: below these a wiggle is not a manoeuvre (m/s, rad/s, m/s²).
constexpr double kFeatureFloor[kFeatures] = { 0.1, 0.005, 0.05 };
constexpr double kSegmentGapMs = 0.001; // a segment ends 1 ms before the next one starts
// A block longer than the look-back gets its cumulative sums in chunks of this many samples plus the
// look-back (see LineCosts); 2^17 samples at 10 Hz are 3.6 h.
constexpr std::size_t kChunk = std::size_t(1) << 17;
// Cost evaluations between looks at the cancel flag (a few milliseconds; counted in evaluations, not
// samples, as the unbounded search does ever more per sample).
constexpr std::size_t kPollEvery = std::size_t(1) << 20;

using Block = AutoSegmentFeatures::Block;

// Slope of v against t by least squares over the samples within ±half of t[i], for i in the block.
void localSlopes(std::span<const double> t, std::span<const double> v, const Block &block, double half,
    std::vector<double> &out)
{
    std::size_t lo = block.begin, hi = block.begin;
    for (std::size_t i = block.begin; i < block.end; ++i) {
        while (t[lo] < t[i] - half)
            ++lo;
        while (hi < block.end && t[hi] <= t[i] + half)
            ++hi;
        double st = 0, sv = 0, stt = 0, stv = 0;
        const double n = double(hi - lo);
        for (std::size_t j = lo; j < hi; ++j) {
            const double u = t[j] - t[i];
            st += u;
            sv += v[j];
            stt += u * u;
            stv += u * v[j];
        }
        const double den = n * stt - st * st;
        out[i] = n >= 2 && den > 0 ? (n * stv - st * sv) / den : 0.0;
    }
}

// Robust noise level of a smooth-ish series: MAD of the second differences at `lag` samples, /√6.
double noiseLevel(const std::vector<double> &f, const Block &block, std::size_t lag, double floor)
{
    std::vector<double> d;
    for (std::size_t i = block.begin + lag; i + lag < block.end; ++i)
        d.push_back(std::abs(f[i + lag] - 2.0 * f[i] + f[i - lag]));
    if (d.empty())
        return floor;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return std::max(floor, 1.4826 * d[d.size() / 2] / std::sqrt(6.0));
}

// Cumulative sums for O(1) least-squares line costs of the features over any sample range within
// [first, last] of a block (offsets in the block). Times count from the middle of that range: from
// far off, the cumulative Σu² would cancel away a short segment's Σ(u − ū)² (20 days at 10 Hz from the
// middle: Σu² ~ 1e19 against ~2e4 for 30 s), so a long block gets its sums chunk by chunk.
class LineCosts
{
public:
    LineCosts(std::span<const double> t, const AutoSegmentFeatures &features, const Block &block,
        std::size_t first, std::size_t last)
        : m_first(first)
        , m_sums(last - first + 1)
    {
        const double mid = 0.5 * (t[block.begin + first] + t[block.begin + last - 1]);
        for (std::size_t k = first; k < last; ++k) {
            const std::size_t i = block.begin + k;
            const Sums &p = m_sums[k - first];
            Sums &s = m_sums[k - first + 1];
            const double u = t[i] - mid;
            s.u = p.u + u;
            s.uu = p.uu + u * u;
            for (int f = 0; f < kFeatures; ++f) {
                const double y = features.features[f][i] / block.scale[f];
                s.y[f] = p.y[f] + y;
                s.uy[f] = p.uy[f] + u * y;
                s.yy[f] = p.yy[f] + y * y;
            }
        }
    }

    // Σ over the features of the residual sum of squares of a line fitted to samples [a, b) (block
    // offsets), in units of the features' noise variance.
    double operator()(std::size_t a, std::size_t b) const noexcept
    {
        const Sums &sa = m_sums[a - m_first], &sb = m_sums[b - m_first];
        // Two divisions, not ten: they are most of the search's time.
        const double inverse = 1.0 / double(b - a);
        const double su = sb.u - sa.u;
        const double uu = sb.uu - sa.uu - su * su * inverse;
        const double slope = uu > 1e-12 ? 1.0 / uu : 0.0;
        double cost = 0.0;
        for (int f = 0; f < kFeatures; ++f) {
            const double sy = sb.y[f] - sa.y[f];
            const double yy = sb.yy[f] - sa.yy[f] - sy * sy * inverse;
            const double uy = sb.uy[f] - sa.uy[f] - su * sy * inverse;
            cost += yy - uy * uy * slope;
        }
        return std::max(0.0, cost);
    }

private:
    struct Sums // one sample's cumulative sums side by side: a cost reads two of them
    {
        double u = 0, uu = 0;
        double y[kFeatures] {}, uy[kFeatures] {}, yy[kFeatures] {};
    };
    std::size_t m_first;
    std::vector<Sums> m_sums;
};

// Centred sums of a sample range (count, mean time, Σ(u − ū)², per feature the mean, Σ(y − ȳ)² and
// Σ(u − ū)(y − ȳ)): two of them combine exactly (Chan, Golub & LeVeque 1979), so a joined segment of any
// length gets its cost without the cancellation of cumulative sums.
struct Moments
{
    double n = 0, mu = 0, uu = 0;
    double my[kFeatures] {}, yy[kFeatures] {}, uy[kFeatures] {};

    static Moments of(std::span<const double> t, const AutoSegmentFeatures &features, const Block &block,
        std::size_t a, std::size_t b)
    {
        Moments m;
        m.n = double(b - a);
        for (std::size_t i = block.begin + a; i < block.begin + b; ++i) {
            m.mu += t[i];
            for (int f = 0; f < kFeatures; ++f)
                m.my[f] += features.features[f][i] / block.scale[f];
        }
        m.mu /= m.n;
        for (double &v : m.my)
            v /= m.n;
        for (std::size_t i = block.begin + a; i < block.begin + b; ++i) {
            const double u = t[i] - m.mu;
            m.uu += u * u;
            for (int f = 0; f < kFeatures; ++f) {
                const double y = features.features[f][i] / block.scale[f] - m.my[f];
                m.yy[f] += y * y;
                m.uy[f] += u * y;
            }
        }
        return m;
    }

    Moments &operator+=(const Moments &o) noexcept
    {
        const double total = n + o.n, w = n * o.n / total, du = o.mu - mu;
        uu += o.uu + du * du * w;
        mu += du * o.n / total;
        for (int f = 0; f < kFeatures; ++f) {
            const double dy = o.my[f] - my[f];
            yy[f] += o.yy[f] + dy * dy * w;
            uy[f] += o.uy[f] + du * dy * w;
            my[f] += dy * o.n / total;
        }
        n = total;
        return *this;
    }

    double cost() const noexcept // as LineCosts
    {
        double cost = 0.0;
        for (int f = 0; f < kFeatures; ++f)
            cost += uu > 1e-12 ? yy[f] - uy[f] * uy[f] / uu : yy[f];
        return std::max(0.0, cost);
    }
};

// A start of the last segment that PELT still weighs. Pruning: one whose segment ending at `end`
// loses by more than the penalty (F(c) + C(c, end) > F(end)) never wins at ends from end + minLength
// on, where `end` is a start allowed and, the cost being superadditive (C(c, e) ≥ C(c, end) +
// C(end, e)), always better; at the ends before that it may still win (the rule without the delay
// misses some optima), so it goes minLength steps later.
struct Candidate
{
    std::size_t at;
    std::size_t dominatedAt = std::numeric_limits<std::size_t>::max();

    // Its value at `end` against the best there; true when it can go before `next` (the next end).
    bool prune(double value, double f, std::size_t end, std::size_t next, std::size_t minLength) noexcept
    {
        if (value > f && dominatedAt == std::numeric_limits<std::size_t>::max())
            dominatedAt = end;
        return dominatedAt != std::numeric_limits<std::size_t>::max() && next >= dominatedAt + minLength;
    }
};

// PELT (Killick, Fearnhead & Eckley 2012) with a minimum segment length and, when lookback < n, no
// segment longer than lookback samples: the change points (block offsets, first one 0, last one n)
// minimising Σ cost + penalty per segment among those segmentations. Bounded, a step weighs at most
// lookback candidates, so the search is linear in n; unbounded it is quadratic wherever the optimum
// has long segments (smooth flight, where no candidate is pruned). Empty when cancelled.
std::vector<std::size_t> pelt(std::span<const double> t, const AutoSegmentFeatures &features,
    const Block &block, std::size_t lookback, ProgressReporter *progress)
{
    const std::size_t n = block.end - block.begin, minLength = features.minLength;
    const double penalty = block.penalty;
    const bool bounded = lookback < n;
    // Unbounded, one set of sums from the middle of the block; bounded, the sums of a chunk reach a
    // look-back before it (the oldest candidate's start).
    const std::size_t span = bounded ? std::min(n, lookback + kChunk) : n;
    std::optional<LineCosts> cost;
    std::size_t chunkEnd = 0;
    std::vector<double> best(n + 1, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> previous(n + 1, 0);
    best[0] = -penalty;
    std::vector<Candidate> candidates;
    std::vector<double> values;
    std::size_t work = 0;
    for (std::size_t end = minLength; end <= n; ++end) {
        if (end > chunkEnd) {
            const std::size_t first = bounded ? end - std::min(end, lookback) : 0;
            chunkEnd = std::min(n, first + span);
            cost.emplace(t, features, block, first, chunkEnd);
        }
        const std::size_t fresh = end - minLength;
        if (fresh == 0 || fresh >= minLength)
            candidates.push_back({ fresh });
        if ((work += candidates.size()) >= kPollEvery) {
            work = 0;
            if (ProgressReporter::isCancelled(progress))
                return {};
            if (progress)
                progress->report(double(end) / double(n));
        }
        values.resize(candidates.size());
        double f = std::numeric_limits<double>::infinity();
        std::size_t arg = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c) {
            values[c] = best[candidates[c].at] + (*cost)(candidates[c].at, end);
            if (values[c] + penalty < f) {
                f = values[c] + penalty;
                arg = candidates[c].at;
            }
        }
        best[end] = f;
        previous[end] = arg;
        // Bounded, a candidate that would start a segment longer than the look-back at the next step
        // goes.
        std::size_t kept = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c)
            if (!candidates[c].prune(values[c], f, end, end + 1, minLength)
                && (!bounded || candidates[c].at + lookback > end))
                candidates[kept++] = candidates[c];
        candidates.resize(kept);
    }
    std::vector<std::size_t> cuts { n };
    for (std::size_t end = n; end > 0;) {
        end = previous[end];
        cuts.push_back(end);
    }
    std::reverse(cuts.begin(), cuts.end());
    return cuts;
}

// Joins neighbouring segments, the largest decrease of the objective first, while a join decreases
// it by more than `tolerance` (rounding): what puts a smooth stretch that the bounded look-back had to
// cut back in one piece. Returns the objective Σ cost + penalty of the result.
double joinNeighbours(std::span<const double> t, const AutoSegmentFeatures &features, const Block &block,
    std::vector<std::size_t> &cuts, double tolerance)
{
    const std::size_t k = cuts.size() - 1; // segments; k marks "none" below
    const double penalty = block.penalty;
    std::vector<Moments> moments(k);
    std::vector<double> costs(k);
    std::vector<std::size_t> next(k), previous(k);
    std::vector<unsigned> version(k, 0);
    for (std::size_t i = 0; i < k; ++i) {
        moments[i] = Moments::of(t, features, block, cuts[i], cuts[i + 1]);
        costs[i] = moments[i].cost();
        next[i] = i + 1;
        previous[i] = i == 0 ? k : i - 1;
    }
    struct Join
    {
        double gain;
        std::size_t left;
        unsigned leftVersion, rightVersion;
        bool operator<(const Join &o) const noexcept { return gain < o.gain; }
    };
    std::priority_queue<Join> joins;
    const auto consider = [&](std::size_t left) {
        if (left == k || next[left] == k)
            return;
        const std::size_t right = next[left];
        Moments joined = moments[left];
        joined += moments[right];
        const double gain = costs[left] + costs[right] + penalty - joined.cost();
        if (gain > tolerance)
            joins.push({ gain, left, version[left], version[right] });
    };
    for (std::size_t i = 0; i + 1 < k; ++i)
        consider(i);
    std::vector<char> alive(k, 1);
    while (!joins.empty()) {
        const Join j = joins.top();
        joins.pop();
        const std::size_t right = next[j.left];
        if (!alive[j.left] || j.leftVersion != version[j.left] || right == k
            || j.rightVersion != version[right])
            continue; // one of the two has changed since
        moments[j.left] += moments[right];
        costs[j.left] = moments[j.left].cost();
        ++version[j.left];
        alive[right] = 0;
        next[j.left] = next[right];
        if (next[right] != k)
            previous[next[right]] = j.left;
        consider(previous[j.left]);
        consider(j.left);
    }
    double objective = 0.0;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < k; ++i)
        if (alive[i]) {
            cuts[kept++] = cuts[i];
            objective += costs[i] + penalty;
        }
    cuts[kept++] = cuts[k];
    cuts.resize(kept);
    return objective;
}

// Cumulative sums at chosen positions of a block only (the second pass weighs segments of any length
// between them, which LineCosts' chunks cannot), in long double from the block's middle: its 64-bit
// mantissa keeps a 30 s segment's Σ(u − ū)² to ~1e-4 even 10 days away from the middle.
class PositionCosts
{
public:
    PositionCosts(std::span<const double> t, const AutoSegmentFeatures &features, const Block &block,
        const std::vector<std::size_t> &positions)
        : m_sums(positions.size())
    {
        const long double mid = 0.5L * ((long double)t[block.begin] + t[block.end - 1]);
        Sums s;
        std::size_t k = 0;
        for (std::size_t p = 0; p < positions.size(); ++p) {
            for (; k < positions[p]; ++k) {
                const std::size_t i = block.begin + k;
                const long double u = t[i] - mid;
                s.n += 1;
                s.u += u;
                s.uu += u * u;
                for (int f = 0; f < kFeatures; ++f) {
                    const long double y = features.features[std::size_t(f)][i] / block.scale[std::size_t(f)];
                    s.y[f] += y;
                    s.uy[f] += u * y;
                    s.yy[f] += y * y;
                }
            }
            m_sums[p] = s;
        }
    }

    // As LineCosts, from positions[a] to positions[b] (indices, a < b).
    double operator()(std::size_t a, std::size_t b) const noexcept
    {
        const Sums &sa = m_sums[a], &sb = m_sums[b];
        const long double n = sb.n - sa.n;
        const long double su = sb.u - sa.u;
        const long double uu = sb.uu - sa.uu - su * su / n;
        long double cost = 0.0;
        for (int f = 0; f < kFeatures; ++f) {
            const long double sy = sb.y[f] - sa.y[f];
            const long double yy = sb.yy[f] - sa.yy[f] - sy * sy / n;
            const long double uy = sb.uy[f] - sa.uy[f] - su * sy / n;
            cost += uu > 1e-12L ? yy - uy * uy / uu : yy;
        }
        return double(std::max(0.0L, cost));
    }

private:
    struct Sums
    {
        long double n = 0, u = 0, uu = 0;
        long double y[kFeatures] {}, uy[kFeatures] {}, yy[kFeatures] {};
    };
    std::vector<Sums> m_sums;
};

// The second pass: PELT over the segmentations whose change points are among `positions` (sorted
// block offsets, 0 first, n last) and whose segments are at most lookback long or start within
// `reach` of one of the last kAnchors `anchors` (sorted change points) before their end — so a step
// weighs at most lookback + kAnchors · (2 reach + 1) candidates. The change points (block offsets),
// empty when cancelled.
constexpr std::size_t kAnchors = 3;
constexpr int kRounds = 10; // of the second pass, each lowering the objective (one or two in the tests)
std::vector<std::size_t> peltAmong(std::span<const double> t, const AutoSegmentFeatures &features,
    const Block &block, const std::vector<std::size_t> &positions, const std::vector<std::size_t> &anchors,
    std::size_t lookback, std::size_t reach, ProgressReporter *progress)
{
    const std::size_t m = positions.size(), minLength = features.minLength;
    const double penalty = block.penalty;
    const PositionCosts cost(t, features, block, positions);
    std::vector<double> best(m, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> previous(m, 0);
    best[0] = -penalty;
    std::vector<Candidate> candidates; // `at`: indices into positions
    std::vector<double> values;
    std::size_t pending = 0, anchor = 0, work = 0;
    for (std::size_t e = 1; e < m; ++e) {
        const std::size_t end = positions[e];
        for (; pending < e && positions[pending] + minLength <= end; ++pending)
            if (best[pending] < std::numeric_limits<double>::infinity())
                candidates.push_back({ pending });
        for (; anchor < anchors.size() && anchors[anchor] <= end; ++anchor) { }
        const std::size_t oldest = anchor >= kAnchors
            ? anchors[anchor - kAnchors] - std::min(anchors[anchor - kAnchors], reach)
            : 0;
        std::size_t kept = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c)
            if (end - positions[candidates[c].at] <= lookback || positions[candidates[c].at] >= oldest)
                candidates[kept++] = candidates[c];
        candidates.resize(kept);
        if ((work += candidates.size()) >= kPollEvery) {
            work = 0;
            if (ProgressReporter::isCancelled(progress))
                return {};
            if (progress)
                progress->report(double(end) / double(positions.back()));
        }
        values.resize(candidates.size());
        double f = std::numeric_limits<double>::infinity();
        std::size_t arg = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c) {
            values[c] = best[candidates[c].at] + cost(candidates[c].at, e);
            if (values[c] + penalty < f) {
                f = values[c] + penalty;
                arg = candidates[c].at;
            }
        }
        best[e] = f;
        previous[e] = arg;
        kept = 0;
        const std::size_t next = e + 1 < m ? positions[e + 1] : end + 1;
        for (std::size_t c = 0; c < candidates.size(); ++c)
            if (!candidates[c].prune(values[c], f, end, next, minLength))
                candidates[kept++] = candidates[c];
        candidates.resize(kept);
    }
    std::vector<std::size_t> cuts { positions[m - 1] };
    for (std::size_t e = m - 1; e > 0;) {
        e = previous[e];
        cuts.push_back(positions[e]);
    }
    std::reverse(cuts.begin(), cuts.end());
    return cuts;
}

// The truth in [a, b) taken every labelStepS, labelled by its most likely model.
SegmentModel bestModel(std::span<const double> t, std::span<const double> x, std::span<const double> y,
    std::size_t a, std::size_t b, const AutoSegmentSettings &settings)
{
    std::vector<Measurement> picks { { t[a], { x[a], y[a] } } };
    for (std::size_t i = a + 1; i < b; ++i)
        if (t[i] - picks.back().t >= settings.labelStepS - 1e-9)
            picks.push_back({ t[i], { x[i], y[i] } });
    const double r = settings.truthSigmaM * settings.truthSigmaM;
    return mostLikelyModel(picks, { r, r });
}

} // namespace

SegmentModel mostLikelyModel(std::span<const Measurement> z, const MeasurementNoise &r)
{
    constexpr int kBurnIn = 3; // the first innovations measure the prior, not the model
    SegmentModel winner = MotionModel::CV;
    if (z.empty())
        return winner;
    double winnerScore = -std::numeric_limits<double>::infinity();
    for (const ModelInfo &m : motionModels()) {
        if (!m.inImm)
            continue;
        // q by maximum likelihood over a grid (per axis alike; the third parameter too, if any).
        const std::vector<double> thirds
            = m.third ? std::vector<double> { 1e-4, 1e-3, 1e-2 } : std::vector<double> { 0.0 };
        double bestLogLikelihood = -std::numeric_limits<double>::infinity();
        for (double q : { 0.01, 0.1, 1.0, 10.0 })
            for (double third : thirds) {
                const ProcessNoise pn { q, q, third };
                auto mode = m.makeImmMode(pn, NoiseConvention::Continuous, r, FilterInit {});
                mode->initialize(z[0].z);
                double ll = 0.0;
                for (std::size_t k = 1; k < z.size(); ++k) {
                    const double step = mode->step(z[k].t - z[k - 1].t, z[k].z);
                    if (int(k) > kBurnIn)
                        ll += step;
                }
                bestLogLikelihood = std::max(bestLogLikelihood, ll);
            }
        const double n = std::max(1.0, double(z.size()) - kBurnIn);
        const double score = bestLogLikelihood - 0.5 * m.stateSize() * std::log(n);
        if (score > winnerScore) {
            winnerScore = score;
            winner = m.id;
        }
    }
    return winner;
}

double autoSegmentMaxGapS(std::span<const double> t, const AutoSegmentSettings &settings)
{
    if (settings.maxGapS)
        return *settings.maxGapS;
    std::vector<double> steps;
    steps.reserve(t.size());
    for (std::size_t i = 1; i < t.size(); ++i)
        steps.push_back(t[i] - t[i - 1]);
    if (steps.empty())
        return kDefaultMaxGapS;
    const auto middle = steps.begin() + std::ptrdiff_t(steps.size() / 2);
    std::nth_element(steps.begin(), middle, steps.end());
    return std::max(kDefaultMaxGapS, kDefaultMaxGapFactor * *middle);
}

AutoSegmentFeatures autoSegmentFeatures(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings)
{
    const std::size_t n = std::min({ t.size(), x.size(), y.size() });
    AutoSegmentFeatures out;
    if (n < 2)
        return out;
    const double maxGapS = autoSegmentMaxGapS(t.first(n), settings);

    // 1. Blocks between gaps.
    std::vector<Block> &blocks = out.blocks;
    Block current { 0, 1 };
    for (std::size_t i = 1; i < n; ++i) {
        if (t[i] - t[i - 1] > maxGapS) {
            blocks.push_back(current);
            current = { i, i + 1 };
        } else {
            current.end = i + 1;
        }
    }
    blocks.push_back(current);

    // 2. Features.
    const double half = 0.5 * settings.smoothingS;
    std::vector<double> vx(n), vy(n);
    auto &features = out.features;
    for (auto &f : features)
        f.resize(n);
    for (const Block &block : blocks) {
        localSlopes(t, x, block, half, vx);
        localSlopes(t, y, block, half, vy);
        double unwrapped = 0.0, heading = 0.0;
        for (std::size_t i = block.begin; i < block.end; ++i) {
            features[0][i] = std::hypot(vx[i], vy[i]);
            const double theta = std::atan2(vy[i], vx[i]);
            if (i == block.begin)
                unwrapped = theta;
            else
                unwrapped += std::remainder(theta - heading, 2.0 * std::numbers::pi);
            heading = theta;
            vx[i] = unwrapped; // reused: the unwrapped heading
        }
        localSlopes(t, vx, block, half, features[1]);
        for (std::size_t i = block.begin; i < block.end; ++i)
            if (features[0][i] < settings.hoverSpeedMps)
                features[1][i] = 0.0;
        localSlopes(t, features[0], block, half, features[2]);
    }

    // What step 3 needs per block.
    out.stepS = [&] {
        std::vector<double> d;
        for (std::size_t i = 1; i < n; ++i)
            if (t[i] - t[i - 1] <= maxGapS)
                d.push_back(t[i] - t[i - 1]);
        if (d.empty())
            return 0.1;
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
        return std::max(1e-3, d[d.size() / 2]);
    }();
    const std::size_t window
        = std::max<std::size_t>(1, std::size_t(std::lround(settings.smoothingS / out.stepS)));
    out.minLength = std::max<std::size_t>(2, std::size_t(std::lround(settings.minDurationS / out.stepS)));
    for (Block &block : blocks) {
        const std::size_t m = block.end - block.begin;
        block.searched = m >= 2 * out.minLength;
        if (!block.searched)
            continue;
        for (int f = 0; f < kFeatures; ++f)
            block.scale[std::size_t(f)]
                = noiseLevel(features[std::size_t(f)], block, window, kFeatureFloor[f]);
        // BIC with the effective sample size n / window (the features are local fits over a window,
        // so neighbouring samples are not independent): each segment costs 2 parameters per feature
        // and its start, ln(n / window) each, in units where a window's samples count once — hence
        // × window in the units of the cost.
        const double w = double(window);
        block.penalty
            = settings.penalty * w * (2.0 * kFeatures + 1.0) * std::log(std::max(2.0, double(m) / w));
    }
    return out;
}

AutoSegmentCuts autoSegmentChangePoints(std::span<const double> t, const AutoSegmentFeatures &features,
    std::size_t blockIndex, const AutoSegmentSearch &search)
{
    const Block &block = features.blocks[blockIndex];
    const std::size_t n = block.end - block.begin, minLength = features.minLength;
    AutoSegmentCuts out;
    if (!block.searched) {
        out.cuts = { 0, n };
        return out; // no penalty and no scale: no objective
    }
    // The look-back in samples, from the data rate; at least four minimum lengths, so that the bounded
    // segmentations are plenty (any length from two minimum lengths on is a sum of allowed ones).
    const double samples = search.maxLookbackS / features.stepS;
    const std::size_t lookback
        = samples >= double(n) ? n : std::max(4 * minLength, std::size_t(std::max(0.0, std::round(samples))));
    std::vector<std::size_t> cuts = [&] {
        // The first pass is nearly all of the time; the second shows as the last tenth.
        const ProgressReporter::Range range(search.progress, 0.0, 0.9);
        return pelt(t, features, block, lookback, search.progress);
    }();
    if (cuts.empty())
        return out; // cancelled
    if (lookback >= n) {
        out.objective = 0.0;
        for (std::size_t c = 0; c + 1 < cuts.size(); ++c)
            out.objective += Moments::of(t, features, block, cuts[c], cuts[c + 1]).cost() + block.penalty;
        out.cuts = std::move(cuts);
        return out;
    }
    // Join what the look-back cut. The change points beside a joined segment were placed for pieces
    // of at most the look-back: a second pass weighs again every position within `reach` of them,
    // with segments of any length between them (the other change points stay candidates as they
    // are), and again around where it moved them, while that lowers the objective.
    const double tolerance = 1e-9 * block.penalty;
    out.objective = joinNeighbours(t, features, block, cuts, tolerance);
    const std::size_t reach = std::max(2 * minLength, lookback / 8);
    for (int round = 0; round < kRounds; ++round) {
        // Windows around the change points within a look-back of a segment longer than it (moving one
        // moves its neighbours' best places too).
        const std::size_t k = cuts.size() - 1;
        std::vector<std::size_t> near(k + 1, std::numeric_limits<std::size_t>::max()); // to a long one
        for (std::size_t c = 1, last = 0; c < k; ++c) {
            if (cuts[c] - cuts[c - 1] > lookback)
                last = c;
            if (last)
                near[c] = cuts[c] - cuts[last];
        }
        for (std::size_t c = k - 1, next = 0; c > 0; --c) {
            if (cuts[c + 1] - cuts[c] > lookback)
                next = c;
            if (next)
                near[c] = std::min(near[c], cuts[next] - cuts[c]);
        }
        std::vector<std::size_t> positions { 0 };
        bool joined = false;
        for (std::size_t c = 1; c < k; ++c) {
            const bool window = near[c] <= lookback;
            joined = joined || window;
            const std::size_t from
                = window ? std::max(minLength, cuts[c] - std::min(cuts[c], reach)) : cuts[c];
            const std::size_t to = window ? std::min(n - minLength, cuts[c] + reach) : cuts[c];
            for (std::size_t p = std::max(from, positions.back() + 1); p <= to; ++p)
                positions.push_back(p);
        }
        if (!joined)
            break;
        positions.push_back(n);
        const std::vector<std::size_t> anchors(cuts.begin() + 1, cuts.end() - 1);
        const ProgressReporter::Range range(search.progress, 0.9 + 0.01 * round, 0.91 + 0.01 * round);
        std::vector<std::size_t> again
            = peltAmong(t, features, block, positions, anchors, lookback, reach, search.progress);
        if (again.empty())
            return out; // cancelled
        const double objective = joinNeighbours(t, features, block, again, tolerance);
        if (!(objective < out.objective - tolerance))
            break;
        out.objective = objective;
        cuts = std::move(again);
    }
    out.cuts = std::move(cuts);
    return out;
}

std::vector<Segment> autoSegment(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings, const AutoSegmentSearch &search)
{
    ProgressReporter *const progress = search.progress;
    const AutoSegmentFeatures features = [&] {
        const ProgressReporter::Range range(progress, 0.0, 0.05);
        return autoSegmentFeatures(t, x, y, settings);
    }();
    if (features.blocks.empty() || ProgressReporter::isCancelled(progress))
        return {};
    const double n = double(features.blocks.back().end);

    // 3. Change points per block, 4. labels.
    AutoSegmentList list;
    for (std::size_t bi = 0; bi < features.blocks.size(); ++bi) {
        const Block &block = features.blocks[bi];
        const double blockEnd = t[block.end - 1];
        const double from = 0.05 + 0.95 * double(block.begin) / n, to = 0.05 + 0.95 * double(block.end) / n;
        std::vector<std::size_t> cuts;
        {
            const ProgressReporter::Range range(progress, from, from + 0.8 * (to - from));
            cuts = autoSegmentChangePoints(t, features, bi, search).cuts;
        }
        if (cuts.empty())
            return {}; // cancelled
        for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
            if (ProgressReporter::isCancelled(progress))
                return {};
            if (progress && c % 64 == 0)
                progress->report(from + (0.8 + 0.2 * double(c) / double(cuts.size())) * (to - from));
            const std::size_t a = block.begin + cuts[c], b = block.begin + cuts[c + 1];
            const double start = t[a];
            // The gap as its decimal (roundedToNs): no float noise in the saved boundary.
            const double end = b < block.end ? roundedToNs(t[b] - kSegmentGapMs) : blockEnd;
            double meanSpeed = 0.0;
            for (std::size_t i = a; i < b; ++i)
                meanSpeed += features.features[0][i] / double(b - a);
            const bool hover = b - a < 2 || meanSpeed < settings.hoverSpeedMps;
            // One hover, however the features wiggled inside it; moving neighbours stay apart (PELT
            // cut them for a reason).
            if (hover)
                list.hover(start, end, c > 0);
            else
                list.moving(start, end, bestModel(t, x, y, a, b, settings), false);
        }
        if (bi + 1 < features.blocks.size())
            list.gap(roundedToNs(t[block.end - 1] + kSegmentGapMs),
                roundedToNs(t[features.blocks[bi + 1].begin] - kSegmentGapMs));
        if (progress)
            progress->report(to);
    }
    return list.take();
}

bool AutoSegmentList::continues(SegmentModel model, bool hover, bool joinable) const
{
    if (!joinable || m_segments.empty())
        return false;
    const Segment &previous = m_segments.back();
    return previous.model == model
        && (!hover || previous.name.startsWith(QLatin1String("hover"))); // never a hover into a gap
}

void AutoSegmentList::add(double startS, double endS, SegmentModel model, const QString &name)
{
    Segment s;
    s.startS = startS;
    s.endS = endS;
    s.model = model;
    s.name = name;
    m_segments.push_back(s);
}

void AutoSegmentList::moving(double startS, double endS, SegmentModel model, bool joinable)
{
    if (continues(model, false, joinable))
        m_segments.back().endS = endS;
    else
        add(startS, endS, model, QStringLiteral("S%1").arg(++m_named));
}

void AutoSegmentList::hover(double startS, double endS, bool joinable)
{
    if (continues(SegmentModel::Excluded, true, joinable))
        m_segments.back().endS = endS;
    else
        add(startS, endS, SegmentModel::Excluded, QStringLiteral("hover %1").arg(++m_hovers));
}

void AutoSegmentList::gap(double startS, double endS)
{
    add(startS, endS, SegmentModel::Excluded, QStringLiteral("gap %1").arg(++m_gaps));
}

double segmentDurationForPoints(const PreparedData &data, double maxErrorM, int points)
{
    std::vector<double> t;
    t.reserve(data.alignment.pairs.size());
    for (const PairedPoint &pair : data.alignment.pairs)
        if ((pair.estimate - pair.truth).norm() <= maxErrorM)
            t.push_back(data.toSeconds(pair.t));
    if (t.size() < 2 || points <= 0)
        return 0.0;
    std::vector<double> steps(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i)
        steps[i - 1] = t[i] - t[i - 1];
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double longest = 10.0 * sorted[sorted.size() / 2];
    double covered = 0.0;
    int kept = 0;
    for (double d : steps)
        if (d <= longest) {
            covered += d;
            ++kept;
        }
    if (kept == 0 || !(covered > 0.0))
        return 0.0;
    return double(points) * covered / double(kept);
}

SegmentationSettings withMinimumPoints(
    SegmentationSettings settings, const PreparedData &data, double maxErrorM, int points)
{
    settings.settings.minDurationS
        = std::max(settings.settings.minDurationS, segmentDurationForPoints(data, maxErrorM, points));
    settings.rf.minDurationS = std::max(settings.rf.minDurationS,
        segmentDurationForPoints(data, std::numeric_limits<double>::infinity(), points));
    return settings;
}

int minimumAutoSegmentPoints(const Project &project)
{
    return minimumTuningPointsForAnyModel(project.tuning && project.tuning->tuneR);
}

void applyAutoSegmentation(Project &project, const PreparedData &data)
{
    if (!project.segmentation.automatic)
        return;
    const SegmentationSettings settings
        = withMinimumPoints(project.segmentation, data, project.maxErrorM, minimumAutoSegmentPoints(project));
    if (settings.source == SegmentationSource::Rf)
        project.segments = autoSegmentFromRf(rfMeasurements(data), settings.rf).segments;
    else
        project.segments = autoSegment(data.truthT, data.truthX, data.truthY, settings.settings);
}

} // namespace skytrace
