#include "sim/rfdetectionsimulator.h"

#include "rf/multilaterationsolver.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skytrace::sim {

namespace {

double roundMs(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }

} // namespace

void simulateRfDetections(const EmitterPath &path, const LocalFrame &frame, const rf::TdoaModel &model,
    const RfOptions &rfo, RfStreams &streams, SimulationResult &result)
{
    const int sensorCount = model.sensorCount();
    const double duration = path.durationS;
    rf::MultilaterationOptions solverOptions;
    solverOptions.timingSigmaNs = rfo.timingSigmaNs;
    double dropoutUntil = -1.0;
    for (double t = streams.schedule.uniform(0.0, rfo.meanIntervalS); t <= duration;
         t += rfo.meanIntervalS + streams.schedule.uniform(-rfo.intervalJitterS, rfo.intervalJitterS)) {
        // The reported time: whole milliseconds, or the truth grid when the logs are synchronised.
        double tr = roundMs(t);
        if (streams.sync.bernoulli(rfo.syncProbability))
            tr = std::round(t * path.truthRateHz) / path.truthRateHz;
        tr = std::clamp(tr, 0.0, duration);
        ++result.detections;

        // Draw everything for this detection first, so that each stream advances the same way whatever
        // happens to the detection.
        const bool startDropout = streams.dropout.bernoulli(rfo.dropoutProbability);
        const double dropoutLength = streams.dropout.uniform(rfo.dropoutMinS, rfo.dropoutMaxS);
        const bool isGlitch = streams.glitch.bernoulli(rfo.glitchProbability);
        const double glitchDistance = streams.glitch.uniform(rfo.glitchMinM, rfo.glitchMaxM);
        const double glitchBearing = streams.glitch.uniform(0.0, 2.0 * std::numbers::pi);
        rf::MeasurementVector arrivalNoise(sensorCount);
        for (int s = 0; s < sensorCount; ++s)
            arrivalNoise[s] = streams.timing.normal() * rfo.timingSigmaNs;
        const bool isMultipath = streams.multipath.bernoulli(rfo.multipathProbability);
        const int multipathSensor = streams.multipath.uniformInt(sensorCount);
        const double multipathDelay = streams.multipath.uniform(rfo.multipathMinNs, rfo.multipathMaxNs);

        if (tr < dropoutUntil || (path.blocked && path.blocked(tr))) {
            ++result.droppedDetections;
            continue;
        }
        if (startDropout) {
            dropoutUntil = tr + dropoutLength;
            ++result.droppedDetections;
            continue;
        }
        const std::optional<Eigen::Vector3d> uav = path.positionAt(tr);
        if (!uav) {
            ++result.droppedDetections;
            continue;
        }

        Eigen::Vector3d emitter = *uav;
        if (isGlitch)
            emitter.head<2>()
                += glitchDistance * Eigen::Vector2d(std::cos(glitchBearing), std::sin(glitchBearing));

        rf::MeasurementVector arrivals(sensorCount);
        for (int s = 0; s < sensorCount; ++s)
            arrivals[s] = rf::metresToNs((emitter - model.sensors()[size_t(s)]).norm()) + arrivalNoise[s];
        if (isMultipath)
            arrivals[multipathSensor] += multipathDelay;

        solverOptions.altitude = emitter.z();
        const rf::MultilaterationResult solved
            = rf::MultilaterationSolver(solverOptions).solve(model, model.tdoasFromArrivals(arrivals));
        if (!solved.converged || !solved.position.allFinite()) {
            ++result.unsolved;
            continue;
        }

        SimulatedEstimate estimate;
        estimate.local = solved.position.head<2>();
        estimate.truthLocal = uav->head<2>();
        estimate.errorM = (estimate.local - estimate.truthLocal).norm();
        estimate.glitch = isGlitch;
        estimate.multipath = isMultipath;
        const GeoPoint geo = frame.toGeo(estimate.local.x(), estimate.local.y());
        estimate.fix.t = path.startTime + std::llround(tr * 1000.0) * kNsPerMs;
        estimate.fix.lat = geo.lat;
        estimate.fix.lon = geo.lon;
        estimate.fix.sigma = std::sqrt(solved.covariance.trace());
        result.estimates.push_back(estimate);
    }
}

} // namespace skytrace::sim
