#include "analysis/offsetestimator.h"

#include "analysis/errorstatistics.h"

#include "util/random.h"

#include <algorithm>
#include <cmath>

namespace skytrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The RMS of the values up to trimFactor × their median (reordered).
double trimmedRmsInPlace(std::vector<double> &values, double trimFactor)
{
    const double threshold = trimFactor * medianInPlace(values);
    double sum = 0.0;
    int n = 0;
    for (double v : values)
        if (v <= threshold) {
            sum += v * v;
            ++n;
        }
    return n > 0 ? std::sqrt(sum / n) : OffsetEstimate::kNaN;
}

double objectiveInPlace(std::vector<double> &values, OffsetObjective objective, double trimFactor)
{
    return objective == OffsetObjective::Median ? medianInPlace(values)
                                                : trimmedRmsInPlace(values, trimFactor);
}

AlignmentSettings searchAlignment(const AlignmentSettings &alignment, double offsetS)
{
    AlignmentSettings s = alignment;
    s.mode = AlignmentMode::Interpolate;
    s.offsetS = offsetS;
    return s;
}

// Per estimate, its horizontal error at `offsetS` (NaN where it is unpaired).
std::vector<double> errorsAt(const TruthSeries &truth, const std::vector<LocalSample> &estimates,
    const AlignmentSettings &alignment, double offsetS)
{
    std::vector<double> errors(estimates.size(), OffsetEstimate::kNaN);
    const AlignmentResult r = alignEstimatesToTruth(truth, estimates, searchAlignment(alignment, offsetS));
    for (const PairedPoint &p : r.pairs)
        errors[std::size_t(p.estimateIndex)] = (p.truth - p.estimate).norm();
    return errors;
}

