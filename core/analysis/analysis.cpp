#include "analysis/analysis.h"

#include "rf/tdoacrlb.h"
#include "tracking/consistency.h"
#include "tracking/immfilter.h"
#include "tracking/noisedefaults.h"
#include "tracking/segmentfilter.h"
#include "util/oneline.h"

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

PredictedSigma::PredictedSigma(const PreparedData &data, double timingSigmaNs)
    : m_data(&data)
    , m_timingSigmaNs(timingSigmaNs)
{
    const double ground
        = !data.truthAlt.empty() && std::isfinite(data.truthAlt.front()) ? data.truthAlt.front() : 0.0;
    double sum = 0.0;
    m_sensors.reserve(data.sensorsLocal.size());
    for (std::size_t i = 0; i < data.sensorsLocal.size(); ++i) {
        const double alt = i < data.sensorsAlt.size() ? data.sensorsAlt[i] : std::nan("");
        const double z = std::isfinite(alt) ? alt : ground + kMastM;
        m_sensors.push_back({ data.sensorsLocal[i].x(), data.sensorsLocal[i].y(), z });
        sum += z;
    }
    m_nominalAltitude = (m_sensors.empty() ? ground : sum / double(m_sensors.size())) + kNominalHeightM;
}

double PredictedSigma::altitudeAt(double tS) const
{
    const std::vector<double> &t = m_data->truthT;
    const std::vector<double> &alt = m_data->truthAlt;
    if (t.empty() || alt.size() != t.size())
        return m_nominalAltitude;
    const auto hi = std::size_t(std::lower_bound(t.begin(), t.end(), tS) - t.begin());
    double z = std::nan("");
    if (hi >= t.size())
        z = alt.back();
    else if (hi == 0 || t[hi] == tS)
        z = alt[hi];
    else {
        const std::size_t lo = hi - 1;
        const double f = t[hi] > t[lo] ? (tS - t[lo]) / (t[hi] - t[lo]) : 0.0;
        z = alt[lo] + f * (alt[hi] - alt[lo]);
    }
    return std::isfinite(z) ? z : m_nominalAltitude;
}

double PredictedSigma::at(const Eigen::Vector2d &position, double tS) const
{
    if (!available())
        return std::nan("");
    const Eigen::Matrix2d c = rf::TdoaCrlb::horizontalCovariance(
        m_sensors, Eigen::Vector3d(position.x(), position.y(), altitudeAt(tS)), m_timingSigmaNs);
    const double trace = c.trace();
    // A singular geometry: the bound is infinite (a NaN from inf − inf counts as that too).
    return std::isnan(trace) || trace < 0 ? std::numeric_limits<double>::infinity() : std::sqrt(trace);
}

ProcessNoise defaultProcessNoiseFor(const PreparedData &data, const Segment &segment)
{
    const auto [first, last] = truthRange(data, segment.startS, segment.endS);
    const std::size_t n = std::size_t(std::max(0, last - first));
    const auto slice = [&](const std::vector<double> &v) {
        return std::span<const double>(v).subspan(std::size_t(first), n);
    };
    const MotionModel model = toMotionModel(segment.model).value_or(MotionModel::CV);
    const TruthNoiseMemo::Key key { first, last, model };
    if (const auto known = data.processNoiseMemo.find(key))
        return *known;
    const ProcessNoise q
        = defaultProcessNoise(model, slice(data.truthT), slice(data.truthX), slice(data.truthY));
    data.processNoiseMemo.store(key, q);
    return q;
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
    settings.adaptiveR = project.filter.adaptiveR;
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

} // namespace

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
    // The points up to the first non-finite estimate (a NaN never leaves the IMM again): the rest
    // have no output, and a warning says where it stopped.
    const auto finitePrefix = [&](const char *run, const auto &k) {
        for (std::size_t i = 0; i < out.size(); ++i)
            if (!out[i].state.allFinite() || !out[i].covariance.allFinite()) {
                result.warnings << QStringLiteral("IMM (%1 run) stopped: non-finite state at k = %2; the "
                                                  "points from there have no IMM output")
                                       .arg(QLatin1String(run))
                                       .arg(k(i));
                return i;
            }
        return out.size();
    };
    runImm(rawIn, settings, out);
    const std::size_t rawEnd = finitePrefix("raw", [&](std::size_t i) { return result.points[i].k; });
    for (std::size_t i = 0; i < rawEnd; ++i)
        result.points[i].setOutput(Estimator::ImmRaw, out[i].position());
    if (cleanIn.size() < 2)
        return;
    runImm(cleanIn, settings, out);
    const std::size_t cleanEnd
        = finitePrefix("clean", [&](std::size_t j) { return result.points[std::size_t(cleanIdx[j])].k; });
    for (std::size_t j = 0; j < cleanEnd; ++j) {
        PointResult &p = result.points[std::size_t(cleanIdx[j])];
        p.setOutput(Estimator::ImmClean, out[j].position());
        p.immProbability = out[j].modeProbability;
    }
}

