#include "sim/trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skytrace::sim {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector2d headingVector(double headingDeg)
{
    return { std::sin(headingDeg * kDegToRad), std::cos(headingDeg * kDegToRad) };
}

double headingOf(const Eigen::Vector2d &v, double fallback)
{
    if (v.norm() < 1e-9)
        return fallback;
    const double h = std::atan2(v.x(), v.y()) / kDegToRad;
    return h < 0.0 ? h + 360.0 : h;
}

double wrapHeading(double h)
{
    h = std::fmod(h, 360.0);
    return h < 0.0 ? h + 360.0 : h;
}

} // namespace

Trajectory::Trajectory(
    const Eigen::Vector2d &start, double startAltitude, double startHeadingDeg, std::vector<Leg> legs)
    : m_legs(std::move(legs))
{
    TrajectoryState state;
    state.position = start;
    state.altitude = startAltitude;
    state.headingDeg = wrapHeading(startHeadingDeg);
    double t = 0.0;
    m_legStart.reserve(m_legs.size() + 1);
    m_startState.reserve(m_legs.size() + 1);
    for (const Leg &leg : m_legs) {
        m_legStart.push_back(t);
        m_startState.push_back(state);
        const double duration = std::max(0.0, leg.durationS);
        state = propagate(state, leg, duration);
        t += duration;
    }
    m_legStart.push_back(t);
    m_startState.push_back(state);
}

int Trajectory::legAt(double t) const noexcept
{
    if (m_legs.empty())
        return -1;
    const auto it = std::upper_bound(m_legStart.begin(), m_legStart.end() - 1, t);
    return std::clamp(int(it - m_legStart.begin()) - 1, 0, legCount() - 1);
}

TrajectoryState Trajectory::stateAt(double t) const noexcept
{
    if (m_legs.empty())
        return m_startState.front();
    if (t >= duration())
        return m_startState.back();
    const int i = legAt(std::max(t, 0.0));
    return propagate(m_startState[size_t(i)], m_legs[size_t(i)], std::max(t, 0.0) - m_legStart[size_t(i)]);
}

TrajectoryState Trajectory::propagate(const TrajectoryState &from, const Leg &leg, double tau) noexcept
{
    TrajectoryState s = from;
    s.altitude = from.altitude + leg.climbRate * tau;
    switch (leg.kind) {
    case Leg::Kind::ConstantVelocity: {
        const double speed = std::isnan(leg.speed) ? from.speed() : leg.speed;
        const double heading = std::isnan(leg.headingDeg) ? from.headingDeg : wrapHeading(leg.headingDeg);
        s.velocity = speed * headingVector(heading);
        s.position = from.position + s.velocity * tau;
        s.headingDeg = heading;
        break;
    }
    case Leg::Kind::ConstantAcceleration: {
        const Eigen::Vector2d along = headingVector(from.headingDeg);
        const Eigen::Vector2d right(along.y(), -along.x());
        const Eigen::Vector2d a
            = leg.acceleration + leg.alongTrackAcceleration * along + leg.acrossTrackAcceleration * right;
        s.velocity = from.velocity + a * tau;
        s.position = from.position + from.velocity * tau + 0.5 * a * tau * tau;
        s.headingDeg = headingOf(s.velocity, from.headingDeg);
        break;
    }
    case Leg::Kind::ConstantTurn: {
        const double speed = from.speed();
        const double omega = leg.turnRateDegS * kDegToRad; // clockwise, rad/s
        const double h0 = from.headingDeg * kDegToRad;
        const double h = h0 + omega * tau;
        if (std::abs(omega * tau) < 1e-9) {
            s.position = from.position + from.velocity * tau;
        } else {
            // ∫ speed·(sin h, cos h) dτ with h = h0 + ωτ.
            s.position = from.position
                + (speed / omega) * Eigen::Vector2d(std::cos(h0) - std::cos(h), std::sin(h) - std::sin(h0));
        }
        s.headingDeg = wrapHeading(h / kDegToRad);
        s.velocity = speed * Eigen::Vector2d(std::sin(h), std::cos(h));
        break;
    }
    case Leg::Kind::Hover:
        s.velocity.setZero();
        s.position = from.position;
        break;
    }
    return s;
}

} // namespace skytrace::sim
