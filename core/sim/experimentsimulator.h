#pragma once

// ExperimentSimulator turns a Scenario into the three inputs of an experiment — GPS truth (10 Hz,
// correlated noise, dropped samples, gaps), RF position estimates (~1 Hz: TDoA at the sensors with
// timing noise, occasional multipath delay on one sensor and detections of other emitters, solved
// with the rf multilateration solver) and the sensors — plus the segmentation implied by the legs.
// Everything is computed in the ENU frame at the sensors' mean lat/lon (DESIGN §3's default), so the
// analysis sees the simulated geometry unchanged. Deterministic: the scenario's seed fixes every draw,
// and each noise source has its own sub-stream so that changing one option does not reshuffle the
// others. Fails (Error) when the scenario is unusable (fewer than 3 sensors, no legs, no frame).

#include "data/track.h"
#include "sim/scenario.h"
#include "util/expected.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace skytrace::sim {

// One RF estimate with what the simulator knows about it.
struct SimulatedEstimate
{
    GeoFix fix; // as written (time, lat, lon, sigma = sqrt(trace CRLB))
    Eigen::Vector2d local; // estimate in the simulation frame (m)
    Eigen::Vector2d truthLocal; // where the UAV really was at fix.t (m)
    double errorM = 0.0; // ‖local − truthLocal‖
    bool glitch = false; // the detection came from another emitter
    bool multipath = false; // one sensor had a late path
};

// A segment of the flight as a project file lists it (seconds from t0 = the first truth sample).
struct SimulatedSegment
{
    QString name;
    double startS = 0.0;
    double endS = 0.0;
    QString model; // "CV", "CA", "CT" or "excluded"
};

struct SimulationResult
{
    std::vector<Sensor> sensors;
    Track truth; // the GPS log as written
    std::vector<SimulatedEstimate> estimates;
    std::vector<SimulatedSegment> segments;
    double flightDurationS = 0.0;
    int detections = 0; // RF detections attempted (before dropouts)
    int droppedDetections = 0; // lost to dropouts (random stretches and rfDropout legs)
    int unsolved = 0; // the solver did not converge (simulateRfForTruth: or its σ was over 1 km)
};

class ExperimentSimulator
{
public:
    static Expected<SimulationResult> run(const Scenario &scenario);
};

} // namespace skytrace::sim