namespace {

// One run of a segment's filter with its consistency summary (consistency.h: outliers, inconsistent,
// lost track, judged with the run's outlier screen). With criteria.reinitialize the run restarts
// (s = [z, 0, …], P = P₀) at every point where it lost track and goes on from there; the summary keeps
// the first loss and counts the restarts.
struct CheckedRunBuffers
{
    std::vector<FilterPoint> filtered, smoothed, screen;
};

// The run's outlier screen over `in` into scratch.screen; the run itself when it is gated that way.
std::span<const FilterPoint> screenRun(std::span<const Measurement> in, const FilterSettings &settings,
    const DivergenceCriteria &criteria, std::span<const FilterPoint> run, CheckedRunBuffers &scratch)
{
    FilterSettings screen = outlierScreenSettings(settings, criteria);
    screen.smoother = settings.smoother; // compared as equal when the run is the screen
    if (settings.gating.enabled && settings.gating.probability == screen.gating.probability
        && settings.gating.maxConsecutive == screen.gating.maxConsecutive
        && settings.gating.maxSpeedMps == screen.gating.maxSpeedMps
        && settings.gating.maxTurnRateRadps == screen.gating.maxTurnRateRadps)
        return run;
    screen.smoother = false;
    runSegmentFilter(in, screen, scratch.screen, nullptr);
    return scratch.screen;
}

RunConsistency runChecked(std::span<const Measurement> in, const FilterSettings &settings,
    const DivergenceCriteria &criteria, std::vector<FilterPoint> &filtered,
    std::vector<FilterPoint> *smoothed, CheckedRunBuffers &scratch)
{
    runSegmentFilter(in, settings, filtered, smoothed);
    const auto screen = screenRun(in, settings, criteria, filtered, scratch);
    RunConsistency first = assessConsistency(filtered, screen, settings.model, criteria);
    // A run that stopped on a non-finite state is not restarted: what made it (the settings, a
    // measurement) is there again at the restart, which would go on one point at a time.
    if (!criteria.reinitialize || !first.lost() || first.lostTrack.reason == DivergenceReason::NonFinite)
        return first;
    const int n = int(in.size());
    int at = first.lostTrack.index;
    int restarts = 0;
    while (at >= 0 && at < n) {
        at = std::max(at, 1); // a restart at the first point would not progress
        if (at >= n)
            break;
        const auto tail = in.subspan(std::size_t(at));
        runSegmentFilter(tail, settings, scratch.filtered, smoothed ? &scratch.smoothed : nullptr);
        std::copy(scratch.filtered.begin(), scratch.filtered.end(), filtered.begin() + at);
        filtered[std::size_t(at)].reinitialized = true;
        filtered[std::size_t(at)].restart = RestartCause::Other;
        if (smoothed && !scratch.smoothed.empty()) {
            std::copy(scratch.smoothed.begin(), scratch.smoothed.end(), smoothed->begin() + at);
            (*smoothed)[std::size_t(at)].reinitialized = true;
            (*smoothed)[std::size_t(at)].restart = RestartCause::Other;
        }
        ++restarts;
        const auto tailRunScreen = screenRun(tail, settings, criteria, scratch.filtered, scratch);
        const ConsistencyFinding found
            = findLostTrack(scratch.filtered, tailRunScreen, settings.model, criteria);
        if (found.reason == DivergenceReason::NonFinite)
            break; // stopped (see above); the points from there have no estimate
        at = found ? at + std::max(found.index, 1) : -1;
    }
    // The summary of the run as it now is, against the screen of the whole segment; the loss reported
    // is the first one (what the restarts answered), unless the run then stopped on a non-finite state.
    RunConsistency c = assessConsistency(
        filtered, screenRun(in, settings, criteria, filtered, scratch), settings.model, criteria);
    if (c.lostTrack.reason != DivergenceReason::NonFinite)
        c.lostTrack = first.lostTrack;
    c.reinitializations = restarts;
    return c;
}

// RF vs an estimator over the points where it has an output. The estimator side is the run's
// overall statistics and CDF, already computed over exactly those points; the RF side is computed
// once per point set (raw and gated share theirs) — live reruns on long flights should not sort the
// same errors twice.
struct RfSide
{
    ErrorStatistics stats;
    EmpiricalCdf cdf;
};

Comparison compare(
    const std::vector<PointResult> &points, const RunOutput &run, std::map<QString, RfSide> &rfSides)
{
    const EstimatorInfo &info = estimatorInfo(run.estimator);
    const QString pointsKey = QLatin1String(info.pointsKey);
    auto it = rfSides.find(pointsKey);
    if (it == rfSides.end()) {
        std::vector<double> rf;
        rf.reserve(points.size());
        for (const PointResult &p : points)
            if (std::isfinite(p.error(run.estimator)))
                rf.push_back(p.rfError);
        it = rfSides.emplace(pointsKey, RfSide { computeErrorStatistics(rf), empiricalCdf(rf) }).first;
    }
    Comparison c;
    c.id = run.estimator;
    c.key = QLatin1String(info.comparisonKey);
    c.estimatorKey = QLatin1String(info.methodKey);
    c.label = QLatin1String(info.label);
    c.pointsKey = pointsKey;
    c.rf = it->second.stats;
    c.cdfRf = it->second.cdf;
    c.estimator = run.stats;
    c.cdfEstimator = run.cdf;
    return c;
}

// The segment's points as filter input: all of them (raw) and the clean ones, with their indices.
struct SegmentInput
{
    std::vector<Measurement> raw, clean;
    std::vector<int> rawIdx, cleanIdx;
    void clear()
    {
        raw.clear();
        clean.clear();
        rawIdx.clear();
        cleanIdx.clear();
    }
};

// The k of the points where a run's findings were first seen, from the run's indices into its input.
void setFirstK(RunConsistency &c, const std::vector<int> &idx, const std::vector<PointResult> &points)
{
    for (ConsistencyFinding *f : { &c.lostTrack, &c.inconsistent })
        if (f->index >= 0)
            f->firstK = points[std::size_t(idx[std::size_t(f->index)])].k;
}

// What a segment's runs share: scratch buffers reused across segments.
struct SegmentRunner
{
    const Project &project;
    AnalysisResult &result;
    std::vector<FilterPoint> filtered, smoothed;
    CheckedRunBuffers scratch;

