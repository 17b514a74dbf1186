#pragma once

// Trajectory is the noise-free flight of a list of legs in the local frame (x east, y north, metres):
// the state at the start of every leg is computed once, and stateAt(t) evaluates the motion within a
// leg in closed form (no integration drift, any t). Owns a copy of the legs. Times are seconds from
// the start of the first leg; outside [0, duration()] the state is clamped to the ends.

#include "sim/scenario.h"

#include <Eigen/Core>

#include <vector>

namespace skytrace::sim {

struct TrajectoryState
{
    Eigen::Vector2d position = Eigen::Vector2d::Zero(); // m
    double altitude = 0.0; // m
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero(); // m/s, east and north
    double headingDeg = 0.0; // compass; kept through hover so a later leg can continue it
    double speed() const { return velocity.norm(); }
};

class Trajectory
{
public:
    Trajectory(
        const Eigen::Vector2d &start, double startAltitude, double startHeadingDeg, std::vector<Leg> legs);

    double duration() const noexcept { return m_legStart.empty() ? 0.0 : m_legStart.back(); }
    int legCount() const noexcept { return int(m_legs.size()); }
    const Leg &leg(int i) const { return m_legs[size_t(i)]; }
    double legStart(int i) const { return m_legStart[size_t(i)]; }
    double legEnd(int i) const { return m_legStart[size_t(i) + 1]; }
    // The leg flown at t (the later one at a boundary); -1 when there are no legs.
    int legAt(double t) const noexcept;

    TrajectoryState stateAt(double t) const noexcept;

    // The state reached after flying `leg` for tau seconds from `from`.
    static TrajectoryState propagate(const TrajectoryState &from, const Leg &leg, double tau) noexcept;

private:
    std::vector<Leg> m_legs;
    std::vector<double> m_legStart; // legCount() + 1 entries; the last is the end
    std::vector<TrajectoryState> m_startState; // legCount() + 1 entries; the last is the final state
};

} // namespace skytrace::sim
