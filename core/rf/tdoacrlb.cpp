#include "rf/tdoacrlb.h"

#include "rf/tdoamodel.h"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace skytrace::rf {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Gᵀ (I + 11ᵀ)⁻¹ G with G_j = (u_j − u_ref)[0..D), reference = sensor 0, (I + 11ᵀ)⁻¹ = I − 11ᵀ/N.
template<int D>
Eigen::Matrix<double, D, D> information(
    std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept
{
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    Mat info = Mat::Zero();
    const int n = int(sensors.size());
    if (n < 2)
        return info;
    auto unit = [&](const Eigen::Vector3d &s) -> Vec {
        const Eigen::Vector3d d = point - s;
        const double norm = d.norm();
        return norm > 0.0 ? Vec(d.template head<D>() / norm) : Vec::Zero();
    };
    const Vec uRef = unit(sensors[0]);
    Vec sum = Vec::Zero();
    for (int i = 1; i < n; ++i) {
        const Vec g = unit(sensors[size_t(i)]) - uRef;
        info.noalias() += g * g.transpose();
        sum += g;
    }
    info.noalias() -= sum * sum.transpose() / double(n);
    return info;
}

template<int D>
Eigen::Matrix<double, D, D> covarianceFrom(const Eigen::Matrix<double, D, D> &info, double sigmaNs) noexcept
{
    using Mat = Eigen::Matrix<double, D, D>;
    const double scale = info.trace();
    const double det = info.determinant();
    // Relative test: an information matrix this close to rank-deficient gives no usable bound.
    if (!(scale > 0.0) || !(det > 1e-12 * std::pow(scale, D)))
        return Mat::Constant(kInf);
    const double rangeSigma = nsToMetres(sigmaNs);
    return info.inverse() * (rangeSigma * rangeSigma);
}

} // namespace

TdoaCrlb::TdoaCrlb(std::vector<Eigen::Vector3d> sensors)
    : m_sensors(std::move(sensors))
{ }

Eigen::Matrix2d TdoaCrlb::horizontalInformation(
    std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept
{
    return information<2>(sensors, point);
}

Eigen::Matrix3d TdoaCrlb::information3d(
    std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept
{
    return information<3>(sensors, point);
}

Eigen::Matrix2d TdoaCrlb::horizontalCovariance(
    std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point, double sigmaNs) noexcept
{
    return covarianceFrom<2>(information<2>(sensors, point), sigmaNs);
}

Eigen::Matrix3d TdoaCrlb::covariance3d(
    std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point, double sigmaNs) noexcept
{
    return covarianceFrom<3>(information<3>(sensors, point), sigmaNs);
}

double TdoaCrlb::gdopAt(std::span<const Eigen::Vector3d> sensors, const Eigen::Vector3d &point) noexcept
{
    const Eigen::Matrix2d info = information<2>(sensors, point);
    const double trace = info.trace();
    const double det = info.determinant();
    if (!(trace > 0.0) || !(det > 1e-12 * trace * trace))
        return kInf;
    return std::sqrt(trace / det); // trace of the 2×2 inverse = trace / det
}

Eigen::Matrix2d TdoaCrlb::horizontalCovariance(const Eigen::Vector3d &point, double sigmaNs) const noexcept
{
    return horizontalCovariance(m_sensors, point, sigmaNs);
}

Eigen::Matrix3d TdoaCrlb::covariance3d(const Eigen::Vector3d &point, double sigmaNs) const noexcept
{
    return covariance3d(m_sensors, point, sigmaNs);
}

double TdoaCrlb::gdopAt(const Eigen::Vector3d &point) const noexcept { return gdopAt(m_sensors, point); }

} // namespace skytrace::rf