    // EKF raw (and RTS raw): every point of the segment, glitches included.
    void runRaw(const SegmentInput &in, const FilterSettings &settings, SegmentResult &sr)
    {
        sr.consistencyRaw = runChecked(in.raw, settings, project.filter.divergence, filtered,
            settings.smoother ? &smoothed : nullptr, scratch);
        setFirstK(sr.consistencyRaw, in.rawIdx, result.points);
        for (const int j : sr.consistencyRaw.outlierIndex)
            result.points[std::size_t(in.rawIdx[std::size_t(j)])].outlierRaw = true;
        for (std::size_t j = 0; j < in.rawIdx.size(); ++j) {
            PointResult &p = result.points[std::size_t(in.rawIdx[j])];
            p.setOutput(Estimator::EkfRaw, filtered[j].position());
            p.nisRaw = filtered[j].nis;
            if (settings.smoother && j < smoothed.size())
                p.setOutput(Estimator::SmoothRaw, smoothed[j].position());
        }
    }

    // EKF gated: every point again, the NIS gate refusing what it finds inconsistent. Returns the k
    // where the run stopped on a non-finite state, -1 if it did not.
    int runGated(const SegmentInput &in, const FilterSettings &settings)
    {
        const DivergenceCriteria &criteria = project.filter.divergence;
        FilterSettings gatedSettings = settings;
        gatedSettings.gating.enabled = true;
        gatedSettings.gating.maxSpeedMps = criteria.maxSpeedMps;
        gatedSettings.gating.maxTurnRateRadps = criteria.maxTurnRateRadps;
        gatedSettings.smoother = false;
        runSegmentFilter(in.raw, gatedSettings, filtered, nullptr);
        for (std::size_t j = 0; j < in.rawIdx.size(); ++j) {
            PointResult &p = result.points[std::size_t(in.rawIdx[j])];
            p.setOutput(Estimator::EkfGated, filtered[j].position());
            p.gated = filtered[j].gated;
            if (p.gated)
                ++result.gatedCount;
        }
        const int stopped = firstNonFinite(filtered);
        return stopped < 0 ? -1 : result.points[std::size_t(in.rawIdx[std::size_t(stopped)])].k;
    }

