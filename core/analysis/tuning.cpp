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

// One filter run of a problem: its measurements, the truth at them, its settings (the fitted values
// shared with the problem's other runs, the rest its own).
struct Run
{
    std::span<const Measurement> z;
    std::span<const Eigen::Vector2d> truth;
    FilterSettings settings;
    std::vector<FilterPoint> filtered; // reused across evaluations
};

struct Problem
{
    TuningObjective objective;
    std::vector<Run> runs;
    Layout layout;
    int evaluations = 0;
};

// One run's part of the objective: the sum of its errors and their count (oracle), or its negative
// log-likelihood and the updates in it; false when the run is not usable.
bool evaluateRun(TuningObjective objective, Run &run, double &sum, int &used)
{
    runSegmentFilter(run.z, run.settings, run.filtered, nullptr);
    if (run.filtered.size() != run.z.size() || run.z.size() < 2)
        return false;
    if (objective == TuningObjective::Oracle) {
        for (std::size_t k = 0; k < run.z.size(); ++k)
            sum += (run.filtered[k].position() - run.truth[k]).norm();
        used += int(run.z.size());
        return true;
    }
    // Innovation likelihood. The filter keeps the posterior P⁺ and the NIS; with H = [I 0] and
    // S = P⁻ + R, the update gives P⁺_pp = R − R S⁻¹ R, so S = R (R − P⁺_pp)⁻¹ R and
    // ln det S = 2 ln det R − ln det(R − P⁺_pp) (exact for the Joseph form too).
    const Eigen::Matrix2d r = Eigen::Vector2d(run.settings.r.rx, run.settings.r.ry).asDiagonal();
    const double logDetR = std::log(run.settings.r.rx * run.settings.r.ry);
    int sinceStart = 0;
    for (const FilterPoint &f : run.filtered) {
        if (f.reinitialized || !std::isfinite(f.nis)) {
            sinceStart = 0;
            continue;
        }
        if (++sinceStart <= kBurnIn)
            continue;
        const double det = (r - f.positionCovariance()).determinant();
        if (!(det > 0.0))
            return false;
        sum += 0.5 * (f.nis + 2.0 * logDetR - std::log(det));
        ++used;
    }
    return true;
}

// The objective over all the runs: the mean error over all their points (oracle), the sum of their
// negative log-likelihoods; +inf when a run is not usable.
double evaluate(Problem &p)
{
    ++p.evaluations;
    double sum = 0.0;
    int used = 0;
    for (Run &run : p.runs)
        if (!evaluateRun(p.objective, run, sum, used))
            return kInf;
    if (p.objective == TuningObjective::Oracle)
        sum /= double(used);
    return used > 0 && std::isfinite(sum) ? sum : kInf;
}

double nloptObjective(unsigned n, const double *x, double *gradient, void *data)
{
    (void)n;
    (void)gradient; // derivative-free
    auto &p = *static_cast<Problem *>(data);
    for (Run &run : p.runs)
        fromVector(x, p.layout, run.settings);
    return evaluate(p);
}

// The fit of a problem from the log-parameters x (the start values: `start` holds the model, its
// third parameter and the values the result reports when nothing better is found); `out` has the
// points and parameters already.
void optimise(Problem &p, std::vector<double> x, const FilterSettings &start, const TuningOptions &options,
    SegmentTuning &out)
{
    const ModelParameter *third = thirdParameter(start.model);
    for (Run &run : p.runs) {
        run.settings.gating.enabled = false;
        run.settings.smoother = false;
    }
    out.before = evaluate(p);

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
        return;
    }
    if (!(best < out.before)) { // the start was already the best the optimiser found
        out.after = out.before;
        return;
    }
    FilterSettings fitted = start;
    fromVector(x.data(), p.layout, fitted);
    out.q = fitted.q;
    out.r = fitted.r;
    out.after = best;
    out.fitted = true;
}

