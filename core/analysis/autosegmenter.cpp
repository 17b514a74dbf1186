#include "analysis/autosegmenter.h"

#include "analysis/prepareddata.h"
#include "analysis/rfsegmenter.h"

#include "tracking/immmode.h"
#include "tracking/modelregistry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skytrace {

namespace {

constexpr int kFeatures = 3; // speed, heading rate, tangential acceleration
// Noise floors of the features: below these a wiggle is not a manoeuvre (m/s, rad/s, m/s²).
constexpr double kFeatureFloor[kFeatures] = { 0.1, 0.005, 0.05 };
constexpr double kSegmentGapMs = 0.001; // a segment ends 1 ms before the next one starts

struct Block
{
    std::size_t begin = 0, end = 0; // samples [begin, end)
};

// Slope of v against t by least squares over the samples within ±half of t[i], for i in the block.
void localSlopes(std::span<const double> t, const std::vector<double> &v, const Block &block, double half,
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

// Cumulative sums for O(1) least-squares line costs of the features over any sample range.
class LineCosts
{
public:
    LineCosts(std::span<const double> t, const std::vector<double> (&features)[kFeatures],
        const double (&scale)[kFeatures], const Block &block)
    {
        const std::size_t n = block.end - block.begin;
        const double mid = 0.5 * (t[block.begin] + t[block.end - 1]);
        m_su.assign(n + 1, 0.0);
        m_suu.assign(n + 1, 0.0);
        for (auto &v : m_sy)
            v.assign(n + 1, 0.0);
        for (auto &v : m_suy)
            v.assign(n + 1, 0.0);
        for (auto &v : m_syy)
            v.assign(n + 1, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
            const double u = t[block.begin + k] - mid;
            m_su[k + 1] = m_su[k] + u;
            m_suu[k + 1] = m_suu[k] + u * u;
            for (int f = 0; f < kFeatures; ++f) {
                const double y = features[f][block.begin + k] / scale[f];
                m_sy[f][k + 1] = m_sy[f][k] + y;
                m_suy[f][k + 1] = m_suy[f][k] + u * y;
                m_syy[f][k + 1] = m_syy[f][k] + y * y;
            }
        }
    }

    // Σ over the features of the residual sum of squares of a line fitted to samples [a, b) (block
    // offsets), in units of the features' noise variance.
    double operator()(std::size_t a, std::size_t b) const noexcept
    {
        const double n = double(b - a);
        const double su = m_su[b] - m_su[a];
        const double uu = m_suu[b] - m_suu[a] - su * su / n;
        double cost = 0.0;
        for (int f = 0; f < kFeatures; ++f) {
            const double sy = m_sy[f][b] - m_sy[f][a];
            const double yy = m_syy[f][b] - m_syy[f][a] - sy * sy / n;
            const double uy = m_suy[f][b] - m_suy[f][a] - su * sy / n;
            cost += uu > 1e-12 ? yy - uy * uy / uu : yy;
        }
        return std::max(0.0, cost);
    }

private:
    std::vector<double> m_su, m_suu;
    std::vector<double> m_sy[kFeatures], m_suy[kFeatures], m_syy[kFeatures];
};

// PELT (Killick, Fearnhead & Eckley 2012) with a minimum segment length: the change points (block
// offsets, first one 0, last one n) minimising Σ cost + penalty per segment.
std::vector<std::size_t> pelt(const LineCosts &cost, std::size_t n, std::size_t minLength, double penalty)
{
    std::vector<double> best(n + 1, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> previous(n + 1, 0);
    best[0] = -penalty;
    std::vector<std::size_t> candidates;
    std::vector<double> values;
    for (std::size_t t = minLength; t <= n; ++t) {
        const std::size_t fresh = t - minLength;
        if (fresh == 0 || fresh >= minLength)
            candidates.push_back(fresh);
        values.resize(candidates.size());
        double f = std::numeric_limits<double>::infinity();
        std::size_t arg = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c) {
            values[c] = best[candidates[c]] + cost(candidates[c], t);
            if (values[c] + penalty < f) {
                f = values[c] + penalty;
                arg = candidates[c];
            }
        }
        best[t] = f;
        previous[t] = arg;
        // Pruning: a candidate that loses at t by more than the penalty never wins later.
        std::size_t kept = 0;
        for (std::size_t c = 0; c < candidates.size(); ++c)
            if (values[c] <= f)
                candidates[kept++] = candidates[c];
        candidates.resize(kept);
    }
    std::vector<std::size_t> cuts { n };
    for (std::size_t t = n; t > 0;) {
        t = previous[t];
        cuts.push_back(t);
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

std::vector<Segment> autoSegment(std::span<const double> t, std::span<const double> x,
    std::span<const double> y, const AutoSegmentSettings &settings)
{
    const std::size_t n = std::min({ t.size(), x.size(), y.size() });
    std::vector<Segment> out;
    if (n < 2)
        return out;

    // 1. Blocks between gaps.
    std::vector<Block> blocks;
    Block current { 0, 1 };
    for (std::size_t i = 1; i < n; ++i) {
        if (t[i] - t[i - 1] > settings.maxGapS) {
            blocks.push_back(current);
            current = { i, i + 1 };
        } else {
            current.end = i + 1;
        }
    }
    blocks.push_back(current);

    // 2. Features.
    const double half = 0.5 * settings.smoothingS;
    std::vector<double> vx(n), vy(n), xs(x.begin(), x.begin() + std::ptrdiff_t(n)),
        ys(y.begin(), y.begin() + std::ptrdiff_t(n));
    std::vector<double> features[kFeatures]
        = { std::vector<double>(n), std::vector<double>(n), std::vector<double>(n) };
    std::vector<double> heading(n);
    for (const Block &block : blocks) {
        localSlopes(t, xs, block, half, vx);
        localSlopes(t, ys, block, half, vy);
        double unwrapped = 0.0;
        for (std::size_t i = block.begin; i < block.end; ++i) {
            features[0][i] = std::hypot(vx[i], vy[i]);
            const double theta = std::atan2(vy[i], vx[i]);
            if (i == block.begin)
                unwrapped = theta;
            else
                unwrapped += std::remainder(theta - heading[i - 1], 2.0 * std::numbers::pi);
            heading[i] = theta;
            vx[i] = unwrapped; // reused: the unwrapped heading
        }
        localSlopes(t, vx, block, half, features[1]);
        for (std::size_t i = block.begin; i < block.end; ++i)
            if (features[0][i] < settings.hoverSpeedMps)
                features[1][i] = 0.0;
        localSlopes(t, features[0], block, half, features[2]);
    }

    // 3. Change points per block, 4. labels.
    const double medianStep = [&] {
        std::vector<double> d;
        for (std::size_t i = 1; i < n; ++i)
            if (t[i] - t[i - 1] <= settings.maxGapS)
                d.push_back(t[i] - t[i - 1]);
        if (d.empty())
            return 0.1;
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
        return std::max(1e-3, d[d.size() / 2]);
    }();
    const std::size_t window
        = std::max<std::size_t>(1, std::size_t(std::lround(settings.smoothingS / medianStep)));
    const std::size_t minLength
        = std::max<std::size_t>(2, std::size_t(std::lround(settings.minDurationS / medianStep)));
    AutoSegmentList list;
    for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
        const Block &block = blocks[bi];
        const std::size_t m = block.end - block.begin;
        const double blockEnd = t[block.end - 1];
        std::vector<std::size_t> cuts { 0, m };
        if (m >= 2 * minLength) {
            double scale[kFeatures];
            for (int f = 0; f < kFeatures; ++f)
                scale[f] = noiseLevel(features[f], block, window, kFeatureFloor[f]);
            const LineCosts cost(t, features, scale, block);
            // BIC with the effective sample size n / window (the features are local fits over a
            // window, so neighbouring samples are not independent): each segment costs 2 parameters
            // per feature and its start, ln(n / window) each, in units where a window's samples
            // count once — hence × window in the units of the cost.
            const double w = double(window);
            const double beta
                = settings.penalty * w * (2.0 * kFeatures + 1.0) * std::log(std::max(2.0, double(m) / w));
            cuts = pelt(cost, m, minLength, beta);
        }
        for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
            const std::size_t a = block.begin + cuts[c], b = block.begin + cuts[c + 1];
            const double start = t[a];
            const double end = b < block.end ? t[b] - kSegmentGapMs : blockEnd;
            double meanSpeed = 0.0;
            for (std::size_t i = a; i < b; ++i)
                meanSpeed += features[0][i] / double(b - a);
            const bool hover = b - a < 2 || meanSpeed < settings.hoverSpeedMps;
            // One hover, however the features wiggled inside it; moving neighbours stay apart (PELT
            // cut them for a reason).
            if (hover)
                list.hover(start, end, c > 0);
            else
                list.moving(start, end, bestModel(t, x, y, a, b, settings), false);
        }
        if (bi + 1 < blocks.size())
            list.gap(t[block.end - 1] + kSegmentGapMs, t[blocks[bi + 1].begin] - kSegmentGapMs);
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

void applyAutoSegmentation(Project &project, const PreparedData &data)
{
    if (!project.segmentation.automatic)
        return;
    if (project.segmentation.source == SegmentationSource::Rf)
        project.segments = autoSegmentFromRf(rfMeasurements(data), project.segmentation.rf).segments;
    else
        project.segments = autoSegment(data.truthT, data.truthX, data.truthY, project.segmentation.settings);
}

} // namespace skytrace
