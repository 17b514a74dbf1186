#include "analysis/tuning.h"

#include "analysis/analysis.h"
#include "tracking/modelregistry.h"

#include <nlopt.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Updates right after a (re)start carry the prior's scale, not the noise's: the likelihood skips
// the first two of each run.
constexpr int kBurnIn = kTuningBurnIn;

// Which parameters are fitted, in the order of the optimiser's vector.
struct Layout
{
    bool third = false;
    bool r = false;
    int size() const { return 2 + (third ? 1 : 0) + (r ? 2 : 0); }
};

std::vector<double> toVector(const FilterSettings &s, const Layout &layout)
{
    std::vector<double> x { std::log(s.q.qx), std::log(s.q.qy) };
    if (layout.third)
        x.push_back(std::log(s.q.third));
    if (layout.r) {
        x.push_back(std::log(s.r.rx));
        x.push_back(std::log(s.r.ry));
    }
    return x;
}

void fromVector(const double *x, const Layout &layout, FilterSettings &s)
{
    int i = 0;
    s.q.qx = std::exp(x[i++]);
    s.q.qy = std::exp(x[i++]);
    if (layout.third)
        s.q.third = std::exp(x[i++]);
    if (layout.r) {
        s.r.rx = std::exp(x[i++]);
        s.r.ry = std::exp(x[i++]);
    }
}

struct Problem
{
    TuningObjective objective;
    std::span<const Measurement> z;
    std::span<const Eigen::Vector2d> truth;
    Layout layout;
    FilterSettings settings;
    std::vector<FilterPoint> filtered; // reused across evaluations
    int evaluations = 0;
};

double evaluate(Problem &p)
{
    ++p.evaluations;
    runSegmentFilter(p.z, p.settings, p.filtered, nullptr);
    if (p.filtered.size() != p.z.size() || p.z.size() < 2)
        return kInf;
    double sum = 0.0;
    if (p.objective == TuningObjective::Oracle) {
        for (std::size_t k = 0; k < p.z.size(); ++k)
            sum += (p.filtered[k].position() - p.truth[k]).norm();
        sum /= double(p.z.size());
        return std::isfinite(sum) ? sum : kInf;
    }
    // Innovation likelihood. The filter keeps the posterior P⁺ and the NIS; with H = [I 0] and
    // S = P⁻ + R, the update gives P⁺_pp = R − R S⁻¹ R, so S = R (R − P⁺_pp)⁻¹ R and
    // ln det S = 2 ln det R − ln det(R − P⁺_pp) (exact for the Joseph form too).
    const Eigen::Matrix2d r = Eigen::Vector2d(p.settings.r.rx, p.settings.r.ry).asDiagonal();
    const double logDetR = std::log(p.settings.r.rx * p.settings.r.ry);
    int sinceStart = 0;
    int used = 0;
    for (const FilterPoint &f : p.filtered) {
        if (f.reinitialized || !std::isfinite(f.nis)) {
            sinceStart = 0;
            continue;
        }
        if (++sinceStart <= kBurnIn)
            continue;
        const double det = (r - f.positionCovariance()).determinant();
        if (!(det > 0.0))
            return kInf;
        sum += 0.5 * (f.nis + 2.0 * logDetR - std::log(det));
        ++used;
    }
    return used > 0 && std::isfinite(sum) ? sum : kInf;
}

double nloptObjective(unsigned n, const double *x, double *gradient, void *data)
{
    (void)n;
    (void)gradient; // derivative-free
    auto &p = *static_cast<Problem *>(data);
    fromVector(x, p.layout, p.settings);
    return evaluate(p);
}

} // namespace

int tunedParameters(MotionModel model, bool tuneR)
{
    return 2 + (modelInfo(model).third ? 1 : 0) + (tuneR ? 2 : 0);
}

int minimumTuningPointsForAnyModel(bool tuneR)
{
    int most = 0;
    for (const ModelInfo &info : motionModels())
        most = std::max(most, minimumTuningPoints(tunedParameters(info.id, tuneR)));
    return most;
}

Segment SegmentTuning::apply(const Segment &segment, bool withR) const
{
    Segment out = segment;
    if (!tuned())
        return out;
    out.q = q;
    if (withR)
        out.r = r;
    return out;
}

double tuningObjective(TuningObjective objective, std::span<const Measurement> z,
    std::span<const Eigen::Vector2d> truth, const FilterSettings &settings)
{
    Problem p { objective, z, truth, {}, settings, {}, 0 };
    return evaluate(p);
}

