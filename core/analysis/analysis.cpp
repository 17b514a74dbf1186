#include "analysis/analysis.h"

#include "tracking/consistency.h"
#include "tracking/immfilter.h"
#include "tracking/noisedefaults.h"
#include "tracking/segmentfilter.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace skytrace {

std::pair<int, int> truthRange(const PreparedData &data, double startS, double endS)
{
    const auto first = std::lower_bound(data.truthT.begin(), data.truthT.end(), startS);
    const auto last = std::upper_bound(first, data.truthT.end(), endS);
    return { int(first - data.truthT.begin()), int(last - data.truthT.begin()) };
}

ProcessNoise defaultProcessNoiseFor(const PreparedData &data, const Segment &segment)
{
    const auto [first, last] = truthRange(data, segment.startS, segment.endS);
    const std::size_t n = std::size_t(std::max(0, last - first));
    const auto slice = [&](const std::vector<double> &v) {
        return std::span<const double>(v).subspan(std::size_t(first), n);
    };
    const MotionModel model = toMotionModel(segment.model).value_or(MotionModel::CV);
    return defaultProcessNoise(model, slice(data.truthT), slice(data.truthX), slice(data.truthY));
}

MeasurementNoise defaultMeasurementNoiseFor(
    const PreparedData &data, const Project &project, const Segment &segment)
{
    // Pairs are sorted by time: find the segment's first pair by bisection instead of scanning the
    // flight once per segment (a one-hour flight has hundreds of segments).
    const auto &pairs = data.alignment.pairs;
    auto it = std::lower_bound(pairs.begin(), pairs.end(), segment.startS,
        [&](const PairedPoint &p, double t) { return data.toSeconds(p.t) < t; });
    std::vector<double> ex, ey;
    for (; it != pairs.end() && data.toSeconds(it->t) <= segment.endS; ++it) {
        const Eigen::Vector2d e = it->estimate - it->truth;
        if (e.norm() <= project.maxErrorM) {
            ex.push_back(e.x());
            ey.push_back(e.y());
        }
    }
    return defaultMeasurementNoise(ex, ey, project.filter.rDefault);
}

FilterSettings segmentFilterSettings(
    const Project &project, MotionModel model, const ProcessNoise &q, const MeasurementNoise &r)
{
    FilterSettings settings;
    settings.model = model;
    settings.noise = project.filter.noise;
    settings.q = q;
    settings.r = r;
    settings.init = project.filter.init;
    settings.gating = project.filter.gating;
    settings.gating.enabled = false; // the paper's runs; the gated run is separate
    settings.smoother = project.filter.smoother;
    return settings;
}