// Type-7 quantile of sorted values.
double sortedQuantile(const std::vector<double> &sorted, double q)
{
    const double h = q * double(sorted.size() - 1);
    const std::size_t lo = std::size_t(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

// The vertex of the parabola through three equally spaced values, as a shift in steps from the
// middle one (clamped to ±1: the middle is the lowest of the three).
double parabolaVertex(double left, double middle, double right)
{
    const double curvature = left - 2.0 * middle + right;
    if (!(curvature > 0.0))
        return 0.0;
    return std::clamp(0.5 * (left - right) / curvature, -1.0, 1.0);
}

OffsetEstimate noOptimum(OffsetEstimate e, const QString &reason)
{
    e.clear = false;
    e.offsetS = OffsetEstimate::kNaN;
    e.confidenceS = e.lowS = e.highS = OffsetEstimate::kNaN;
    e.reason = reason;
    return e;
}

} // namespace

double pairingObjective(const TruthSeries &truth, const std::vector<LocalSample> &estimates,
    const AlignmentSettings &alignment, double offsetS, OffsetObjective objective, int minPairs, int *pairs,
    double trimFactor)
{
    const AlignmentResult r = alignEstimatesToTruth(truth, estimates, searchAlignment(alignment, offsetS));
    if (pairs)
        *pairs = int(r.pairs.size());
    if (int(r.pairs.size()) < std::max(1, minPairs))
        return OffsetEstimate::kNaN;
    std::vector<double> errors;
    errors.reserve(r.pairs.size());
    for (const PairedPoint &p : r.pairs)
        errors.push_back((p.truth - p.estimate).norm());
    return objectiveInPlace(errors, objective, trimFactor);
}

OffsetEstimate estimateClockOffset(const TruthSeries &truth, const std::vector<LocalSample> &estimates,
    const AlignmentSettings &alignment, const OffsetSearchSettings &settings)
{
    OffsetEstimate e;
    const auto objective = [&](double offsetS) {
        return pairingObjective(truth, estimates, alignment, offsetS, settings.objective, settings.minPairs,
            nullptr, settings.trimFactor);
    };
    const auto orInf = [](double v) { return std::isnan(v) ? kInf : v; };

    // 1. The coarse grid.
    const double step = settings.gridStepS;
    const int half = std::max(1, int(std::lround(settings.searchS / step)));
    int best = -1;
    for (int i = -half; i <= half; ++i) {
        const double offset = i * step;
        const double f = objective(offset);
        e.gridOffsetsS.push_back(offset);
        e.gridMedianM.push_back(f);
        if (!std::isnan(f) && (best < 0 || f < e.gridMedianM[std::size_t(best)]))
            best = int(e.gridMedianM.size()) - 1;
    }
    const QString range = QStringLiteral("±%1 s").arg(settings.searchS);
    if (best < 0)
        return noOptimum(e,
            QStringLiteral(
                "the logs do not overlap (fewer than %1 paired estimates at every offset within %2)")
                .arg(settings.minPairs)
                .arg(range));
    const std::size_t n = e.gridMedianM.size();
    const double fMin = e.gridMedianM[std::size_t(best)];
    double fMax = fMin;
    for (double f : e.gridMedianM)
        if (!std::isnan(f))
            fMax = std::max(fMax, f);
    if (fMax - fMin < settings.flatRise * fMin)
        return noOptimum(e,
            QStringLiteral("the pairing error hardly changes with the offset (%1 – %2 m within %3)")
                .arg(fMin, 0, 'f', 2)
                .arg(fMax, 0, 'f', 2)
                .arg(range));
    if (best == 0 || std::size_t(best) == n - 1 || std::isnan(e.gridMedianM[std::size_t(best) - 1])
        || std::isnan(e.gridMedianM[std::size_t(best) + 1]))
        return noOptimum(
            e, QStringLiteral("the lowest pairing error is at the edge of the search range %1").arg(range));
    // A second valley: the grid points below the level must form one run around the best one.
    const double level = fMin + settings.valleyLevel * (fMax - fMin);
    std::size_t lo = std::size_t(best), hi = std::size_t(best);
    while (lo > 0 && orInf(e.gridMedianM[lo - 1]) <= level)
        --lo;
    while (hi + 1 < n && orInf(e.gridMedianM[hi + 1]) <= level)
        ++hi;
    for (std::size_t i = 0; i < n; ++i) {
        if ((i < lo || i > hi) && orInf(e.gridMedianM[i]) <= level)
            return noOptimum(e,
                QStringLiteral("the pairing error has two minima, at %1 s and %2 s")
                    .arg(e.gridOffsetsS[std::size_t(best)], 0, 'f', 2)
                    .arg(e.gridOffsetsS[i], 0, 'f', 2));
    }

    // 2. Golden section inside the bracket of the best grid point.
    const double invPhi = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = e.gridOffsetsS[std::size_t(best) - 1], b = e.gridOffsetsS[std::size_t(best) + 1];
    double c = b - invPhi * (b - a), d = a + invPhi * (b - a);
    double fc = orInf(objective(c)), fd = orInf(objective(d));
    while (b - a > settings.toleranceS) {
        if (fc <= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - invPhi * (b - a);
            fc = orInf(objective(c));
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + invPhi * (b - a);
            fd = orInf(objective(d));
        }
    }
    // The grid point itself may still be lower than anything the section saw (a piecewise objective).
    double offset = fc <= fd ? c : d;
    double fOffset = std::min(fc, fd);
    if (fMin < fOffset) {
        offset = e.gridOffsetsS[std::size_t(best)];
        fOffset = fMin;
    }
    e.offsetS = offset;
    e.objectiveM = fOffset;
    e.medianErrorM = pairingObjective(
        truth, estimates, alignment, offset, OffsetObjective::Median, settings.minPairs, &e.pairs);

    // 3. Bootstrap: resample the estimates paired at the optimum, find each replicate's optimum on a
    // fine grid around it (parabolic vertex between grid points).
    const int window = std::max(2, int(std::lround(settings.bootstrapWindowS / settings.bootstrapStepS)));
    std::vector<std::vector<double>> errors;
    for (int j = -window; j <= window; ++j)
        errors.push_back(errorsAt(truth, estimates, alignment, offset + j * settings.bootstrapStepS));
    std::vector<int> paired;
    for (std::size_t i = 0; i < estimates.size(); ++i)
        if (!std::isnan(errors[std::size_t(window)][i]))
            paired.push_back(int(i));
    Random random(settings.seed);
    std::vector<int> draw(paired.size());
    std::vector<double> values, medians(errors.size());
    std::vector<double> optima;
    int atEdge = 0;
    for (int b = 0; b < settings.bootstrapSamples; ++b) {
        for (int &i : draw)
            i = paired[std::size_t(random.uniformInt(int(paired.size())))];
        for (std::size_t j = 0; j < errors.size(); ++j) {
            values.clear();
            for (int i : draw)
                if (const double v = errors[j][std::size_t(i)]; !std::isnan(v))
                    values.push_back(v);
            medians[j] = int(values.size()) >= settings.minPairs
                ? objectiveInPlace(values, settings.objective, settings.trimFactor)
                : kInf;
        }
        const std::size_t j = std::size_t(std::min_element(medians.begin(), medians.end()) - medians.begin());
        if (j == 0 || j + 1 == medians.size()) {
            ++atEdge;
            continue;
        }
        const double shift = parabolaVertex(medians[j - 1], medians[j], medians[j + 1]);
        optima.push_back(offset + (double(j) - window + shift) * settings.bootstrapStepS);
    }
    if (atEdge > settings.bootstrapSamples / 20 || optima.size() < 2)
        return noOptimum(e,
            QStringLiteral("the optimum at %1 s is not well determined: %2 of %3 bootstrap resamples "
                           "put it more than %4 s away")
                .arg(offset, 0, 'f', 3)
                .arg(atEdge)
                .arg(settings.bootstrapSamples)
                .arg(settings.bootstrapWindowS));
    std::sort(optima.begin(), optima.end());
    e.lowS = sortedQuantile(optima, 0.025);
    e.highS = sortedQuantile(optima, 0.975);
    e.confidenceS = 0.5 * (e.highS - e.lowS);
    e.clear = true;
    return e;
}

} // namespace skytrace
