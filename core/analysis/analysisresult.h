#pragma once

// Everything the views, tables, exports and the headless report show: a plain value produced by
// analyze() from (PreparedData, Project). Positions are in the project frame (metres), times in
// seconds from t0. Points are the paired estimates k = 1…K in time order.

#include "analysis/errorstatistics.h"
#include "analysis/estimator.h"
#include "project/project.h"
#include "tracking/consistency.h"
#include "tracking/filtersettings.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace skytrace {

inline std::array<double, kMotionModelCount> nanProbabilities() noexcept
{
    std::array<double, kMotionModelCount> p;
    p.fill(std::numeric_limits<double>::quiet_NaN());
    return p;
}

// An optional position in 16 bytes (NaN = absent) instead of std::optional's 24, used like
// std::optional<Eigen::Vector2d>: a long flight has millions of PointResults with seven of them
// (issue #14: memory per sample). A position with a NaN coordinate counts as absent.
class OptionalPoint
{
public:
    OptionalPoint() noexcept
        : m_p(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN())
    { }
    OptionalPoint(std::nullopt_t) noexcept // NOLINT(google-explicit-constructor): as std::optional
        : OptionalPoint()
    { }
    OptionalPoint(const Eigen::Vector2d &p) noexcept // NOLINT(google-explicit-constructor)
        : m_p(p)
    { }
    bool has_value() const noexcept { return !std::isnan(m_p.x()) && !std::isnan(m_p.y()); }
    explicit operator bool() const noexcept { return has_value(); }
    const Eigen::Vector2d &operator*() const noexcept { return m_p; }
    const Eigen::Vector2d *operator->() const noexcept { return &m_p; }
    const Eigen::Vector2d &value() const noexcept { return m_p; }
    void reset() noexcept { *this = OptionalPoint(); }

private:
    Eigen::Vector2d m_p;
};

struct PointResult
{
    int k = 0; // 1-based index among paired points
    int estimateIndex = 0;
    TimeNs t = 0; // UTC ns
    double tS = 0.0; // seconds from t0
    Eigen::Vector2d truth = Eigen::Vector2d::Zero();
    Eigen::Vector2d rf = Eigen::Vector2d::Zero();
    double rfError = 0.0;
    bool clean = false; // rfError <= max_error_m (and, with that rule, predicted σ within its limit)
    // With cleaning.max_predicted_sigma_m: the σ predicted from the sensor geometry at the estimate
    // (analysis.h, PredictedSigma; NaN without the rule) and whether it exceeds the limit.
    bool overPredictedSigma = false;
    double predictedSigmaM = std::numeric_limits<double>::quiet_NaN();
    int segment = -1; // index into AnalysisResult::segments, -1 = in no segment

    // Each estimator's position (estimator.h); absent where it has none: outside segments and in
    // excluded ones (the segmentwise runs), and for glitches (the clean runs).
    std::array<OptionalPoint, kEstimatorCount> outputs {};
    const OptionalPoint &output(Estimator e) const noexcept { return outputs[index(e)]; }
    void setOutput(Estimator e, const Eigen::Vector2d &position) noexcept { outputs[index(e)] = position; }
    // The estimator's error against the truth (m), NaN where it has no output. Computed, not stored:
    // a long flight has millions of points.
    double error(Estimator e) const noexcept
    {
        const OptionalPoint &o = outputs[index(e)];
        return o ? (*o - truth).norm() : std::numeric_limits<double>::quiet_NaN();
    }
    // Mode probabilities of the clean IMM run after this point, indexed by int(MotionModel) (0 for
    // models that are not IMM modes; NaN for glitches and without the IMM).
    std::array<double, kMotionModelCount> immProbability = nanProbabilities();
    double nisRaw = std::numeric_limits<double>::quiet_NaN();
    double nisClean = std::numeric_limits<double>::quiet_NaN();
    double neesClean = std::numeric_limits<double>::quiet_NaN(); // position NEES against truth
    bool gated = false; // rejected by the NIS gate of the gated run (on the raw data, where the glitches are)
    bool outlierRaw = false; // refused by the raw run's outlier screen (consistency.h): an outlier by NIS
};

