#pragma once

// The analysis pipeline, a plain function of (inputs, settings) → results (CONVENTIONS: compute is
// separate from drawing). Called the same way by tests, the headless runner and the GUI's live rerun.
//   loadExperiment(project) → prepareData(experiment, project) → analyze(prepared, project)
// analyze() is the cheap stage (cleaning, segments, per-segment EKF on raw and clean points,
// statistics, CDFs): it never fails; problems of single segments are reported as warnings.

#include "analysis/analysisresult.h"
#include "analysis/prepareddata.h"

namespace skytrace {

AnalysisResult analyze(const PreparedData &data, const Project &project);

// analyze()'s stages, in order, each callable on its own:
// the paired points with their RF errors and clean flags (no estimator outputs yet);
std::vector<PointResult> buildPoints(const PreparedData &data, const Project &project);
// the segment results and the segmentwise estimators' outputs (EKF raw, clean, gated; RTS) on
// result.points;
void filterSegments(const PreparedData &data, const Project &project, AnalysisResult &result);
// the IMM's outputs over the whole flight (filter.imm);
void runImmOverFlight(const Project &project, AnalysisResult &result);
// every estimator's statistics per segment and overall, the CDFs and the RF-vs-estimator
// comparisons, from the outputs on result.points.
void summarize(const Project &project, AnalysisResult &result);

// The σ an estimate's position can have from the sensor geometry alone (issue #27): sqrt of the
// trace of the horizontal TDoA CRLB (rf::TdoaCrlb, known emitter altitude) at the ESTIMATE's own
// position — no truth needed, as in the field — for the project's cleaning.timing_sigma_ns per
// sensor. A solution on the far branch of the hyperbolae lies where the geometry is poor and is
// rated accordingly. Altitudes as the RF simulator sets them (sim/truthrfsimulation.h): a sensor
// without one stands on a 2 m mast on the ground (the first truth fix's altitude, 0 without one);
// the emitter flies at the truth's altitude at the estimate's time (linear between the samples,
// the same datum as the sensors'), else kNominalHeightM above the sensors' mean. Unavailable (NaN)
// with fewer than 3 sensors; +inf where the geometry is singular.
class PredictedSigma
{
public:
    static constexpr double kMastM = 2.0;
    static constexpr double kNominalHeightM = 36.0; // as skytrace-sim's diagnostics (the demo's flight)

    PredictedSigma(const PreparedData &data, double timingSigmaNs);
    bool available() const { return m_sensors.size() >= 3; }
    const std::vector<Eigen::Vector3d> &sensors() const { return m_sensors; }
    // The emitter altitude used at t seconds from t0.
    double altitudeAt(double tS) const;
    // σ (m) of an estimate at `position` (frame, m) at time tS; NaN when unavailable.
    double at(const Eigen::Vector2d &position, double tS) const;

private:
    const PreparedData *m_data;
    std::vector<Eigen::Vector3d> m_sensors;
    double m_timingSigmaNs;
    double m_nominalAltitude = 0.0;
};

// Truth samples of [startS, endS] as index range [first, last) into PreparedData::truthT.
std::pair<int, int> truthRange(const PreparedData &data, double startS, double endS);

// The defaults of DESIGN §6 for one segment (used when q or r is omitted, and by the GUI's
// "estimate from truth"): q from the truth inside, r from the clean errors of the points inside.
ProcessNoise defaultProcessNoiseFor(const PreparedData &data, const Segment &segment);
MeasurementNoise defaultMeasurementNoiseFor(
    const PreparedData &data, const Project &project, const Segment &segment);

// The settings of a segment's paper runs (raw and clean EKF): the project's convention, init and
// smoother with the segment's model, q and r; gating off (the gated run is separate).
FilterSettings segmentFilterSettings(
    const Project &project, MotionModel model, const ProcessNoise &q, const MeasurementNoise &r);

} // namespace skytrace
