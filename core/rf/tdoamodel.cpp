#include "rf/tdoamodel.h"

#include <cmath>

namespace skytrace::rf {

namespace {

Eigen::Vector3d unitFrom(const Eigen::Vector3d &sensor, const Eigen::Vector3d &p) noexcept
{
    const Eigen::Vector3d d = p - sensor;
    const double n = d.norm();
    return n > 0.0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero();
}

} // namespace

Expected<TdoaModel> TdoaModel::create(std::vector<Eigen::Vector3d> sensors, int reference)
{
    const int n = int(sensors.size());
    if (n < 3)
        return makeError(QStringLiteral("TDoA needs at least 3 sensors, got %1").arg(n));
    if (n > kMaxSensors)
        return makeError(QStringLiteral("TDoA supports at most %1 sensors, got %2").arg(kMaxSensors).arg(n));
    if (reference < 0 || reference >= n)
        return makeError(QStringLiteral("reference sensor %1 out of range 0..%2").arg(reference).arg(n - 1));
    for (int i = 0; i < n; ++i) {
        if (!sensors[size_t(i)].allFinite())
            return makeError(QStringLiteral("sensor %1 has a non-finite position").arg(i + 1));
        for (int k = 0; k < i; ++k) {
            if ((sensors[size_t(i)] - sensors[size_t(k)]).norm() < 1e-3)
                return makeError(QStringLiteral("sensors %1 and %2 coincide").arg(k + 1).arg(i + 1));
        }
    }
    return TdoaModel(std::move(sensors), reference);
}

TdoaModel::TdoaModel(std::vector<Eigen::Vector3d> sensors, int reference)
    : m_sensors(std::move(sensors))
    , m_reference(reference)
{ }

MeasurementVector TdoaModel::rangeDifferences(const Eigen::Vector3d &p) const noexcept
{
    MeasurementVector out(measurementCount());
    const double dRef = (p - referenceSensor()).norm();
    for (int j = 0; j < measurementCount(); ++j)
        out[j] = (p - m_sensors[size_t(sensorOfMeasurement(j))]).norm() - dRef;
    return out;
}

MeasurementVector TdoaModel::tdoasNs(const Eigen::Vector3d &p) const noexcept
{
    MeasurementVector out = rangeDifferences(p);
    for (int j = 0; j < out.size(); ++j)
        out[j] = metresToNs(out[j]);
    return out;
}

MeasurementVector TdoaModel::tdoasFromArrivals(const MeasurementVector &arrivalNs) const noexcept
{
    MeasurementVector out(measurementCount());
    for (int j = 0; j < measurementCount(); ++j)
        out[j] = arrivalNs[sensorOfMeasurement(j)] - arrivalNs[m_reference];
    return out;
}

MeasurementJacobian TdoaModel::jacobian(const Eigen::Vector3d &p) const noexcept
{
    MeasurementJacobian out(measurementCount(), 3);
    const Eigen::Vector3d uRef = unitFrom(referenceSensor(), p);
    for (int j = 0; j < measurementCount(); ++j)
        out.row(j) = (unitFrom(m_sensors[size_t(sensorOfMeasurement(j))], p) - uRef).transpose();
    return out;
}

} // namespace skytrace::rf
