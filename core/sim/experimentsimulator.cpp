#include "sim/experimentsimulator.h"

#include "geo/localframe.h"
#include "rf/tdoamodel.h"
#include "sim/rfdetectionsimulator.h"
#include "sim/trajectory.h"
#include "sim/truthrfsimulation.h"
#include "util/random.h"

#include <algorithm>
#include <cmath>

namespace skytrace::sim {

namespace {

// Sub-stream ids: one per noise source.
enum Stream : quint64
{
    GpsNoise = 1,
    GpsDrops,
    Jitter,
    Schedule,
    Sync,
    Dropout,
    Glitch,
    Timing,
    Multipath
};

double roundMs(double seconds) { return std::round(seconds * 1000.0) / 1000.0; }

QString modelOf(const Leg &leg)
{
    if (!leg.model.isEmpty())
        return leg.model;
    switch (leg.kind) {
    case Leg::Kind::ConstantAcceleration:
        return QStringLiteral("CA");
    case Leg::Kind::ConstantTurn:
        return QStringLiteral("CT");
    case Leg::Kind::ConstantVelocity:
    case Leg::Kind::Hover:
        break;
    }
    return QStringLiteral("CV");
}

// The wind/pilot disturbance: an Ornstein–Uhlenbeck velocity on the truth grid, integrated to a
// position offset (trapezoidal) and interpolated linearly in between.
class Disturbance
{
public:
    Disturbance(const TruthOptions &options, int samples, double dt, Random rng)
        : m_dt(dt)
    {
        m_offset.assign(size_t(samples), Eigen::Vector2d::Zero());
        if (options.velocityJitter <= 0.0)
            return;
        const double rho = std::exp(-dt / std::max(options.velocityJitterTimeS, dt));
        const double kick = options.velocityJitter * std::sqrt(1.0 - rho * rho);
        Eigen::Vector2d w(rng.normal() * options.velocityJitter, rng.normal() * options.velocityJitter);
        for (int k = 1; k < samples; ++k) {
            const Eigen::Vector2d next = rho * w + kick * Eigen::Vector2d(rng.normal(), rng.normal());
            m_offset[size_t(k)] = m_offset[size_t(k) - 1] + 0.5 * (w + next) * dt;
            w = next;
        }
    }

    Eigen::Vector2d at(double t) const
    {
        const double u = std::clamp(t / m_dt, 0.0, double(m_offset.size() - 1));
        const size_t k = std::min(size_t(u), m_offset.size() - 2);
        const double f = u - double(k);
        return (1.0 - f) * m_offset[k] + f * m_offset[k + 1];
    }

private:
    double m_dt;
    std::vector<Eigen::Vector2d> m_offset;
};

std::vector<SimulatedSegment> segmentsOf(const Trajectory &trajectory)
{
    std::vector<SimulatedSegment> out;
    for (int i = 0; i < trajectory.legCount(); ++i) {
        const Leg &leg = trajectory.leg(i);
        if (leg.segment.isEmpty())
            continue;
        if (!out.empty() && out.back().name == leg.segment && i > 0
            && trajectory.leg(i - 1).segment == leg.segment) {
            out.back().endS = roundMs(trajectory.legEnd(i));
            continue;
        }
        out.push_back(
            { leg.segment, roundMs(trajectory.legStart(i)), roundMs(trajectory.legEnd(i)), modelOf(leg) });
    }
    // Inclusive ends: a segment stops 1 ms before the next one starts so that none overlap.
    for (size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i].endS >= out[i + 1].startS)
            out[i].endS = roundMs(out[i + 1].startS - 0.001);
    }
    return out;
}

} // namespace