    // EKF clean (and RTS clean): the segment's clean points only (a separate filter, DESIGN §5).
    void runClean(const SegmentInput &in, const FilterSettings &settings, SegmentResult &sr)
    {
        sr.consistencyClean = runChecked(in.clean, settings, project.filter.divergence, filtered,
            settings.smoother ? &smoothed : nullptr, scratch);
        setFirstK(sr.consistencyClean, in.cleanIdx, result.points);
        for (std::size_t j = 0; j < in.cleanIdx.size(); ++j) {
            PointResult &p = result.points[std::size_t(in.cleanIdx[j])];
            p.setOutput(Estimator::EkfClean, filtered[j].position());
            p.nisClean = filtered[j].nis;
            p.neesClean = positionNees(p.truth, filtered[j]);
            if (settings.smoother && j < smoothed.size())
                p.setOutput(Estimator::SmoothClean, smoothed[j].position());
        }
        if (settings.adaptiveR.enabled && !in.cleanIdx.empty())
            sr.rAdapted = filtered[in.cleanIdx.size() - 1].r;
    }
};

// The per-segment warnings of one analysis, in segment order: a line each ("segment "S1": …"), or —
// for a kind of warning that more than kListed segments share — one line for them all, with their
// count and the first names, where the first of them was (10,000 segments outside the data were
// 10,000 lines on stderr).
class SegmentWarnings
{
public:
    static constexpr int kListed = 3;

    // `kind` is what the segments of one kind share, the line of many; empty: the text itself, but
    // for the value of a message "…, got <value>" (validate()'s).
    void add(const QString &segment, const QString &text, const QString &kind = {})
    {
        const qsizetype got = text.lastIndexOf(QLatin1String(", got "));
        const QString key = !kind.isEmpty() ? kind : got > 0 ? text.left(got) : text;
        auto it = m_kinds.find(key);
        if (it == m_kinds.end())
            it = m_kinds.emplace(key, Kind {}).first;
        if (int(it->second.names.size()) < kListed)
            it->second.names << QStringLiteral("\"%1\"").arg(excerpt(segment));
        ++it->second.count;
        m_entries.push_back({ segment, text, key });
    }

