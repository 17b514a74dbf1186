#pragma once

// TdoaModel is the measurement model of a time-difference-of-arrival sensor network: for an emitter at
// p, measurement j is the range difference to the reference sensor, d_i(p) − d_ref(p) with
// d_i = ‖p − s_i‖, for every sensor i ≠ ref in sensor order (the reference is left out). Times are in
// nanoseconds and converted with c = 299 792 458 m/s.
// Positions are in a local metric frame (x east, y north, z up, metres). The model owns a copy of the
// sensor positions; create() refuses layouts it cannot work with (fewer than 3 or more than kMaxSensors
// sensors, a reference out of range, coincident sensors, non-finite coordinates).
// All evaluation functions are allocation-free (vectors with a fixed maximum size).

#include "util/expected.h"

#include <Eigen/Core>

#include <vector>

namespace skytrace::rf {

inline constexpr double kSpeedOfLight = 299'792'458.0; // m/s
inline constexpr double kMetresPerNs = kSpeedOfLight * 1e-9;
inline constexpr int kMaxSensors = 16;

// One value per measurement (or per sensor); stack storage, at most kMaxSensors entries.
using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxSensors, 1>;
// ∂(range difference)/∂p, one row per measurement.
using MeasurementJacobian = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxSensors, 3>;

inline double nsToMetres(double ns) noexcept { return ns * kMetresPerNs; }
inline double metresToNs(double metres) noexcept { return metres / kMetresPerNs; }

class TdoaModel
{
public:
    static Expected<TdoaModel> create(std::vector<Eigen::Vector3d> sensors, int reference = 0);

    int sensorCount() const noexcept { return int(m_sensors.size()); }
    int measurementCount() const noexcept { return sensorCount() - 1; }
    int reference() const noexcept { return m_reference; }
    const std::vector<Eigen::Vector3d> &sensors() const noexcept { return m_sensors; }
    const Eigen::Vector3d &referenceSensor() const noexcept { return m_sensors[size_t(m_reference)]; }
    // The sensor that measurement j compares with the reference.
    int sensorOfMeasurement(int j) const noexcept { return j < m_reference ? j : j + 1; }

    // Range differences (metres) and TDoAs (ns) of an emitter at p.
    MeasurementVector rangeDifferences(const Eigen::Vector3d &p) const noexcept;
    MeasurementVector tdoasNs(const Eigen::Vector3d &p) const noexcept;
    // TDoAs (ns) from per-sensor arrival times (ns, one per sensor): arrival_i − arrival_ref.
    MeasurementVector tdoasFromArrivals(const MeasurementVector &arrivalNs) const noexcept;
    // Jacobian of rangeDifferences(p): row j = u_i − u_ref with u = (p − s)/‖p − s‖ (zero row where p
    // coincides with a sensor).
    MeasurementJacobian jacobian(const Eigen::Vector3d &p) const noexcept;

private:
    TdoaModel(std::vector<Eigen::Vector3d> sensors, int reference);

    std::vector<Eigen::Vector3d> m_sensors;
    int m_reference = 0;
};

} // namespace skytrace::rf
