#include "analysis/rfsegmenter.h"

#include "analysis/autosegmenter.h"
#include "analysis/errorstatistics.h"
#include "analysis/prepareddata.h"
#include "data/timestamp.h"

#include "tracking/immfilter.h"
#include "tracking/modelregistry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kSegmentGapS = 0.001; // a segment ends 1 ms before the next one starts
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinSigmaM = 0.5; // R never below (0.5 m)² per axis

// 1. The Hampel screen in 2-D: distance of each estimate from the per-axis median of its neighbours
// (the estimate itself left out, so a glitch does not pull its own reference).
std::vector<char> screenOutliers(std::span<const Measurement> m, const RfSegmentSettings &settings)
{
    const std::size_t n = m.size();
    const std::size_t h = std::size_t(std::max(1, settings.outlierHalfWindow));
    std::vector<double> distance(n), xs, ys;
    for (std::size_t i = 0; i < n; ++i) {
        xs.clear();
        ys.clear();
        const std::size_t lo = i >= h ? i - h : 0, hi = std::min(n, i + h + 1);
        for (std::size_t j = lo; j < hi; ++j)
            if (j != i) {
                xs.push_back(m[j].z.x());
                ys.push_back(m[j].z.y());
            }
        distance[i] = std::hypot(m[i].z.x() - medianInPlace(xs), m[i].z.y() - medianInPlace(ys));
    }
    std::vector<double> order = distance;
    const double spread = 1.4826 * medianInPlace(order);
    const double limit = std::max(settings.outlierFloorM, settings.outlierK * spread);
    std::vector<char> outlier(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        outlier[i] = !(distance[i] <= limit) ? 1 : 0;
    return outlier;
}

// 2. R per axis: residual of each kept estimate against the line through its kept neighbours,
// e = z_i − (b z_{i−1} + a z_{i+1}) with a + b = 1, whose variance is σ²(1 + a² + b²) for white noise.
MeasurementNoise estimateR(const std::vector<Measurement> &kept)
{
    std::vector<double> ex, ey;
    for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
        const double span = kept[i + 1].t - kept[i - 1].t;
        if (!(span > 0.0))
            continue;
        const double a = (kept[i].t - kept[i - 1].t) / span, b = 1.0 - a;
        const Eigen::Vector2d e
            = (kept[i].z - (b * kept[i - 1].z + a * kept[i + 1].z)) / std::sqrt(1.0 + a * a + b * b);
        ex.push_back(std::abs(e.x()));
        ey.push_back(std::abs(e.y()));
    }
    const auto sigma = [](std::vector<double> &e) {
        const double s = 1.4826 * medianInPlace(e);
        return std::isfinite(s) ? std::max(kMinSigmaM, s) : 10.0;
    };
    const double sx = sigma(ex), sy = sigma(ey);
    return { sx * sx, sy * sy };
}

using Probabilities = std::array<double, kMotionModelCount>;
using ProbabilityVector = Eigen::Matrix<double, kMotionModelCount, 1>;

// Centred moving average over ±half seconds of a series sampled at times t (two-pointer window).
template<typename Value>
std::vector<Value> movingAverage(
    const std::vector<double> &t, const std::vector<Value> &v, double half, Value zero)
{
    std::vector<Value> out(v.size(), zero);
    std::size_t lo = 0, hi = 0;
    Value sum = zero;
    for (std::size_t i = 0; i < v.size(); ++i) {
        while (hi < v.size() && t[hi] <= t[i] + half)
            sum += v[hi++];
        while (t[lo] < t[i] - half)
            sum -= v[lo++];
        out[i] = sum / double(hi - lo);
    }
    return out;
}