namespace {

// Running mean and sample variance (Welford): the per-segment kinematics need neither a copy nor
// the sort that computeErrorStatistics does for its quantiles.
struct RunningMoments
{
    int n = 0;
    double mean = 0, m2 = 0;
    void add(double x)
    {
        ++n;
        const double d = x - mean;
        mean += d / n;
        m2 += d * (x - mean);
    }
    double std() const { return n > 1 ? std::sqrt(m2 / (n - 1)) : 0.0; }
};

// Mean and sample std of the truth speed and acceleration magnitude inside a truth index range.
void truthKinematics(const PreparedData &data, int first, int last, SegmentResult &out)
{
    RunningMoments speed, accel;
    bool havePrevious = false;
    double previousSpeed = 0, previousTau = 0;
    for (int i = first; i + 1 < last; ++i) {
        const double dt = data.truthT[std::size_t(i + 1)] - data.truthT[std::size_t(i)];
        if (dt <= 0)
            continue;
        const double vx = (data.truthX[std::size_t(i + 1)] - data.truthX[std::size_t(i)]) / dt;
        const double vy = (data.truthY[std::size_t(i + 1)] - data.truthY[std::size_t(i)]) / dt;
        const double v = std::hypot(vx, vy);
        const double tau = 0.5 * (data.truthT[std::size_t(i + 1)] + data.truthT[std::size_t(i)]);
        if (!std::isfinite(v))
            continue;
        speed.add(v);
        if (havePrevious && tau > previousTau)
            accel.add(std::abs(v - previousSpeed) / (tau - previousTau));
        havePrevious = true;
        previousSpeed = v;
        previousTau = tau;
    }
    out.meanSpeed = speed.n ? speed.mean : 0;
    out.stdSpeed = speed.std();
    out.meanAccel = accel.n ? accel.mean : 0;
    out.stdAccel = accel.std();
}

// The IMM over the whole flight, once on every paired point and once on the clean ones; its r is the
// flight's default from the clean errors, its q per mode the ImmSettings defaults.
void runImmOverFlight(const Project &project, AnalysisResult &result)
{
    ImmSettings settings;
    settings.noise = project.filter.noise;
    settings.init = project.filter.init;
    settings.pStay = project.filter.imm.pStay;
    std::vector<double> ex, ey;
    std::vector<Measurement> rawIn, cleanIn;
    std::vector<int> cleanIdx;
    for (std::size_t i = 0; i < result.points.size(); ++i) {
        const PointResult &p = result.points[i];
        rawIn.push_back({ p.tS, p.rf });
        if (p.clean) {
            ex.push_back(p.rf.x() - p.truth.x());
            ey.push_back(p.rf.y() - p.truth.y());
            cleanIn.push_back({ p.tS, p.rf });
            cleanIdx.push_back(int(i));
        }
    }
    settings.r = defaultMeasurementNoise(ex, ey, project.filter.rDefault);
    result.immQ = settings.q;
    result.immR = settings.r;
    if (const auto problem = validate(settings)) {
        result.warnings << QStringLiteral("IMM: %1").arg(*problem);
        return;
    }
    if (rawIn.size() < 2) {
        result.warnings << QStringLiteral("IMM: fewer than 2 paired points; not run");
        return;
    }
    std::vector<ImmPoint> out;
    runImm(rawIn, settings, out);
    for (std::size_t i = 0; i < out.size(); ++i) {
        PointResult &p = result.points[i];
        p.immRaw = out[i].position();
        p.immRawError = (*p.immRaw - p.truth).norm();
    }
    if (cleanIn.size() < 2)
        return;
    runImm(cleanIn, settings, out);
    for (std::size_t j = 0; j < out.size(); ++j) {
        PointResult &p = result.points[std::size_t(cleanIdx[j])];
        p.immClean = out[j].position();
        p.immCleanError = (*p.immClean - p.truth).norm();
        p.immProbability = out[j].modeProbability;
    }
}

// One run of a segment's filter with its consistency summary. With criteria.reinitialize the run
// restarts (s = [z, 0, …], P = P₀) at every point where it is found diverged and goes on from there;
// the summary keeps the first divergence and counts the restarts.
struct CheckedRunBuffers
{
    std::vector<FilterPoint> filtered, smoothed;
};

RunConsistency runChecked(std::span<const Measurement> in, const FilterSettings &settings,
    const DivergenceCriteria &criteria, std::vector<FilterPoint> &filtered,
    std::vector<FilterPoint> *smoothed, CheckedRunBuffers &scratch)
{
    runSegmentFilter(in, settings, filtered, smoothed);
    RunConsistency first = assessConsistency(filtered, settings.model, criteria);
    if (!criteria.reinitialize || !first.diverged())
        return first;
    const int n = int(in.size());
    int at = first.firstIndex;
    int restarts = 0;
    while (at >= 0 && at < n) {
        at = std::max(at, 1); // a restart at the first point would not progress
        if (at >= n)
            break;
        const auto tail = in.subspan(std::size_t(at));
        runSegmentFilter(tail, settings, scratch.filtered, smoothed ? &scratch.smoothed : nullptr);
        std::copy(scratch.filtered.begin(), scratch.filtered.end(), filtered.begin() + at);
        filtered[std::size_t(at)].reinitialized = true;
        if (smoothed && !scratch.smoothed.empty()) {
            std::copy(scratch.smoothed.begin(), scratch.smoothed.end(), smoothed->begin() + at);
            (*smoothed)[std::size_t(at)].reinitialized = true;
        }
        ++restarts;
        const int next = firstDivergence(scratch.filtered, settings.model, criteria);
        at = next < 0 ? -1 : at + std::max(next, 1);
    }
    RunConsistency c = assessConsistency(filtered, settings.model, criteria);
    c.reason = first.reason;
    c.firstIndex = first.firstIndex;
    c.value = first.value;
    c.bound = first.bound;
    c.reinitializations = restarts;
    return c;
}

// RF vs an estimator over the points where `error` (the estimator's error) is finite. The estimator
// side is the run's overall statistics and CDF, already computed over exactly those points; the RF
// side is computed once per point set (raw and gated share theirs) — live reruns on long flights
// should not sort the same errors twice.
struct RfSide
{
    ErrorStatistics stats;
    EmpiricalCdf cdf;
};

Comparison compare(const std::vector<PointResult> &points, QString key, QString estimatorKey, QString label,
    QString pointsKey, double PointResult::*error, const ErrorStatistics &estimator, const EmpiricalCdf &cdf,
    std::map<QString, RfSide> &rfSides)
{
    auto it = rfSides.find(pointsKey);
    if (it == rfSides.end()) {
        std::vector<double> rf;
        rf.reserve(points.size());
        for (const PointResult &p : points)
            if (std::isfinite(p.*error))
                rf.push_back(p.rfError);
        it = rfSides.emplace(pointsKey, RfSide { computeErrorStatistics(rf), empiricalCdf(rf) }).first;
    }
    Comparison c;
    c.key = std::move(key);
    c.estimatorKey = std::move(estimatorKey);
    c.label = std::move(label);
    c.pointsKey = std::move(pointsKey);
    c.rf = it->second.stats;
    c.cdfRf = it->second.cdf;
    c.estimator = estimator;
    c.cdfEstimator = cdf;
    return c;
}

void buildComparisons(const Project &project, AnalysisResult &result)
{
    const auto &pts = result.points;
    auto &out = result.compared;
    std::map<QString, RfSide> rf;
    // Every paired point: the RF side is the paper's overall RF figures themselves.
    rf.emplace(QStringLiteral("all_raw"), RfSide { result.rfRaw, result.cdfRfRaw });
    rf.emplace(QStringLiteral("all_clean"), RfSide { result.rfClean, result.cdfRfClean });
    out.push_back(compare(pts, QStringLiteral("raw"), QStringLiteral("ekf"), QStringLiteral("EKF raw"),
        QStringLiteral("filtered_raw"), &PointResult::ekfRawError, result.ekfRaw, result.cdfEkfRaw, rf));
    out.push_back(compare(pts, QStringLiteral("clean"), QStringLiteral("ekf"), QStringLiteral("EKF clean"),
        QStringLiteral("filtered_clean"), &PointResult::ekfCleanError, result.ekfClean, result.cdfEkfClean,
        rf));
    if (project.filter.gating.enabled)
        out.push_back(compare(pts, QStringLiteral("gated"), QStringLiteral("ekf"),
            QStringLiteral("EKF gated"), QStringLiteral("filtered_raw"), &PointResult::ekfGatedError,
            result.ekfGated, result.cdfEkfGated, rf));
    if (project.filter.smoother) {
        out.push_back(compare(pts, QStringLiteral("smoother_raw"), QStringLiteral("smoother"),
            QStringLiteral("RTS raw"), QStringLiteral("filtered_raw"), &PointResult::smoothRawError,
            result.smoothRaw, result.cdfSmoothRaw, rf));
        out.push_back(compare(pts, QStringLiteral("smoother_clean"), QStringLiteral("smoother"),
            QStringLiteral("RTS clean"), QStringLiteral("filtered_clean"), &PointResult::smoothCleanError,
            result.smoothClean, result.cdfSmoothClean, rf));
    }
    if (project.filter.imm.enabled) {
        out.push_back(
            compare(pts, QStringLiteral("imm_raw"), QStringLiteral("imm"), QStringLiteral("IMM raw"),
                QStringLiteral("all_raw"), &PointResult::immRawError, result.immRaw, result.cdfImmRaw, rf));
        out.push_back(compare(pts, QStringLiteral("imm_clean"), QStringLiteral("imm"),
            QStringLiteral("IMM clean"), QStringLiteral("all_clean"), &PointResult::immCleanError,
            result.immClean, result.cdfImmClean, rf));
    }
}

} // namespace

