#pragma once

// The description of a simulated experiment: sensors, a flight plan of motion legs from a take-off
// point, and how the GPS truth and the RF estimates are sampled and corrupted. Plain values; the
// ExperimentSimulator turns one into files. Angles are compass degrees (0 = north, 90 = east);
// positive turn rates are clockwise (right turns), so DESIGN §6's ω (counter-clockwise, rad/s) is
// −turnRateDegS·π/180.

#include "data/timestamp.h"
#include "data/track.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace skytrace::sim {

// One piece of the flight plan, flown for durationS seconds from the state the previous leg ended in.
struct Leg
{
    enum class Kind
    {
        ConstantVelocity, // speed and heading (NaN keeps the current one; a change is a jump)
        ConstantAcceleration, // velocity += acceleration · t (a vector, east/north)
        ConstantTurn, // the velocity turns at turnRateDegS, speed constant
        Hover, // velocity 0 (only climbRate moves the UAV)
    };

    Kind kind = Kind::ConstantVelocity;
    double durationS = 0.0;
    double speed = kNaN; // CV: m/s
    double headingDeg = kNaN; // CV: compass degrees
    Eigen::Vector2d acceleration = Eigen::Vector2d::Zero(); // CA: m/s², east and north
    double alongTrackAcceleration = 0.0; // CA: m/s² added along the heading at the leg's start
    double acrossTrackAcceleration = 0.0; // CA: m/s² added to its right
    double turnRateDegS = 0.0; // CT: deg/s, positive = clockwise
    double climbRate = 0.0; // m/s, any kind
    QString segment; // analysis segment; consecutive legs with the same name form one; empty = none
    QString model; // "CV", "CA", "CT" or "excluded"; empty = from the kind (Hover counts as CV)
    bool rfDropout = false; // no RF estimates while this leg is flown (the paper's gaps)

    static Leg cv(double durationS, double speed = kNaN, double headingDeg = kNaN)
    {
        Leg leg;
        leg.kind = Kind::ConstantVelocity;
        leg.durationS = durationS;
        leg.speed = speed;
        leg.headingDeg = headingDeg;
        return leg;
    }
    static Leg ca(double durationS, double accelEast, double accelNorth)
    {
        Leg leg;
        leg.kind = Kind::ConstantAcceleration;
        leg.durationS = durationS;
        leg.acceleration = { accelEast, accelNorth };
        return leg;
    }
    // Acceleration along and across (positive = to the right) the heading at the leg's start.
    static Leg caAlongTrack(double durationS, double along, double across = 0.0)
    {
        Leg leg = ca(durationS, 0.0, 0.0);
        leg.alongTrackAcceleration = along;
        leg.acrossTrackAcceleration = across;
        return leg;
    }
    static Leg ct(double durationS, double turnRateDegS)
    {
        Leg leg;
        leg.kind = Kind::ConstantTurn;
        leg.durationS = durationS;
        leg.turnRateDegS = turnRateDegS;
        return leg;
    }
    static Leg hover(double durationS, double climbRate = 0.0)
    {
        Leg leg;
        leg.kind = Kind::Hover;
        leg.durationS = durationS;
        leg.climbRate = climbRate;
        return leg;
    }

    Leg inSegment(const QString &name) const
    {
        Leg leg = *this;
        leg.segment = name;
        return leg;
    }
    // Part of an excluded stretch (take-off, gaps): listed with model "excluded".
    Leg excluded(const QString &name) const
    {
        Leg leg = inSegment(name);
        leg.model = QStringLiteral("excluded");
        return leg;
    }
    Leg withClimb(double rate) const
    {
        Leg leg = *this;
        leg.climbRate = rate;
        return leg;
    }
    Leg withRfDropout() const
    {
        Leg leg = *this;
        leg.rfDropout = true;
        return leg;
    }
};

// A closed time window in seconds from the first truth sample.
struct TimeWindow
{
    double startS = 0.0;
    double endS = 0.0;
    bool contains(double t) const { return t >= startS && t <= endS; }
};

struct TruthOptions
{
    double rateHz = 10.0;
    double gpsSigmaM = 0.3; // horizontal GPS error per axis (m)
    double gpsCorrelationS = 20.0; // Gauss–Markov time constant of that error; 0 = white
    double altSigmaM = 0.5;
    double dropProbability = 0.01; // single samples lost at random (never the first or the last)
    std::vector<TimeWindow> gaps; // longer outages
    double velocityJitter = 0.0; // m/s, σ of an Ornstein–Uhlenbeck velocity disturbance (wind, pilot)
    double velocityJitterTimeS = 4.0;
};

struct RfOptions
{
    double meanIntervalS = 1.0; // one detection per interval on average
    double intervalJitterS = 0.2; // each interval is mean ± uniform jitter
    double timingSigmaNs = 20.0; // arrival-time noise per sensor
    double multipathProbability = 0.1; // per detection: one random sensor receives a late path
    double multipathMinNs = 20.0;
    double multipathMaxNs = 100.0;
    double glitchProbability = 0.1; // per detection: the signal came from another emitter
    double glitchMinM = 80.0; // distance of that emitter from the UAV
    double glitchMaxM = 400.0;
    double dropoutProbability = 0.0; // per detection: a stretch without estimates starts
    double dropoutMinS = 2.0;
    double dropoutMaxS = 6.0;
    double syncProbability = 0.0; // estimate time snapped to the truth's sample grid (exact alignment)
    int referenceSensor = 0;
};

struct Scenario
{
    QString name;
    quint64 seed = 1;
    TimeNs startTime = 0; // UTC of the first truth sample (= t0)
    std::vector<Sensor> sensors; // WGS84; alt in metres, same datum as the UAV's altitude
    double startLat = 0.0;
    double startLon = 0.0;
    double startAlt = 0.0; // ground altitude at take-off (m)
    double startHeadingDeg = 0.0; // heading the UAV faces before the first leg
    std::vector<Leg> legs;
    TruthOptions truth;
    RfOptions rf;
};

} // namespace skytrace::sim