// Speed from least-squares line fits of x and y against t over ±half seconds around each sample:
// at 1 Hz with metres of noise far steadier than the filter's velocity (hover detection).
std::vector<double> fittedSpeed(const std::vector<Measurement> &z, double half)
{
    std::vector<double> out(z.size(), 0.0);
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 0; i < z.size(); ++i) {
        while (z[lo].t < z[i].t - half)
            ++lo;
        while (hi < z.size() && z[hi].t <= z[i].t + half)
            ++hi;
        double su = 0, suu = 0;
        Eigen::Vector2d sp = Eigen::Vector2d::Zero(), sup = Eigen::Vector2d::Zero();
        const double n = double(hi - lo);
        for (std::size_t j = lo; j < hi; ++j) {
            const double u = z[j].t - z[i].t;
            su += u;
            suu += u * u;
            sp += z[j].z;
            sup += u * z[j].z;
        }
        const double den = n * suu - su * su;
        out[i] = n >= 2 && den > 0 ? ((n * sup - su * sp) / den).norm() : 0.0;
    }
    return out;
}

int leadingMode(const ProbabilityVector &p)
{
    int best = 0;
    p.maxCoeff(&best);
    return best;
}

constexpr int kHover = -1;

// A run of kept estimates [begin, end) with one label (a mode index or kHover).
struct Run
{
    std::size_t begin = 0, end = 0;
    int label = 0;
};

} // namespace

RfSegmentation autoSegmentFromRf(std::span<const Measurement> measurements, const RfSegmentSettings &settings)
{
    return autoSegmentFromRf(measurements, settings, ImmSettings {});
}

