#pragma once

// Covariance tuning per segment (issue #15, docs/tuning.md): the segment's process noise q (q.x,
// q.y and the model's third parameter) and optionally its measurement noise r, fitted to the data
// by NLopt's BOBYQA (bounded, derivative-free) in log-parameters, starting from the segment's
// current values (explicit, or the DESIGN §6 defaults from the data) and bounded to a few decades
// around them (and to the third parameter's range in the model registry). Two objectives:
//   Oracle — the mean error of the filtered positions against the truth (the paper's figure of
//            merit): what the truth says is best, for a report; needs the truth.
//   InnovationLikelihood — the negative log-likelihood of the innovations ν_k ~ N(0, S_k) of the
//            RF estimates: ½ Σ (νᵀS⁻¹ν + ln det S) over the updates after the first two; no truth.
// The runs are the segment's clean run (its clean points, gating off), as the EKF clean statistics.
// Pure computation; the project is not changed (apply() writes the result into a segment).

#include "analysis/prepareddata.h"
#include "project/project.h"
#include "project/tuningsettings.h"
#include "tracking/segmentfilter.h"

#include <QString>

#include <optional>
#include <span>
#include <vector>

namespace skytrace {

// The fewest points a fit of `parameters` noise values is made on: ten observations per fitted
// value (the rule of thumb of regression), each update giving two (the x and y components of its
// innovation, or of its error for the oracle), after the first kTuningBurnIn updates that the
// likelihood skips: 2 + 5 × parameters (12 for CV's q, 17 for CT's, 22 and 27 with r). On fewer the
// optimiser fits the noise of the few points: simulated CV at 1 Hz (q 0.5 m²/s³, r 25 m²), likelihood
// with r, 300 seeds: the fit ran away (q 100× up or r 100× down) in 69 % of the fits on 4 points,
// 4 % on 8 and none on 22 (docs/tuning.md).
inline constexpr int kTuningBurnIn = 2;
inline constexpr int kTuningObservationsPerParameter = 10;
constexpr int minimumTuningPoints(int parameters)
{
    return kTuningBurnIn + (kTuningObservationsPerParameter * parameters + 1) / 2;
}

// How many values tuning fits for a model: q.x, q.y, the model's third parameter (CT's ω, Singer's
// τ) if it has one, and r.x, r.y when `tuneR`.
int tunedParameters(MotionModel model, bool tuneR);
// The most any registry model needs: the points an automatically proposed segment should hold so that
// it can be tuned whichever model it gets.
int minimumTuningPointsForAnyModel(bool tuneR);

struct SegmentTuning
{
    int segment = -1; // index into Project::segments
    ProcessNoise q; // the fitted values (the start values when nothing was fitted)
    MeasurementNoise r;
    double before = 0.0; // the objective at the start values (metres for Oracle, nats for the likelihood)
    double after = 0.0; // and at the fitted ones (<= before)
    int evaluations = 0;
    int points = 0; // the clean points the filter ran on
    int parameters = 0; // how many values the fit adjusts (tunedParameters)
    int series = 0; // the filter runs the fit was made over (1 for a segment; tuneSeries: several)
    bool fitted = false; // q and r are values the optimiser found better than the start
    QString problem; // why the segment was not tuned (excluded, too few points, …); empty when it was

    // Not tuned because it has fewer than minimumTuningPoints(parameters) points (then `problem`
    // says so in English; the GUI words it from the numbers).
    bool tooFewPoints() const
    {
        return !tuned() && parameters > 0 && points < minimumTuningPoints(parameters);
    }

    bool tuned() const { return problem.isEmpty(); }
    // The segment with the fitted q (and r when tuned): explicit values, as if typed in.
    Segment apply(const Segment &segment, bool withR) const;
};

// The objective of one filter run on measurements z (and the truth at their times for Oracle);
// +inf when the run is not usable (fewer than 2 points, a non-finite result).
double tuningObjective(TuningObjective objective, std::span<const Measurement> z,
    std::span<const Eigen::Vector2d> truth, const FilterSettings &settings);

// Fits one filter: `start` gives the model, convention, init and the start values of q and r.
SegmentTuning tuneFilter(std::span<const Measurement> z, std::span<const Eigen::Vector2d> truth,
    const FilterSettings &start, const TuningOptions &options);

// One filtered segment as tuning sees it: its clean points (as the EKF clean run), the truth at them,
// and its filter (model, convention, init, its q and r: explicit or the DESIGN §6 defaults).
struct TuningSeries
{
    int segment = -1; // index into Project::segments
    std::vector<Measurement> z;
    std::vector<Eigen::Vector2d> truth;
    FilterSettings start;
};
// Segment `index`'s series; nullopt for an excluded segment (or no such segment).
std::optional<TuningSeries> tuningSeries(const PreparedData &data, const Project &project, int index);

// One q (and r with options.tuneR) for many segments of one model (all of `series` must be of the
// same model), e.g. of many flights (leave-one-flight-out, docs/campaigns.md): the objective summed
// over the runs — the oracle's mean error over all their points, the sum of their negative
// log-likelihoods — each run keeping its own init, convention and (without tuneR) its own r. Starts
// from the geometric mean of the runs' start values weighted by their points, bounded as tuneFilter;
// `before` is the objective with every run at its own start values, and when nothing better is found
// `fitted` is false (the runs keep their own). Runs of at most kTuningBurnIn points are left out; the
// minimum is minimumTuningPoints over all the points. For one series the same fit as tuneFilter but
// for the start (its own values).
SegmentTuning tuneSeries(std::span<const TuningSeries *const> series, const TuningOptions &options);

// Tunes segment `index` of the project on its clean points.
SegmentTuning tuneSegment(
    const PreparedData &data, const Project &project, int index, const TuningOptions &options);

// Every segment (excluded ones and those with too few points come back untuned, with the reason).
std::vector<SegmentTuning> tuneSegments(
    const PreparedData &data, const Project &project, const TuningOptions &options);

} // namespace skytrace
