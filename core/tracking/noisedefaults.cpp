#include "tracking/noisedefaults.h"

#include "tracking/modelregistry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace skytrace {

namespace {

// Welford's running mean/variance: stable for the large offsets of projected coordinates.
class RunningVariance
{
public:
    void add(double v) noexcept
    {
        ++m_n;
        const double d = v - m_mean;
        m_mean += d / double(m_n);
        m_m2 += d * (v - m_mean);
    }
    // Sample variance; 0 with fewer than two values (the floor then applies).
    double variance() const noexcept { return m_n > 1 ? m_m2 / double(m_n - 1) : 0.0; }

private:
    qint64 m_n = 0;
    double m_mean = 0.0;
    double m_m2 = 0.0;
};

struct Sample
{
    double t, x, y;
};

// First differences of a time series of 2-D values, at the interval midpoints.
std::vector<Sample> differentiate(const std::vector<Sample> &in)
{
    std::vector<Sample> out;
    out.reserve(in.size());
    for (std::size_t k = 0; k + 1 < in.size(); ++k) {
        const double dt = in[k + 1].t - in[k].t;
        if (!(dt > 0.0))
            continue;
        const Sample d { 0.5 * (in[k].t + in[k + 1].t), (in[k + 1].x - in[k].x) / dt,
            (in[k + 1].y - in[k].y) / dt };
        if (std::isfinite(d.x) && std::isfinite(d.y))
            out.push_back(d);
    }
    return out;
}

double floored(double v, double floor) noexcept { return std::isfinite(v) ? std::max(v, floor) : floor; }

} // namespace

ProcessNoise defaultProcessNoise(
    MotionModel model, std::span<const double> t, std::span<const double> x, std::span<const double> y)
{
    const std::size_t n = std::min({ t.size(), x.size(), y.size() });
    std::vector<Sample> positions;
    positions.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
        positions.push_back({ t[k], x[k], y[k] });
    const std::vector<Sample> velocities = differentiate(positions);

    RunningVariance qx, qy, qOmega;
    const ModelInfo &info = modelInfo(model);
    if (info.truthNoise == TruthNoise::AccelerationVariance) {
        for (const Sample &a : differentiate(velocities)) {
            qx.add(a.x);
            qy.add(a.y);
        }
    } else {
        for (const Sample &v : velocities) {
            qx.add(v.x);
            qy.add(v.y);
        }
    }
    for (std::size_t k = 0; k + 1 < velocities.size(); ++k) {
        const Sample &v0 = velocities[k], &v1 = velocities[k + 1];
        const double dt = v1.t - v0.t;
        if (!(dt > 0.0) || std::hypot(v0.x, v0.y) < kMinSpeedForHeading
            || std::hypot(v1.x, v1.y) < kMinSpeedForHeading)
            continue;
        double dTheta = std::atan2(v1.y, v1.x) - std::atan2(v0.y, v0.x);
        // atan2 differences lie in (−2π, 2π); one wrap brings them to (−π, π].
        if (dTheta > std::numbers::pi)
            dTheta -= 2.0 * std::numbers::pi;
        else if (dTheta <= -std::numbers::pi)
            dTheta += 2.0 * std::numbers::pi;
        qOmega.add(dTheta / dt);
    }
    // The third parameter: var ω where the model takes it from the truth (and, harmlessly, for models
    // without one), its registry default otherwise.
    const double third = !info.third || info.third->fromTruthTurnRate
        ? floored(qOmega.variance(), kProcessNoiseFloor)
        : info.third->defaultValue;
    return ProcessNoise { floored(qx.variance(), kProcessNoiseFloor),
        floored(qy.variance(), kProcessNoiseFloor), third };
}

QString measurementNoisePresetName(MeasurementNoisePreset preset)
{
    switch (preset) {
    case MeasurementNoisePreset::MeanSquare:
        return QStringLiteral("mean-square");
    case MeasurementNoisePreset::PaperLiteral:
        return QStringLiteral("paper-literal");
    }
    return {};
}

std::optional<MeasurementNoisePreset> parseMeasurementNoisePreset(const QString &text)
{
    const QString t = text.trimmed();
    for (MeasurementNoisePreset p :
        { MeasurementNoisePreset::MeanSquare, MeasurementNoisePreset::PaperLiteral }) {
        if (t.compare(measurementNoisePresetName(p), Qt::CaseInsensitive) == 0)
            return p;
    }
    return std::nullopt;
}

namespace {

double axisNoise(std::span<const double> e, MeasurementNoisePreset preset) noexcept
{
    double sum = 0.0;
    qint64 n = 0;
    for (double v : e) {
        if (!std::isfinite(v))
            continue;
        sum += preset == MeasurementNoisePreset::MeanSquare ? v * v : std::abs(v);
        ++n;
    }
    return n > 0 ? std::max(sum / double(n), kMeasurementNoiseFloor) : kMeasurementNoiseFloor;
}

} // namespace

MeasurementNoise defaultMeasurementNoise(
    std::span<const double> ex, std::span<const double> ey, MeasurementNoisePreset preset)
{
    return MeasurementNoise { axisNoise(ex, preset), axisNoise(ey, preset) };
}

} // namespace skytrace