    void appendTo(QStringList &warnings) const
    {
        std::map<QString, bool> summarized;
        for (const Entry &e : m_entries) {
            const Kind &kind = m_kinds.at(e.kind);
            if (kind.count <= kListed) {
                warnings << QStringLiteral("segment \"%1\": %2").arg(e.segment, e.text);
                continue;
            }
            if (summarized[e.kind])
                continue;
            summarized[e.kind] = true;
            warnings << QStringLiteral("%1 segments (%2 and %3 more): %4")
                            .arg(kind.count)
                            .arg(kind.names.join(QStringLiteral(", ")))
                            .arg(kind.count - kListed)
                            .arg(e.kind);
        }
    }

private:
    struct Kind
    {
        int count = 0;
        QStringList names; // the first kListed, quoted
    };
    struct Entry
    {
        QString segment, text, kind;
    };
    std::map<QString, Kind> m_kinds;
    std::vector<Entry> m_entries;
};

// The warning of a segment whose runs stopped on a non-finite state (-1: that run did not).
void warnNonFinite(SegmentWarnings &warnings, const QString &segment, int rawK, int cleanK, int gatedK)
{
    QStringList runs;
    const auto run = [&](const char *name, int k) {
        if (k > 0)
            runs << QStringLiteral("%1 run at k = %2").arg(QLatin1String(name)).arg(k);
    };
    run("raw", rawK);
    run("clean", cleanK);
    run("gated", gatedK);
    if (runs.isEmpty())
        return;
    const QString consequence = QStringLiteral("the points from there have no EKF output");
    warnings.add(segment,
        QStringLiteral("the EKF stopped on a non-finite state (%1); %2")
            .arg(runs.join(QStringLiteral(", ")), consequence),
        QStringLiteral("the EKF stopped on a non-finite state; %1").arg(consequence));
}

// An estimator's errors over points [first, last] where it has an output.
std::vector<double> errorsOf(
    const std::vector<PointResult> &points, Estimator e, std::size_t first, std::size_t last)
{
    std::vector<double> out;
    for (std::size_t i = first; i <= last && i < points.size(); ++i)
        if (const OptionalPoint &o = points[i].output(e))
            out.push_back((*o - points[i].truth).norm());
    return out;
}

} // namespace

std::vector<PointResult> buildPoints(const PreparedData &data, const Project &project)
{
    const auto &pairs = data.alignment.pairs;
    std::vector<PointResult> points(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        PointResult &p = points[i];
        p.k = int(i) + 1;
        p.estimateIndex = pairs[i].estimateIndex;
        p.t = pairs[i].t;
        p.tS = data.toSeconds(pairs[i].t);
        p.truth = pairs[i].truth;
        p.rf = pairs[i].estimate;
        p.rfError = (p.rf - p.truth).norm();
        p.clean = p.rfError <= project.maxErrorM;
    }
    // The geometry rule (issue #27): only when set, so that a project without it computes nothing more.
    if (project.maxPredictedSigmaM) {
        const PredictedSigma predicted(data, project.timingSigmaNsOrDefault());
        if (predicted.available()) {
            for (PointResult &p : points) {
                p.predictedSigmaM = predicted.at(p.rf, p.tS);
                p.overPredictedSigma = !(p.predictedSigmaM <= *project.maxPredictedSigmaM);
                if (p.overPredictedSigma)
                    p.clean = false;
            }
        }
    }
    return points;
}

void filterSegments(const PreparedData &data, const Project &project, AnalysisResult &result)
{
    const bool segmentsValid = !project.validateSegments();
    SegmentRunner runner { project, result, {}, {}, {} };
    SegmentWarnings warnings;
    SegmentInput in;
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

        in.clear();
        if (sr.firstPoint >= 0) {
            for (int i = sr.firstPoint; i <= sr.lastPoint; ++i) {
                PointResult &p = result.points[std::size_t(i)];
                p.segment = int(si);
                in.raw.push_back({ p.tS, p.rf });
                in.rawIdx.push_back(i);
                if (p.clean) {
                    in.clean.push_back({ p.tS, p.rf });
                    in.cleanIdx.push_back(i);
                }
            }
        }
        sr.n = int(in.raw.size());
        sr.nClean = int(in.clean.size());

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
            warnings.add(seg.name, sr.warning);

        if (model && sr.warning.isEmpty()) {
            runner.runRaw(in, settings, sr);
            int gatedK = -1;
            if (estimatorEnabled(Estimator::EkfGated, project.filter))
                gatedK = runner.runGated(in, settings);
            if (in.clean.size() >= 2) {
                runner.runClean(in, settings, sr);
            } else {
                sr.warning = QStringLiteral("fewer than 2 clean points: the clean run was not filtered");
                warnings.add(seg.name, sr.warning);
            }
            const auto stoppedK = [](const RunConsistency &c) {
                return c.lostTrack.reason == DivergenceReason::NonFinite ? c.lostTrack.firstK : -1;
            };
            warnNonFinite(
                warnings, seg.name, stoppedK(sr.consistencyRaw), stoppedK(sr.consistencyClean), gatedK);
        }
        const auto count = [](const RunConsistency &c, int &lost, int &inconsistent) {
            if (c.lost())
                ++lost;
            else if (c.inconsistent)
                ++inconsistent;
        };
        count(sr.consistencyRaw, result.divergedRaw, result.inconsistentRaw);
        count(sr.consistencyClean, result.divergedClean, result.inconsistentClean);
        result.outliersRaw += sr.consistencyRaw.outliers;
        result.segments.push_back(std::move(sr));
    }
    warnings.appendTo(result.warnings);
}