SegmentTuning tuneFilter(std::span<const Measurement> z, std::span<const Eigen::Vector2d> truth,
    const FilterSettings &start, const TuningOptions &options)
{
    SegmentTuning out;
    out.q = start.q;
    out.r = start.r;
    out.points = int(z.size());
    const ModelParameter *third = thirdParameter(start.model);
    const Layout layout { third != nullptr && start.q.third > 0.0, options.tuneR };
    out.parameters = layout.size();
    if (out.points < minimumTuningPoints(out.parameters)) {
        out.problem = QStringLiteral("%1 points; at least %2 are needed to tune %3 parameters")
                          .arg(out.points)
                          .arg(minimumTuningPoints(out.parameters))
                          .arg(out.parameters);
        return out;
    }
    if (options.objective == TuningObjective::Oracle && truth.size() != z.size()) {
        out.problem = QStringLiteral("the oracle objective needs the truth at every point");
        return out;
    }
    if (const auto invalid = validate(start)) {
        out.problem = *invalid;
        return out;
    }
    Problem p { options.objective, z, truth, layout, start, {}, 0 };
    p.settings.gating.enabled = false;
    p.settings.smoother = false;
    out.before = evaluate(p);

    std::vector<double> x = toVector(start, p.layout);
    const double span = options.rangeDecades * std::log(10.0);
    std::vector<double> lower(x.size()), upper(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        lower[i] = x[i] - span;
        upper[i] = x[i] + span;
    }
    // Never outside what the project file accepts (DESIGN §8), or a tuned project would not load
    // again: q and r within their key ranges, the third parameter within its own.
    const auto within = [&](std::size_t i, double lowest, double highest) {
        lower[i] = std::max(lower[i], std::log(lowest));
        upper[i] = std::min(upper[i], std::log(highest));
        x[i] = std::clamp(x[i], lower[i], upper[i]);
    };
    within(0, kMinProcessNoise, kMaxProcessNoise);
    within(1, kMinProcessNoise, kMaxProcessNoise);
    if (p.layout.third) { // the registry's range, where it is one (a minimum of 0 is no bound in log)
        if (third->minimum > 0.0)
            lower[2] = std::max(lower[2], std::log(third->minimum));
        if (third->maximum > third->minimum)
            upper[2] = std::min(upper[2], std::log(third->maximum));
        within(2, third->lowest, third->highest);
    }
    if (p.layout.r) {
        const std::size_t first = p.layout.third ? 3 : 2;
        within(first, kMinMeasurementNoise, kMaxMeasurementNoise);
        within(first + 1, kMinMeasurementNoise, kMaxMeasurementNoise);
    }

    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, unsigned(x.size()));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, nloptObjective, &p);
    nlopt_set_xtol_rel(opt, options.relativeTolerance);
    nlopt_set_xtol_abs1(opt, options.relativeTolerance);
    nlopt_set_maxeval(opt, options.maxEvaluations);
    std::vector<double> step(x.size(), 0.5); // a factor e^0.5 ≈ 1.6 for the first moves
    nlopt_set_initial_step(opt, step.data());
    double best = kInf;
    const nlopt_result status = nlopt_optimize(opt, x.data(), &best);
    nlopt_destroy(opt);
    out.evaluations = p.evaluations;

    if (status < 0 && status != NLOPT_ROUNDOFF_LIMITED) {
        out.problem = QStringLiteral("the optimiser failed (NLopt status %1)").arg(int(status));
        return out;
    }
    if (!(best < out.before)) { // the start was already the best the optimiser found
        out.after = out.before;
        return out;
    }
    FilterSettings fitted = start;
    fromVector(x.data(), p.layout, fitted);
    out.q = fitted.q;
    out.r = fitted.r;
    out.after = best;
    return out;
}

SegmentTuning tuneSegment(
    const PreparedData &data, const Project &project, int index, const TuningOptions &options)
{
    SegmentTuning out;
    out.segment = index;
    if (index < 0 || std::size_t(index) >= project.segments.size()) {
        out.problem = QStringLiteral("no segment %1").arg(index);
        return out;
    }
    const Segment &seg = project.segments[std::size_t(index)];
    const std::optional<MotionModel> model = toMotionModel(seg.model);
    if (!model) {
        out.problem = QStringLiteral("excluded");
        return out;
    }
    // The segment's clean points, as the EKF clean run sees them (pairs are sorted by time).
    std::vector<Measurement> z;
    std::vector<Eigen::Vector2d> truth;
    for (const PairedPoint &pair : data.alignment.pairs) {
        const double t = data.toSeconds(pair.t);
        if (t < seg.startS)
            continue;
        if (t > seg.endS)
            break;
        if ((pair.estimate - pair.truth).norm() > project.maxErrorM)
            continue;
        z.push_back({ t, pair.estimate });
        truth.push_back(pair.truth);
    }
    const ProcessNoise q = seg.q ? *seg.q : defaultProcessNoiseFor(data, seg);
    const MeasurementNoise r = seg.r ? *seg.r : defaultMeasurementNoiseFor(data, project, seg);
    SegmentTuning fit = tuneFilter(z, truth, segmentFilterSettings(project, *model, q, r), options);
    fit.segment = index;
    return fit;
}

std::vector<SegmentTuning> tuneSegments(
    const PreparedData &data, const Project &project, const TuningOptions &options)
{
    std::vector<SegmentTuning> out;
    out.reserve(project.segments.size());
    for (int i = 0; i < int(project.segments.size()); ++i)
        out.push_back(tuneSegment(data, project, i, options));
    return out;
}

} // namespace skytrace