AnalysisResult analyze(const PreparedData &data, const Project &project)
{
    AnalysisResult result;
    result.truthSamples = data.truthCount();
    result.estimates = data.estimateCount();
    result.unpaired = data.alignment.unpaired;
    result.maxErrorM = project.maxErrorM;

    const auto &pairs = data.alignment.pairs;
    result.points.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        PointResult &p = result.points[i];
        p.k = int(i) + 1;
        p.estimateIndex = pairs[i].estimateIndex;
        p.t = pairs[i].t;
        p.tS = data.toSeconds(pairs[i].t);
        p.truth = pairs[i].truth;
        p.rf = pairs[i].estimate;
        p.rfError = (p.rf - p.truth).norm();
        p.clean = p.rfError <= project.maxErrorM;
        if (!p.clean)
            ++result.cleanedAway;
    }
    result.paired = int(result.points.size());

    if (const auto problem = project.validateSegments())
        result.warnings << *problem + QStringLiteral("; no segment was filtered");

    std::vector<Measurement> rawIn, cleanIn;
    std::vector<int> rawIdx, cleanIdx;
    std::vector<FilterPoint> filtered, smoothed;
    CheckedRunBuffers scratch;
    const DivergenceCriteria &criteria = project.filter.divergence;
    std::vector<double> ekfRawAll, ekfCleanAll, smoothRawAll, smoothCleanAll, ekfGatedAll;

    const bool segmentsValid = !project.validateSegments();
    result.segments.reserve(project.segments.size());
    for (std::size_t si = 0; si < project.segments.size(); ++si) {
        const Segment &seg = project.segments[si];
        SegmentResult sr;
        sr.segment = seg;
        sr.model = seg.model;

        // Points inside [start, end] (points are sorted by time).
        const auto firstIt = std::lower_bound(result.points.begin(), result.points.end(), seg.startS,
            [](const PointResult &p, double t) { return p.tS < t; });
        const auto lastIt = std::upper_bound(
            firstIt, result.points.end(), seg.endS, [](double t, const PointResult &p) { return t < p.tS; });
        if (firstIt != lastIt && segmentsValid) {
            sr.firstPoint = int(firstIt - result.points.begin());
            sr.lastPoint = int(lastIt - result.points.begin()) - 1;
        }
        const auto [tFirst, tLast] = truthRange(data, seg.startS, seg.endS);
        truthKinematics(data, tFirst, tLast, sr);

        rawIn.clear();
        cleanIn.clear();
        rawIdx.clear();
        cleanIdx.clear();
        std::vector<double> rfRawErr, rfCleanErr;
        if (sr.firstPoint >= 0) {
            for (int i = sr.firstPoint; i <= sr.lastPoint; ++i) {
                PointResult &p = result.points[std::size_t(i)];
                p.segment = int(si);
                rawIn.push_back({ p.tS, p.rf });
                rawIdx.push_back(i);
                rfRawErr.push_back(p.rfError);
                if (p.clean) {
                    cleanIn.push_back({ p.tS, p.rf });
                    cleanIdx.push_back(i);
                    rfCleanErr.push_back(p.rfError);
                }
            }
        }
        sr.n = int(rawIn.size());
        sr.nClean = int(cleanIn.size());
        sr.rfRaw = computeErrorStatistics(rfRawErr);
        sr.rfClean = computeErrorStatistics(rfCleanErr);

        const std::optional<MotionModel> model = toMotionModel(seg.model);
        sr.qFromData = !seg.q.has_value();
        sr.rFromData = !seg.r.has_value();
        sr.q = seg.q ? *seg.q : defaultProcessNoiseFor(data, seg);
        sr.r = seg.r ? *seg.r : defaultMeasurementNoiseFor(data, project, seg);

        if (!segmentsValid) {
            sr.warning = QStringLiteral("invalid segmentation");
        } else if (!model) {
            // excluded: not filtered, no warning
        } else if (sr.n < 2) {
            sr.warning = QStringLiteral("%1 paired point%2 inside; at least 2 are needed to filter")
                             .arg(sr.n)
                             .arg(sr.n == 1 ? QString() : QStringLiteral("s"));
        }

        const FilterSettings settings
            = segmentFilterSettings(project, model.value_or(MotionModel::CV), sr.q, sr.r);
        if (model && sr.warning.isEmpty()) {
            if (const auto problem = validate(settings))
                sr.warning = *problem;
        }
        if (!sr.warning.isEmpty())
            result.warnings << QStringLiteral("segment \"%1\": %2").arg(seg.name, sr.warning);

        if (model && sr.warning.isEmpty()) {
            std::vector<double> ekfRawErr, ekfCleanErr, smoothCleanErr;
            // Raw run: every point of the segment, glitches included.
            sr.consistencyRaw = runChecked(
                rawIn, settings, criteria, filtered, settings.smoother ? &smoothed : nullptr, scratch);
            if (sr.consistencyRaw.firstIndex >= 0)
                sr.consistencyRaw.firstK
                    = result.points[std::size_t(rawIdx[std::size_t(sr.consistencyRaw.firstIndex)])].k;
            for (std::size_t j = 0; j < rawIdx.size(); ++j) {
                PointResult &p = result.points[std::size_t(rawIdx[j])];
                p.ekfRaw = filtered[j].position();
                p.ekfRawError = (*p.ekfRaw - p.truth).norm();
                p.nisRaw = filtered[j].nis;
                ekfRawErr.push_back(p.ekfRawError);
                ekfRawAll.push_back(p.ekfRawError);
                if (settings.smoother && j < smoothed.size()) {
                    p.smoothRaw = smoothed[j].position();
                    p.smoothRawError = (*p.smoothRaw - p.truth).norm();
                    smoothRawAll.push_back(p.smoothRawError);
                }
            }
            // Gated run: every point again, the NIS gate rejecting what it finds inconsistent.
            if (project.filter.gating.enabled) {
                FilterSettings gatedSettings = settings;
                gatedSettings.gating.enabled = true;
                gatedSettings.gating.maxSpeedMps = criteria.maxSpeedMps;
                gatedSettings.gating.maxTurnRateRadps = criteria.maxTurnRateRadps;
                gatedSettings.smoother = false;
                std::vector<double> ekfGatedErr;
                runSegmentFilter(rawIn, gatedSettings, filtered, nullptr);
                for (std::size_t j = 0; j < rawIdx.size(); ++j) {
                    PointResult &p = result.points[std::size_t(rawIdx[j])];
                    p.ekfGated = filtered[j].position();
                    p.ekfGatedError = (*p.ekfGated - p.truth).norm();
                    p.gated = filtered[j].gated;
                    if (p.gated)
                        ++result.gatedCount;
                    ekfGatedErr.push_back(p.ekfGatedError);
                    ekfGatedAll.push_back(p.ekfGatedError);
                }
                sr.ekfGated = computeErrorStatistics(ekfGatedErr);
            } else {
                sr.ekfGated = computeErrorStatistics({});
            }
            // Clean run: the segment's clean points only (a separate filter, DESIGN §5).
            if (cleanIn.size() >= 2) {
                sr.consistencyClean = runChecked(
                    cleanIn, settings, criteria, filtered, settings.smoother ? &smoothed : nullptr, scratch);
                if (sr.consistencyClean.firstIndex >= 0)
                    sr.consistencyClean.firstK
                        = result.points[std::size_t(cleanIdx[std::size_t(sr.consistencyClean.firstIndex)])].k;
                for (std::size_t j = 0; j < cleanIdx.size(); ++j) {
                    PointResult &p = result.points[std::size_t(cleanIdx[j])];
                    p.ekfClean = filtered[j].position();
                    p.ekfCleanError = (*p.ekfClean - p.truth).norm();
                    p.nisClean = filtered[j].nis;
                    p.neesClean = positionNees(p.truth, filtered[j]);
                    ekfCleanErr.push_back(p.ekfCleanError);
                    ekfCleanAll.push_back(p.ekfCleanError);
                    if (settings.smoother && j < smoothed.size()) {
                        p.smoothClean = smoothed[j].position();
                        p.smoothCleanError = (*p.smoothClean - p.truth).norm();
                        smoothCleanErr.push_back(p.smoothCleanError);
                        smoothCleanAll.push_back(p.smoothCleanError);
                    }
                }
            } else {
                sr.warning = QStringLiteral("fewer than 2 clean points: the clean run was not filtered");
                result.warnings << QStringLiteral("segment \"%1\": %2").arg(seg.name, sr.warning);
            }
            sr.ekfRaw = computeErrorStatistics(ekfRawErr);
            sr.ekfClean = computeErrorStatistics(ekfCleanErr);
            sr.smoothClean = computeErrorStatistics(smoothCleanErr);
        } else {
            sr.ekfRaw = computeErrorStatistics({});
            sr.ekfClean = computeErrorStatistics({});
            sr.smoothClean = computeErrorStatistics({});
            sr.ekfGated = computeErrorStatistics({});
        }
        if (sr.consistencyRaw.diverged())
            ++result.divergedRaw;
        if (sr.consistencyClean.diverged())
            ++result.divergedClean;
        result.segments.push_back(std::move(sr));
    }

    if (project.filter.imm.enabled)
        runImmOverFlight(project, result);

    std::vector<double> rfRawAll, rfCleanAll;
    rfRawAll.reserve(result.points.size());
    for (const PointResult &p : result.points) {
        rfRawAll.push_back(p.rfError);
        if (p.clean)
            rfCleanAll.push_back(p.rfError);
    }
    result.rfRaw = computeErrorStatistics(rfRawAll);
    result.rfClean = computeErrorStatistics(rfCleanAll);
    result.ekfRaw = computeErrorStatistics(ekfRawAll);
    result.ekfClean = computeErrorStatistics(ekfCleanAll);
    result.smoothRaw = computeErrorStatistics(smoothRawAll);
    result.smoothClean = computeErrorStatistics(smoothCleanAll);
    result.ekfGated = computeErrorStatistics(ekfGatedAll);
    result.cdfRfRaw = empiricalCdf(rfRawAll);
    result.cdfRfClean = empiricalCdf(rfCleanAll);
    result.cdfEkfRaw = empiricalCdf(ekfRawAll);
    result.cdfEkfClean = empiricalCdf(ekfCleanAll);
    result.cdfSmoothRaw = empiricalCdf(smoothRawAll);
    result.cdfSmoothClean = empiricalCdf(smoothCleanAll);
    result.cdfEkfGated = empiricalCdf(ekfGatedAll);
    if (project.filter.imm.enabled) {
        std::vector<double> immRawAll, immCleanAll;
        for (const PointResult &p : result.points) {
            if (p.immRaw)
                immRawAll.push_back(p.immRawError);
            if (p.immClean)
                immCleanAll.push_back(p.immCleanError);
        }
        result.immRaw = computeErrorStatistics(immRawAll);
        result.immClean = computeErrorStatistics(immCleanAll);
        result.cdfImmRaw = empiricalCdf(immRawAll);
        result.cdfImmClean = empiricalCdf(immCleanAll);
    } else {
        result.immRaw = result.immClean = computeErrorStatistics({});
    }
    buildComparisons(project, result);
    return result;
}

} // namespace skytrace