void summarize(const Project &project, AnalysisResult &result)
{
    const std::vector<PointResult> &points = result.points;
    for (SegmentResult &sr : result.segments) {
        std::vector<double> rfRaw, rfClean;
        if (sr.firstPoint >= 0) {
            for (int i = sr.firstPoint; i <= sr.lastPoint; ++i) {
                const PointResult &p = points[std::size_t(i)];
                rfRaw.push_back(p.rfError);
                if (p.clean)
                    rfClean.push_back(p.rfError);
            }
        }
        sr.rfRaw = computeErrorStatistics(rfRaw);
        sr.rfClean = computeErrorStatistics(rfClean);
        for (const EstimatorInfo &e : estimators())
            sr.estimatorStatistics[index(e.id)] = sr.firstPoint >= 0
                ? computeErrorStatistics(
                    errorsOf(points, e.id, std::size_t(sr.firstPoint), std::size_t(sr.lastPoint)))
                : computeErrorStatistics({});
    }

    std::vector<double> rfRawAll, rfCleanAll;
    rfRawAll.reserve(points.size());
    for (const PointResult &p : points) {
        rfRawAll.push_back(p.rfError);
        if (p.clean)
            rfCleanAll.push_back(p.rfError);
    }
    result.rfRaw = computeErrorStatistics(rfRawAll);
    result.rfClean = computeErrorStatistics(rfCleanAll);
    result.cdfRfRaw = empiricalCdf(rfRawAll);
    result.cdfRfClean = empiricalCdf(rfCleanAll);
    for (const EstimatorInfo &e : estimators()) {
        RunOutput &run = result.runs[index(e.id)];
        run.estimator = e.id;
        run.enabled = estimatorEnabled(e.id, project.filter);
        const std::vector<double> errors
            = points.empty() ? std::vector<double> {} : errorsOf(points, e.id, 0, points.size() - 1);
        run.stats = computeErrorStatistics(errors);
        run.cdf = empiricalCdf(errors);
    }

    // Every paired point: the RF side is the paper's overall RF figures themselves.
    std::map<QString, RfSide> rf;
    rf.emplace(QStringLiteral("all_raw"), RfSide { result.rfRaw, result.cdfRfRaw });
    rf.emplace(QStringLiteral("all_clean"), RfSide { result.rfClean, result.cdfRfClean });
    result.compared.clear();
    for (const RunOutput &run : result.runs)
        if (run.enabled)
            result.compared.push_back(compare(points, run, rf));
}

AnalysisResult analyze(const PreparedData &data, const Project &project)
{
    AnalysisResult result;
    result.truthSamples = data.truthCount();
    result.estimates = data.estimateCount();
    result.unpaired = data.alignment.unpaired;
    result.maxErrorM = project.maxErrorM;
    result.points = buildPoints(data, project);
    result.paired = int(result.points.size());
    result.maxPredictedSigmaM = project.maxPredictedSigmaM;
    result.cleanedAway = int(std::count_if(result.points.begin(), result.points.end(),
        [&](const PointResult &p) { return !(p.rfError <= project.maxErrorM); }));
    result.cleanedByGeometry = int(std::count_if(result.points.begin(), result.points.end(),
        [](const PointResult &p) { return p.overPredictedSigma; }));

    if (const auto problem = project.validateSegments())
        result.warnings << *problem + QStringLiteral("; no segment was filtered");
    filterSegments(data, project, result);
    if (estimatorEnabled(Estimator::ImmRaw, project.filter))
        runImmOverFlight(project, result);
    summarize(project, result);
    return result;
}

} // namespace skytrace
