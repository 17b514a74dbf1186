#include "tracking/immfilter.h"

#include "tracking/immmode.h"
#include "tracking/modelregistry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace skytrace {

namespace {

// At most every model is a mode; arrays are sized for that and the first `n` entries used.
constexpr int kMaxModes = kMotionModelCount;
template<typename T>
using PerMode = std::array<T, kMaxModes>;

// Σ w_i (P_i + (x_i − x̄)(x_i − x̄)ᵀ), x̄ = Σ w_i x_i over the first n modes: the moment-matched
// Gaussian of a mixture.
void combine(int n, const PerMode<CommonState> &x, const PerMode<CommonCovariance> &P,
    const PerMode<double> &w, CommonState &mean, CommonCovariance &cov) noexcept
{
    mean.setZero();
    for (int i = 0; i < n; ++i)
        mean += w[i] * x[i];
    cov.setZero();
    for (int i = 0; i < n; ++i) {
        const CommonState d = x[i] - mean;
        cov += w[i] * (P[i] + d * d.transpose());
    }
}

// The registry's models that are modes of the IMM, in MotionModel order.
std::vector<MotionModel> immModels()
{
    std::vector<MotionModel> out;
    for (const ModelInfo &m : motionModels())
        if (m.inImm)
            out.push_back(m.id);
    return out;
}

} // namespace

std::array<ProcessNoise, kMotionModelCount> defaultImmProcessNoise()
{
    std::array<ProcessNoise, kMotionModelCount> q;
    for (const ModelInfo &m : motionModels())
        q[std::size_t(m.id)] = m.immQ;
    return q;
}

std::optional<QString> validate(const ImmSettings &s)
{
    for (MotionModel m : immModels()) {
        FilterSettings single;
        single.model = m;
        single.noise = s.noise;
        single.q = s.q[std::size_t(m)];
        single.r = s.r;
        single.init = s.init;
        if (auto problem = validate(single))
            return QStringLiteral("imm (%1): %2").arg(motionModelName(m), *problem);
    }
    // The IMM pads with σ_a and σ_ω whatever the mode, so both must be usable.
    for (auto [key, value] : { std::pair { "init.sigma_a", s.init.sigmaA },
             std::pair { "init.sigma_omega", s.init.sigmaOmega } }) {
        if (!(std::isfinite(value) && value > 0.0))
            return QStringLiteral("imm: %1 must be a positive finite number, got %2")
                .arg(QLatin1StringView(key), QString::number(value));
    }
    if (!(s.pStay > 0.0 && s.pStay < 1.0))
        return QStringLiteral("imm: p_stay must lie strictly between 0 and 1, got %1")
            .arg(QString::number(s.pStay));
    return std::nullopt;
}

void runImm(std::span<const Measurement> in, const ImmSettings &s, std::vector<ImmPoint> &out) noexcept
{
    out.resize(in.size());
    if (in.empty())
        return;

    CommonState padVariance = CommonState::Zero();
    padVariance(kAx) = padVariance(kAy) = s.init.sigmaA * s.init.sigmaA;
    padVariance(kOmega) = s.init.sigmaOmega * s.init.sigmaOmega;

    // The modes: the registry's inImm models, a fixed list; three small allocations per run.
    static const std::vector<MotionModel> models = immModels();
    const int n = int(models.size());
    PerMode<std::unique_ptr<ImmMode>> modes;
    for (int i = 0; i < n; ++i) {
        const MotionModel m = models[std::size_t(i)];
        modes[std::size_t(i)] = modelInfo(m).makeImmMode(s.q[std::size_t(m)], s.noise, s.r, s.init);
    }
    // Markov matrix, row = from, column = to.
    PerMode<PerMode<double>> p {};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            p[i][j] = i == j ? s.pStay : (1.0 - s.pStay) / (n - 1);

    PerMode<double> mu {};
    for (int i = 0; i < n; ++i)
        mu[i] = 1.0 / n;
    PerMode<CommonState> xs;
    PerMode<CommonCovariance> Ps;
    PerMode<double> logLikelihood {};

    for (std::size_t k = 0; k < in.size(); ++k) {
        if (k == 0) {
            for (int i = 0; i < n; ++i) {
                modes[i]->initialize(in[0].z);
                modes[i]->exportEstimate(padVariance, xs[i], Ps[i]);
            }
        } else {
            // Mixing: c_j = Σ_i p_ij μ_i, μ_i|j = p_ij μ_i / c_j, each mode starts from the mixture.
            PerMode<double> c {};
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    c[j] += p[i][j] * mu[i];
            PerMode<CommonState> mixedX;
            PerMode<CommonCovariance> mixedP;
            for (int j = 0; j < n; ++j) {
                PerMode<double> w {};
                for (int i = 0; i < n; ++i)
                    w[i] = p[i][j] * mu[i] / c[j];
                combine(n, xs, Ps, w, mixedX[j], mixedP[j]);
            }
            const double T = in[k].t - in[k - 1].t;
            double maxLog = -std::numeric_limits<double>::infinity();
            for (int j = 0; j < n; ++j) {
                modes[j]->importEstimate(mixedX[j], mixedP[j]);
                logLikelihood[j] = modes[j]->step(T, in[k].z);
                modes[j]->exportEstimate(padVariance, xs[j], Ps[j]);
                maxLog = std::max(maxLog, logLikelihood[j]);
            }
            // μ_j ∝ Λ_j c_j, in log space: a glitch makes every Λ underflow to 0 otherwise.
            double sum = 0.0;
            for (int j = 0; j < n; ++j) {
                mu[j] = c[j] * std::exp(logLikelihood[j] - maxLog);
                sum += mu[j];
            }
            for (int j = 0; j < n; ++j)
                mu[j] /= sum;
        }
        ImmPoint &o = out[k];
        combine(n, xs, Ps, mu, o.state, o.covariance);
        o.modeProbability.fill(0.0);
        for (int i = 0; i < n; ++i)
            o.modeProbability[std::size_t(models[std::size_t(i)])] = mu[i];
    }
}

} // namespace skytrace