Expected<SimulationResult> ExperimentSimulator::run(const Scenario &scenario)
{
    const int sensorCount = int(scenario.sensors.size());
    if (sensorCount < 3)
        return makeError(QStringLiteral("scenario %1: needs at least 3 sensors").arg(scenario.name));
    if (scenario.legs.empty())
        return makeError(QStringLiteral("scenario %1: the flight plan has no legs").arg(scenario.name));
    if (!(scenario.truth.rateHz > 0.0) || !(scenario.rf.meanIntervalS > 0.0))
        return makeError(QStringLiteral("scenario %1: sampling rates must be positive").arg(scenario.name));

    // The sensors' centre as the analysis takes it (a circular mean of longitudes: any longitude).
    const GeoPoint centre = centreOf(scenario.sensors);
    auto frame = LocalFrame::create(FrameSpec {}, centre.lat, centre.lon);
    if (!frame)
        return frame.error();

    std::vector<Eigen::Vector3d> sensorsLocal;
    for (const Sensor &s : scenario.sensors) {
        const Eigen::Vector2d xy = frame->toLocal(s.lat, s.lon);
        sensorsLocal.push_back({ xy.x(), xy.y(), std::isnan(s.alt) ? 0.0 : s.alt });
    }
    auto model = rf::TdoaModel::create(sensorsLocal, scenario.rf.referenceSensor);
    if (!model)
        return makeError(QStringLiteral("scenario %1: %2").arg(scenario.name, model.error().message));

    const Trajectory trajectory(frame->toLocal(scenario.startLat, scenario.startLon), scenario.startAlt,
        scenario.startHeadingDeg, scenario.legs);
    const double duration = trajectory.duration();
    const double dt = 1.0 / scenario.truth.rateHz;
    const int samples = int(std::floor(duration * scenario.truth.rateHz + 1e-9)) + 1;

    Random root(scenario.seed);
    Random gpsNoise = root.split(GpsNoise);
    Random gpsDrops = root.split(GpsDrops);
    const Disturbance disturbance(scenario.truth, std::max(samples, 2), dt, root.split(Jitter));
    RfStreams streams { root.split(Schedule), root.split(Sync), root.split(Dropout), root.split(Glitch),
        root.split(Timing), root.split(Multipath) };

    SimulationResult result;
    result.sensors = scenario.sensors;
    result.flightDurationS = duration;

    // GPS truth: grid times in whole milliseconds, Gauss–Markov error, random drops and gaps.
    const TruthOptions &truth = scenario.truth;
    const double rho = truth.gpsCorrelationS > 0.0 ? std::exp(-dt / truth.gpsCorrelationS) : 0.0;
    const double kick = std::sqrt(1.0 - rho * rho);
    Eigen::Vector3d gpsError(gpsNoise.normal() * truth.gpsSigmaM, gpsNoise.normal() * truth.gpsSigmaM,
        gpsNoise.normal() * truth.altSigmaM);
    result.truth.fixes.reserve(size_t(samples));
    for (int k = 0; k < samples; ++k) {
        if (k > 0) {
            const Eigen::Vector3d n(gpsNoise.normal(), gpsNoise.normal(), gpsNoise.normal());
            gpsError = rho * gpsError
                + kick
                    * Eigen::Vector3d(
                        n.x() * truth.gpsSigmaM, n.y() * truth.gpsSigmaM, n.z() * truth.altSigmaM);
        }
        const double t = k * dt;
        const bool randomDrop = gpsDrops.bernoulli(truth.dropProbability);
        const bool inGap = std::any_of(
            truth.gaps.begin(), truth.gaps.end(), [t](const TimeWindow &w) { return w.contains(t); });
        if (k > 0 && k + 1 < samples && (randomDrop || inGap))
            continue;
        const TrajectoryState state = trajectory.stateAt(t);
        const Eigen::Vector2d xy = state.position + disturbance.at(t) + gpsError.head<2>();
        const GeoPoint geo = frame->toGeo(xy.x(), xy.y());
        GeoFix fix;
        fix.t = scenario.startTime + std::llround(k * 1000.0 / truth.rateHz) * kNsPerMs;
        fix.lat = geo.lat;
        fix.lon = geo.lon;
        fix.alt = state.altitude + gpsError.z();
        result.truth.fixes.push_back(fix);
    }

    // RF estimates.
    EmitterPath path;
    path.durationS = duration;
    path.startTime = scenario.startTime;
    path.truthRateHz = truth.rateHz;
    path.positionAt = [&](double t) -> std::optional<Eigen::Vector3d> {
        const TrajectoryState state = trajectory.stateAt(t);
        const Eigen::Vector2d uav = state.position + disturbance.at(t);
        return Eigen::Vector3d(uav.x(), uav.y(), state.altitude);
    };
    path.blocked = [&](double t) {
        const int leg = trajectory.legAt(t);
        return leg >= 0 && trajectory.leg(leg).rfDropout;
    };
    simulateRfDetections(path, *frame, *model, scenario.rf, streams, result);

    result.segments = segmentsOf(trajectory);
    return result;
}

} // namespace skytrace::sim