struct SegmentResult
{
    Segment segment; // as configured
    SegmentModel model = MotionModel::CV;
    int firstPoint = -1; // index into points of the first point inside, -1 if none
    int lastPoint = -1;
    int n = 0; // paired points inside
    int nClean = 0;
    ProcessNoise q; // used (configured or default from truth)
    MeasurementNoise r;
    bool qFromData = false;
    bool rFromData = false;
    // With filter.adaptive_r: the R the clean run ended on (r is where it started).
    std::optional<MeasurementNoise> rAdapted;
    // The paper's Tables III/IV: RF and EKF over the segment's clean points (RF: its raw points too).
    ErrorStatistics rfClean, rfRaw;
    // Each estimator over the segment's points where it has an output (n = 0 where it did not run).
    std::array<ErrorStatistics, kEstimatorCount> estimatorStatistics {};
    const ErrorStatistics &statistics(Estimator e) const noexcept { return estimatorStatistics[index(e)]; }
    ErrorStatistics &statistics(Estimator e) noexcept { return estimatorStatistics[index(e)]; }
    double meanSpeed = 0, stdSpeed = 0; // truth speed inside (m/s)
    double meanAccel = 0, stdAccel = 0; // truth |a| inside (m/s²)
    // The verdicts on the raw and the clean run (ran = false where a run does not exist).
    RunConsistency consistencyRaw, consistencyClean;
    QString warning; // why the segment was not filtered, or other notes
    bool filtered() const { return warning.isEmpty() && model != SegmentModel::Excluded; }
    // A run of the segment lost track (the timeline hatches it).
    bool lostTrack() const { return consistencyRaw.lost() || consistencyClean.lost(); }
    bool inconsistent() const
    {
        return bool(consistencyRaw.inconsistent) || bool(consistencyClean.inconsistent);
    }
};

// One RF-vs-estimator comparison over exactly the same points: the RF errors and the estimator's
// errors of every point the estimator produced an output for (EKF raw: the points of the filtered
// segments; EKF clean: their clean points; IMM: every paired point, …). Every RF-vs-filter number the
// tables, reports and CDFs show comes from one of these, so that both sides always have the same n.
struct Comparison
{
    Estimator id = Estimator::EkfRaw; // the estimator side
    QString key; // report.json overall.compared key: raw, clean, gated, smoother_raw, smoother_clean,
                 // imm_raw, imm_clean
    QString estimatorKey; // the estimator side's key in report.json: ekf, smoother, imm
    QString label; // "EKF raw", "RTS clean", …
    // Which points, as a key shared by comparisons over the same set: filtered_raw, filtered_clean,
    // all_raw, all_clean (all_*: every paired point, like the paper's RF-only figures).
    QString pointsKey;
    ErrorStatistics rf, estimator;
    EmpiricalCdf cdfRf, cdfEstimator;
    int n() const { return estimator.n; }
};

// One estimator's run over the flight: its statistics and CDF over the points it has an output
// for. enabled = false where the project does not run it (n = 0).
struct RunOutput
{
    Estimator estimator = Estimator::EkfRaw;
    bool enabled = false;
    ErrorStatistics stats;
    EmpiricalCdf cdf;
};

struct AnalysisResult
{
    std::vector<PointResult> points;
    std::vector<SegmentResult> segments;

    // Overall: RF over all paired points (raw) and their clean subset (the paper's RF-only figures);
    // each estimator over the points it has an output for (`runs`). These are over DIFFERENT points:
    // compare RF with an estimator only through `compared` below.
    ErrorStatistics rfRaw, rfClean;
    EmpiricalCdf cdfRfRaw, cdfRfClean;
    std::array<RunOutput, kEstimatorCount> runs {};
    const RunOutput &run(Estimator e) const noexcept { return runs[index(e)]; }
    RunOutput &run(Estimator e) noexcept { return runs[index(e)]; }
    // The enabled estimators, in Estimator order.
    std::vector<Estimator> enabledEstimators() const
    {
        std::vector<Estimator> out;
        for (const RunOutput &r : runs)
            if (r.enabled)
                out.push_back(r.estimator);
        return out;
    }
    // The IMM (filter.imm): no segmentation, q per mode and r from the whole flight's data.
    std::array<ProcessNoise, kMotionModelCount> immQ {}; // indexed by int(MotionModel)
    MeasurementNoise immR;

    // RF vs each estimator over the same points: raw, clean, then gated / smoother / IMM when enabled.
    std::vector<Comparison> compared;
    const Comparison *comparison(const QString &key) const
    {
        for (const Comparison &c : compared)
            if (c.key == key)
                return &c;
        return nullptr;
    }
    const Comparison *comparison(Estimator e) const
    {
        for (const Comparison &c : compared)
            if (c.id == e)
                return &c;
        return nullptr;
    }
    int divergedRaw = 0; // segments whose raw run lost track
    int divergedClean = 0;
    int inconsistentRaw = 0; // segments whose raw run is inconsistent (and did not lose track)
    int inconsistentClean = 0;
    int outliersRaw = 0; // measurements the raw runs' outlier screens refused

    int truthSamples = 0;
    int estimates = 0;
    int paired = 0;
    int unpaired = 0;
    int cleanedAway = 0; // paired points with error > max_error_m
    // With cleaning.max_predicted_sigma_m: paired points whose predicted σ exceeds it (some may be
    // over max_error_m too; the clean set leaves out both).
    int cleanedByGeometry = 0;
    std::optional<double> maxPredictedSigmaM;
    int gatedCount = 0;
    double maxErrorM = 60.0;
    QStringList warnings;
};

} // namespace skytrace