// Why a fit of `points` points of `parameters` values is not made, or empty.
QString tooFew(int points, int parameters)
{
    if (points >= minimumTuningPoints(parameters))
        return {};
    return QStringLiteral("%1 points; at least %2 are needed to tune %3 parameters")
        .arg(points)
        .arg(minimumTuningPoints(parameters))
        .arg(parameters);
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
    Problem p { objective, {}, {}, 0 };
    p.runs.push_back({ z, truth, settings, {} });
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
    if (const QString few = tooFew(out.points, out.parameters); !few.isEmpty()) {
        out.problem = few;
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
    Problem p { options.objective, {}, layout, 0 };
    p.runs.push_back({ z, truth, start, {} });
    out.series = 1;
    optimise(p, toVector(start, layout), start, options, out);
    return out;
}

std::optional<TuningSeries> tuningSeries(const PreparedData &data, const Project &project, int index)
{
    if (index < 0 || std::size_t(index) >= project.segments.size())
        return std::nullopt;
    const Segment &seg = project.segments[std::size_t(index)];
    const std::optional<MotionModel> model = toMotionModel(seg.model);
    if (!model)
        return std::nullopt;
    TuningSeries series;
    series.segment = index;
    // The segment's clean points, as the EKF clean run sees them (pairs are sorted by time).
    for (const PairedPoint &pair : data.alignment.pairs) {
        const double t = data.toSeconds(pair.t);
        if (t < seg.startS)
            continue;
        if (t > seg.endS)
            break;
        if ((pair.estimate - pair.truth).norm() > project.maxErrorM)
            continue;
        series.z.push_back({ t, pair.estimate });
        series.truth.push_back(pair.truth);
    }
    const ProcessNoise q = seg.q ? *seg.q : defaultProcessNoiseFor(data, seg);
    const MeasurementNoise r = seg.r ? *seg.r : defaultMeasurementNoiseFor(data, project, seg);
    series.start = segmentFilterSettings(project, *model, q, r);
    return series;
}

SegmentTuning tuneSeries(std::span<const TuningSeries *const> series, const TuningOptions &options)
{
    SegmentTuning out;
    if (series.empty()) {
        out.problem = QStringLiteral("no segment to tune");
        return out;
    }
    const FilterSettings &first = series.front()->start;
    const ModelParameter *third = thirdParameter(first.model);
    const Layout layout { third != nullptr && first.q.third > 0.0, options.tuneR };
    out.parameters = layout.size();
    Problem p { options.objective, {}, layout, 0 };
    // The start: the geometric mean of the runs' own start values, weighted by their points.
    std::vector<double> x(std::size_t(layout.size()), 0.0);
    for (const TuningSeries *s : series) {
        if (s->start.model != first.model)
            qFatal("tuneSeries: series of different models");
        if (s->z.size() <= std::size_t(kBurnIn)) // nothing to fit on, whatever the objective
            continue;
        if (options.objective == TuningObjective::Oracle && s->truth.size() != s->z.size()) {
            out.problem = QStringLiteral("the oracle objective needs the truth at every point");
            return out;
        }
        if (const auto invalid = validate(s->start)) {
            out.problem = *invalid;
            return out;
        }
        const std::vector<double> own = toVector(s->start, layout);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += double(s->z.size()) * own[i];
        out.points += int(s->z.size());
        p.runs.push_back({ s->z, s->truth, s->start, {} });
    }
    out.series = int(p.runs.size());
    if (const QString few = tooFew(out.points, out.parameters); !few.isEmpty()) {
        out.problem = few;
        return out;
    }
    for (double &v : x)
        v /= double(out.points);
    FilterSettings start = first;
    fromVector(x.data(), layout, start);
    out.q = start.q;
    out.r = start.r;
    optimise(p, std::move(x), start, options, out);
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
    const std::optional<TuningSeries> series = tuningSeries(data, project, index);
    if (!series) {
        out.problem = QStringLiteral("excluded");
        return out;
    }
    SegmentTuning fit = tuneFilter(series->z, series->truth, series->start, options);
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
