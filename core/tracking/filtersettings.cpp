#include "tracking/filtersettings.h"

#include "tracking/modelregistry.h"

#include <cmath>
#include <limits>

namespace skytrace {

QString motionModelName(MotionModel model) { return QLatin1String(modelInfo(model).name); }

std::optional<MotionModel> parseMotionModel(const QString &text)
{
    const QString t = text.trimmed();
    for (const ModelInfo &m : motionModels()) {
        if (t.compare(QLatin1String(m.name), Qt::CaseInsensitive) == 0)
            return m.id;
    }
    return std::nullopt;
}

QString noiseConventionName(NoiseConvention convention)
{
    switch (convention) {
    case NoiseConvention::Continuous:
        return QStringLiteral("continuous");
    case NoiseConvention::Discrete:
        return QStringLiteral("discrete");
    }
    return {};
}

std::optional<NoiseConvention> parseNoiseConvention(const QString &text)
{
    const QString t = text.trimmed();
    for (NoiseConvention c : { NoiseConvention::Continuous, NoiseConvention::Discrete }) {
        if (t.compare(noiseConventionName(c), Qt::CaseInsensitive) == 0)
            return c;
    }
    return std::nullopt;
}

namespace {

// A variance or standard deviation: zero would make P or S singular, NaN poisons every later step.
std::optional<QString> checkPositive(const char *key, double value)
{
    if (std::isfinite(value) && value > 0.0)
        return std::nullopt;
    return QStringLiteral("%1 must be a positive finite number, got %2")
        .arg(QLatin1StringView(key), QString::number(value));
}

} // namespace

std::optional<QString> validate(const FilterSettings &s)
{
    const ModelInfo &model = modelInfo(s.model);
    const QByteArray thirdKey = model.third ? QByteArray("q.") + model.third->key : QByteArray();
    const double inf = std::numeric_limits<double>::infinity();
    const struct
    {
        const char *key;
        double value;
        bool used;
        double lowest, highest; // beyond the positive finite numbers
    } checks[] = {
        { "q.x", s.q.qx, true, kMinProcessNoise, kMaxProcessNoise },
        { "q.y", s.q.qy, true, kMinProcessNoise, kMaxProcessNoise },
        { thirdKey.constData(), s.q.third, model.third.has_value(), model.third ? model.third->lowest : 0.0,
            model.third ? model.third->highest : inf },
        { "r.x", s.r.rx, true, kMinMeasurementNoise, kMaxMeasurementNoise },
        { "r.y", s.r.ry, true, kMinMeasurementNoise, kMaxMeasurementNoise },
        { "init.sigma_v", s.init.sigmaV, true, 0.0, inf },
        { "init.sigma_a", s.init.sigmaA, model.usesSigmaA, 0.0, inf },
        { "init.sigma_omega", s.init.sigmaOmega, model.usesSigmaOmega, 0.0, inf },
    };
    for (const auto &c : checks) {
        if (!c.used)
            continue;
        if (auto message = checkPositive(c.key, c.value))
            return message;
        if (!(c.value >= c.lowest && c.value <= c.highest))
            return QStringLiteral("%1 must be from %2 to %3, got %4")
                .arg(QLatin1StringView(c.key), QString::number(c.lowest), QString::number(c.highest),
                    QString::number(c.value));
    }
    if (s.adaptiveR.enabled) {
        if (s.adaptiveR.window < 4 || s.adaptiveR.window > kMaxAdaptiveWindow)
            return QStringLiteral("adaptive_r.window must be from 4 to %1, got %2")
                .arg(kMaxAdaptiveWindow)
                .arg(s.adaptiveR.window);
        if (!(s.adaptiveR.floorM > 0.0) || !std::isfinite(s.adaptiveR.floorM))
            return QStringLiteral("adaptive_r.floor_m must be a positive finite number, got %1")
                .arg(s.adaptiveR.floorM);
    }
    if (s.gating.enabled) {
        const double p = s.gating.probability;
        if (!(p > 0.0 && p < 1.0)) // also rejects NaN
            return QStringLiteral("gating.probability must lie strictly between 0 and 1, got %1")
                .arg(QString::number(p));
        if (s.gating.maxConsecutive < 0)
            return QStringLiteral("gating.max_consecutive must be 0 or more, got %1")
                .arg(s.gating.maxConsecutive);
    }
    return std::nullopt;
}

std::optional<QString> validate(const DivergenceCriteria &c)
{
    if (auto message = checkPositive("bounds.max_speed_mps", c.maxSpeedMps))
        return message;
    if (auto message = checkPositive("bounds.max_turn_rate_radps", c.maxTurnRateRadps))
        return message;
    if (c.nisWindow < 1 || c.nisWindow > kMaxNisWindow)
        return QStringLiteral("divergence.nis_window must be an integer from 1 to %1, got %2")
            .arg(kMaxNisWindow)
            .arg(c.nisWindow);
    if (!(c.nisProbability > 0.0 && c.nisProbability < 1.0))
        return QStringLiteral("divergence.nis_probability must lie strictly between 0 and 1, got %1")
            .arg(QString::number(c.nisProbability));
    if (!(c.falseAlarm > 0.0 && c.falseAlarm <= 0.5))
        return QStringLiteral("divergence.false_alarm must be above 0 and at most 0.5, got %1")
            .arg(QString::number(c.falseAlarm));
    return std::nullopt;
}

} // namespace skytrace
