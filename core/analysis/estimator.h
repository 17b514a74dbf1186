#pragma once

// The estimators of an analysis as data (issue #12): every run that turns the RF estimates into a
// track — the paper's EKF on the raw and on the clean points, the NIS-gated EKF, the RTS smoother of
// either, the IMM over the whole flight — is an Estimator, and one EstimatorInfo row describes it
// to everything that lists runs: analyze() (which points it runs on, when it is enabled), the
// comparisons, the statistics table, report.json, points.csv, the CDF plot and its legend, the
// hover read-outs and the inspector. Adding an estimator is an enumerator, a row in estimator.cpp
// and the code that fills its outputs in analysis.cpp; the lists follow.
//
// The RF estimates themselves are not an Estimator: they are the measurements every estimator
// runs on, held as PointResult::rf beside the truth.

#include <QString>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace skytrace {

struct FilterConfig; // project/project.h

enum class Estimator : std::uint8_t
{
    EkfRaw, // the segment's filter on every paired point (DESIGN §5)
    EkfClean, // the same filter on the segment's clean points only
    EkfGated, // on every point, refusing those the NIS gate finds inconsistent (filter.gating)
    SmoothRaw, // the RTS smoother of the raw run (filter.smoother)
    SmoothClean, // the RTS smoother of the clean run
    ImmRaw, // the IMM over the whole flight, every paired point (filter.imm)
    ImmClean, // the IMM over the whole flight's clean points
};
inline constexpr int kEstimatorCount = 7;

// Which RF points an estimator takes in (and so which points its errors are over).
enum class EstimatorInput : std::uint8_t
{
    Raw, // every paired point, glitches included
    Clean // the points with an RF error ≤ max_error_m
};

// The family an estimator belongs to: its report.json comparison key ("ekf", "smoother", "imm") and
// its line style.
enum class EstimatorMethod : std::uint8_t
{
    Ekf,
    GatedEkf,
    Smoother,
    Imm
};

struct EstimatorInfo
{
    Estimator id;
    const char *key; // "ekf_raw": report.json overall key, points.csv column prefix
    // Its key in report.json's per-segment objects, nullptr where segments do not report it: the
    // paper's Tables III/IV name the EKF clean "ekf", the RTS clean is "smoother" (kept as they
    // were published, so that scripts reading report.json keep working).
    const char *segmentKey;
    const char *curveName; // "ekfRaw": the plot object name of its curves (CDF, trajectory)
    const char *label; // "EKF raw": legends, tables, read-outs, translated in context "Estimator"
    const char *comparisonKey; // "raw": report.json overall.compared key, Comparison::key
    const char *methodKey; // "ekf": the estimator side's key inside a comparison
    // The comparison's point set: "filtered_raw" / "filtered_clean" (the filtered segments' points),
    // "all_raw" / "all_clean" (every paired point).
    const char *pointsKey;
    EstimatorInput input;
    EstimatorMethod method;
    bool segmentwise; // runs per segment with the segment's model (false: over the whole flight)
};

std::span<const EstimatorInfo> estimators();
const EstimatorInfo &estimatorInfo(Estimator id);
inline constexpr std::size_t index(Estimator id) noexcept { return std::size_t(id); }

// Whether the project runs the estimator (EKF raw and clean always; the others by their switch).
bool estimatorEnabled(Estimator id, const FilterConfig &filter);
std::vector<Estimator> enabledEstimators(const FilterConfig &filter);

// The translated label ("EKF raw").
QString estimatorLabel(Estimator id);

// The dash pattern of the estimator's curves in units of the pen width, empty for a solid line;
// the same in the views and the exported figures.
std::span<const double> estimatorDashPattern(Estimator id);

} // namespace skytrace
