#pragma once

// TdoaCrlb predicts how well a TDoA network can locate an emitter: the Cramér–Rao lower bound of the
// position and the geometric dilution of precision (GDOP) at any point.
// Each sensor's arrival time has independent noise of σ (ns); the range differences to the reference
// are then correlated, with covariance (cσ)²(I + 11ᵀ). The Fisher information of the position is
// J = Gᵀ (I + 11ᵀ)⁻¹ G / (cσ)², G the Jacobian of the range differences (TdoaModel::jacobian), and
// (I + 11ᵀ)⁻¹ = I − 11ᵀ/N in closed form (N sensors), so one evaluation is O(N) with no allocation
// and no matrix inverse beyond 2×2/3×3. The bound does not depend on which sensor is the reference.
// "Horizontal" quantities assume the emitter altitude is known (the 2-D solver); the 3-D ones estimate
// z too. GDOP = sqrt(trace(CRLB)) / (cσ): metres of horizontal position error per metre of range
// error. A singular geometry (emitter on the baseline extension of too few sensors, fewer than three
// sensors) gives +inf.

#include <Eigen/Core>

#include <span>
#include <vector>

namespace skytrace::rf {

class TdoaCrlb
{
public:
    explicit TdoaCrlb(std::vector<Eigen::Vector3d> sensors);

    const std::vector<Eigen::Vector3d> &sensors() const noexcept { return m_sensors; }

    // Position covariance bound (m²) for arrival-time noise sigmaNs (ns) per sensor.
    Eigen::Matrix2d horizontalCovariance(const Eigen::Vector3d &point, double sigmaNs) const noexcept;
    Eigen::Matrix3d covariance3d(const Eigen::Vector3d &point, double sigmaNs) const noexcept;
    // Horizontal GDOP at point (known altitude); +inf where the geometry is singular.
    double gdopAt(const Eigen::Vector3d &point) const noexcept;

    // The same for any sensor list without building an object (used by the solver).
    // Fisher information for a range-difference noise of 1 m per arrival (i.e. cσ = 1 m).
    static Eigen::Matrix2d horizontalInformation(
        std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept;
    static Eigen::Matrix3d information3d(
        std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept;
    static Eigen::Matrix2d horizontalCovariance(
        std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point, double sigmaNs) noexcept;
    static Eigen::Matrix3d covariance3d(
        std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point, double sigmaNs) noexcept;
    static double gdopAt(std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept;

private:
    std::vector<Eigen::Vector3d> m_sensors;
};

// Horizontal GDOP of a sensor layout at a point: the cheap call behind a GDOP map.
inline double gdopAt(const std::vector<Eigen::Vector3d> &sensors, const Eigen::Vector3d &point) noexcept
{
    return TdoaCrlb::gdopAt(sensors, point);
}

} // namespace skytrace::rf