RfSegmentation autoSegmentFromRf(
    std::span<const Measurement> measurements, const RfSegmentSettings &settings, const ImmSettings &immBase)
{
    RfSegmentation out;
    const std::size_t n = measurements.size();
    Probabilities nanProbabilities;
    nanProbabilities.fill(kNoValue);
    out.probability.assign(n, nanProbabilities);
    out.speedMps.assign(n, kNoValue);
    out.outlier.assign(n, 0);
    if (n < 5)
        return out;

    out.outlier = screenOutliers(measurements, settings);
    std::vector<Measurement> kept;
    std::vector<std::size_t> index; // kept → measurement
    for (std::size_t i = 0; i < n; ++i)
        if (!out.outlier[i]) {
            kept.push_back(measurements[i]);
            index.push_back(i);
        }
    if (kept.size() < 5)
        return out;
    out.r = estimateR(kept);

    ImmSettings imm = immBase;
    imm.r = out.r;
    imm.pStay = settings.pStay;
    if (validate(imm))
        return out;
    std::vector<ImmPoint> filtered, backward;
    runImm(kept, imm, filtered);
    // The same IMM backwards in time (t → −t; every mode set is symmetric under it: a turn at +ω₀
    // runs backwards as one at −ω₀, an acceleration as a deceleration): its mode probabilities at an
    // estimate use the estimates after it, the forward run's those before it.
    std::vector<Measurement> reversed(kept.rbegin(), kept.rend());
    for (Measurement &m : reversed)
        m.t = -m.t;
    runImm(reversed, imm, backward);
    std::reverse(backward.begin(), backward.end());

    std::vector<double> t(kept.size());
    const std::vector<double> speed = fittedSpeed(kept, 0.5 * settings.speedWindowS);
    std::vector<ProbabilityVector> probability(kept.size());
    // Per estimate μ ∝ μ_forward · μ_backward / μ̄ (μ̄ the flight's mean, standing for the prior the
    // two runs share): the two-filter form of the smoothed mode probability, without the lag of the
    // forward run (on the 50 flights of tst_rfsegmenter: 53 % of the flown time right against 49 %,
    // boundaries within 3 s 40 % against 34 %; docs/imm.md).
    ProbabilityVector prior = ProbabilityVector::Zero();
    for (const ImmPoint &p : filtered)
        prior += Eigen::Map<const ProbabilityVector>(p.modeProbability.data());
    for (std::size_t k = 0; k < kept.size(); ++k) {
        t[k] = kept[k].t;
        const ProbabilityVector f = Eigen::Map<const ProbabilityVector>(filtered[k].modeProbability.data());
        const ProbabilityVector b = Eigen::Map<const ProbabilityVector>(backward[k].modeProbability.data());
        ProbabilityVector c = ProbabilityVector::Zero();
        for (int i = 0; i < kMotionModelCount; ++i)
            if (prior[i] > 0.0)
                c[i] = f[i] * b[i] / prior[i];
        probability[k] = c.sum() > 0.0 && c.allFinite() ? (c / c.sum()).eval() : f;
    }

    // Blocks between gaps; within each, smoothing, hysteresis, runs.
    std::vector<std::pair<std::size_t, std::size_t>> blocks;
    std::size_t blockBegin = 0;
    for (std::size_t k = 1; k <= kept.size(); ++k)
        if (k == kept.size() || t[k] - t[k - 1] > settings.maxGapS) {
            blocks.emplace_back(blockBegin, k);
            blockBegin = k;
        }

    const double half = 0.5 * settings.smoothingS;
    AutoSegmentList list;
    for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
        const auto [b0, b1] = blocks[bi];
        const std::vector<double> bt(t.begin() + std::ptrdiff_t(b0), t.begin() + std::ptrdiff_t(b1));
        const auto smoothP = movingAverage(bt,
            std::vector<ProbabilityVector>(
                probability.begin() + std::ptrdiff_t(b0), probability.begin() + std::ptrdiff_t(b1)),
            half, ProbabilityVector::Zero().eval());
        const std::vector<double> smoothV(
            speed.begin() + std::ptrdiff_t(b0), speed.begin() + std::ptrdiff_t(b1));
        const std::size_t m = b1 - b0;
        for (std::size_t k = 0; k < m; ++k) {
            Eigen::Map<ProbabilityVector>(out.probability[index[b0 + k]].data()) = smoothP[k];
            out.speedMps[index[b0 + k]] = smoothV[k];
        }

        // Per estimate: hover, or the leading mode with hysteresis.
        std::vector<int> label(m);
        int current = leadingMode(smoothP[0]);
        for (std::size_t k = 0; k < m; ++k) {
            const int lead = leadingMode(smoothP[k]);
            if (smoothP[k][lead] > smoothP[k][current] + settings.hysteresis)
                current = lead;
            label[k] = smoothV[k] < settings.hoverSpeedMps ? kHover : current;
        }
        std::vector<Run> runs;
        for (std::size_t k = 0; k < m; ++k)
            if (runs.empty() || runs.back().label != label[k])
                runs.push_back({ k, k + 1, label[k] });
            else
                runs.back().end = k + 1;

        // Merge the shortest run under the minimum duration into its longer neighbour, until none is.
        const auto duration = [&](const Run &r) {
            // A run stands for the time from its first estimate to the next run's first one.
            const double end = r.end < m ? bt[r.end] : bt[m - 1];
            return end - bt[r.begin];
        };
        while (runs.size() > 1) {
            std::size_t shortest = 0;
            for (std::size_t i = 1; i < runs.size(); ++i)
                if (duration(runs[i]) < duration(runs[shortest]))
                    shortest = i;
            if (duration(runs[shortest]) >= settings.minDurationS)
                break;
            std::size_t into;
            if (shortest == 0)
                into = 1;
            else if (shortest + 1 == runs.size())
                into = shortest - 1;
            else
                into = duration(runs[shortest - 1]) >= duration(runs[shortest + 1]) ? shortest - 1
                                                                                    : shortest + 1;
            runs[into].begin = std::min(runs[into].begin, runs[shortest].begin);
            runs[into].end = std::max(runs[into].end, runs[shortest].end);
            runs.erase(runs.begin() + std::ptrdiff_t(shortest));
            // Neighbours that now carry the same label are one run.
            for (std::size_t i = 1; i < runs.size();)
                if (runs[i].label == runs[i - 1].label) {
                    runs[i - 1].end = runs[i].end;
                    runs.erase(runs.begin() + std::ptrdiff_t(i));
                } else {
                    ++i;
                }
        }

        // Labels: the mode of highest mean (unsmoothed) probability over each moving run. (The
        // truth segmenter's predictive-likelihood label, tried here, was worse: 46 % against 50 %
        // of the flown time right on the simulated flights of tst_rfsegmenter.)
        for (Run &r : runs) {
            if (r.label == kHover)
                continue;
            ProbabilityVector sum = ProbabilityVector::Zero();
            for (std::size_t k = r.begin; k < r.end; ++k)
                sum += probability[b0 + k];
            r.label = leadingMode(sum);
        }
        for (std::size_t i = 0; i < runs.size(); ++i) {
            const Run &r = runs[i];
            // The first and the last segment reach the first and the last estimate, screened or not.
            const double blockStart = bi == 0 ? std::min(bt[0], measurements.front().t) : bt[0];
            const double blockEnd
                = bi + 1 == blocks.size() ? std::max(bt[m - 1], measurements.back().t) : bt[m - 1];
            // Between two estimates, at a nanosecond (roundedToNs): no float noise in the saved
            // boundary.
            const double start = i == 0 ? blockStart : roundedToNs(0.5 * (bt[r.begin - 1] + bt[r.begin]));
            const double end = i + 1 == runs.size()
                ? blockEnd
                : roundedToNs(roundedToNs(0.5 * (bt[r.end - 1] + bt[r.end])) - kSegmentGapS);
            // Neighbours with one label after relabelling are one segment.
            if (r.label == kHover)
                list.hover(start, end, i > 0);
            else
                list.moving(start, end, MotionModel(r.label), i > 0);
        }
        if (bi + 1 < blocks.size())
            list.gap(
                roundedToNs(bt[m - 1] + kSegmentGapS), roundedToNs(t[blocks[bi + 1].first] - kSegmentGapS));
    }
    out.segments = list.take();
    return out;
}

