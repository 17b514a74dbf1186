#pragma once

// simulateRfDetections: the RF side of a simulated experiment — detections of the UAV's emitter at
// ~1 Hz, TDoA at the sensors with arrival-time noise, an occasional late (multipath) path at one
// sensor, detections of another emitter nearby (glitches), stretches without detections, each
// solved by the rf multilateration solver (known altitude) into a 2-D position estimate. Used by
// the scenario simulator (ExperimentSimulator) and by the simulation of estimates for a real flight
// (simulateRfForTruth). The emitter path is a function of time, so either source of "where the UAV
// was" works. Deterministic: every noise source draws from its own stream, and every detection
// advances each stream the same way whatever happens to it.

#include "geo/localframe.h"
#include "rf/tdoamodel.h"
#include "sim/experimentsimulator.h"
#include "sim/scenario.h"
#include "util/random.h"

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

namespace skytrace::sim {

// One random stream per RF noise source (split from the scenario's root generator by the caller).
struct RfStreams
{
    Random schedule;
    Random sync;
    Random dropout;
    Random glitch;
    Random timing;
    Random multipath;
};

// Where the emitter was: local x, y (m, in `frame`) and z (m, the sensors' datum) at t seconds from
// startTime; nullopt when unknown (no estimate is made then, counted as dropped).
struct EmitterPath
{
    double durationS = 0.0;
    TimeNs startTime = 0;
    double truthRateHz = 10.0; // the grid that RfOptions::syncProbability snaps report times to
    std::function<std::optional<Eigen::Vector3d>(double t)> positionAt;
    std::function<bool(double t)> blocked; // optional: no detections at t (e.g. rfDropout legs)
};

// Appends the estimates to result.estimates and counts detections, dropped and unsolved ones.
void simulateRfDetections(const EmitterPath &path, const LocalFrame &frame, const rf::TdoaModel &model,
    const RfOptions &options, RfStreams &streams, SimulationResult &result);

} // namespace skytrace::sim