std::vector<Measurement> rfMeasurements(const PreparedData &data)
{
    std::vector<Measurement> out;
    out.reserve(data.alignment.pairs.size());
    for (const PairedPoint &p : data.alignment.pairs)
        out.push_back({ data.toSeconds(p.t), p.estimate });
    return out;
}

SegmentationAgreement compareSegmentations(
    const std::vector<Segment> &reference, const std::vector<Segment> &other, double toleranceS)
{
    SegmentationAgreement out;
    const auto boundaries = [](const std::vector<Segment> &s) {
        std::vector<double> b;
        for (std::size_t i = 1; i < s.size(); ++i)
            b.push_back(s[i].startS);
        return b;
    };
    const std::vector<double> ref = boundaries(reference), oth = boundaries(other);
    const auto share = [toleranceS](const std::vector<double> &from, const std::vector<double> &to) {
        if (from.empty())
            return 1.0;
        int hit = 0;
        for (double b : from)
            hit += std::any_of(to.begin(), to.end(), [&](double c) { return std::abs(c - b) <= toleranceS; })
                ? 1
                : 0;
        return double(hit) / double(from.size());
    };
    out.boundaryRecall = share(ref, oth);
    out.boundaryPrecision = share(oth, ref);
    const auto at = [](const std::vector<Segment> &s, double t) -> const Segment * {
        const auto it = std::upper_bound(
            s.begin(), s.end(), t, [](double v, const Segment &x) { return v < x.startS; });
        if (it == s.begin())
            return nullptr;
        const Segment &c = *std::prev(it);
        return c.contains(t) ? &c : nullptr;
    };
    if (reference.empty() || other.empty())
        return out;
    const double from = std::max(reference.front().startS, other.front().startS);
    const double to = std::min(reference.back().endS, other.back().endS);
    int both = 0, same = 0;
    for (long k = 0; from + 0.1 * double(k) <= to; ++k) {
        const double t = from + 0.1 * double(k);
        const Segment *a = at(reference, t), *b = at(other, t);
        if (!a || !b)
            continue;
        ++both;
        same += a->model == b->model ? 1 : 0;
    }
    out.coveredS = 0.1 * both;
    out.labelAgreement = both > 0 ? double(same) / both : 0.0;
    return out;
}

} // namespace skytrace
