#include "tracking/immfilter.h"

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"
#include "tracking/ekf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

namespace skytrace {

namespace {

using namespace tracking;

// One mode: its EKF and its estimate in the common layout (padded).
template<typename Model>
struct Mode
{
    Ekf<Model> ekf;
    CommonState x = CommonState::Zero();
    CommonCovariance P = CommonCovariance::Zero();
    double logLikelihood = 0.0;

    // Pads with 0 and the prior variances for the components this model does not have.
    void exportEstimate(const CommonState &padVariance) noexcept
    {
        x.setZero();
        P = padVariance.asDiagonal();
        for (int i = 0; i < Model::N; ++i) {
            const int ci = Model::kCommonIndex[i];
            P(ci, ci) = 0.0;
        }
        for (int i = 0; i < Model::N; ++i) {
            const int ci = Model::kCommonIndex[i];
            x(ci) = ekf.state()(i);
            for (int j = 0; j < Model::N; ++j)
                P(ci, Model::kCommonIndex[j]) = ekf.covariance()(i, j);
        }
    }

    void importEstimate(const CommonState &mx, const CommonCovariance &mP) noexcept
    {
        typename Model::State s;
        typename Model::Matrix S;
        for (int i = 0; i < Model::N; ++i) {
            s(i) = mx(Model::kCommonIndex[i]);
            for (int j = 0; j < Model::N; ++j)
                S(i, j) = mP(Model::kCommonIndex[i], Model::kCommonIndex[j]);
        }
        ekf.setEstimate(s, S);
    }

    // Predict and update; keeps log N(ν; 0, S) for the mode probabilities.
    void step(double T, const Eigen::Vector2d &z) noexcept
    {
        ekf.predict(T);
        const auto in = ekf.innovation(z);
        logLikelihood = -0.5 * in.nis - std::log(2.0 * std::numbers::pi) - 0.5 * std::log(in.S.determinant());
        ekf.update(in);
    }
};

using Modes = std::tuple<Mode<CvModel>, Mode<CaModel>, Mode<CtModel>>;

template<typename F>
void forEachMode(Modes &modes, F &&f)
{
    std::apply([&](auto &...m) { (f(m), ...); }, modes);
}

// Σ w_i (P_i + (x_i − x̄)(x_i − x̄)ᵀ), x̄ = Σ w_i x_i: the moment-matched Gaussian of a mixture.
void combine(const std::array<const CommonState *, kImmModes> &x,
    const std::array<const CommonCovariance *, kImmModes> &P, const std::array<double, kImmModes> &w,
    CommonState &mean, CommonCovariance &cov) noexcept
{
    mean.setZero();
    for (int i = 0; i < kImmModes; ++i)
        mean += w[i] * *x[i];
    cov.setZero();
    for (int i = 0; i < kImmModes; ++i) {
        const CommonState d = *x[i] - mean;
        cov += w[i] * (*P[i] + d * d.transpose());
    }
}

} // namespace

std::optional<QString> validate(const ImmSettings &s)
{
    for (MotionModel m : { MotionModel::CV, MotionModel::CA, MotionModel::CT }) {
        FilterSettings single;
        single.model = m;
        single.noise = s.noise;
        single.q = s.q[int(m)];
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

    Modes modes { Mode<CvModel> { Ekf<CvModel>(s.q[0], s.noise, s.r, s.init) },
        Mode<CaModel> { Ekf<CaModel>(s.q[1], s.noise, s.r, s.init) },
        Mode<CtModel> { Ekf<CtModel>(s.q[2], s.noise, s.r, s.init) } };
    // Markov matrix, row = from, column = to.
    std::array<std::array<double, kImmModes>, kImmModes> p;
    for (int i = 0; i < kImmModes; ++i)
        for (int j = 0; j < kImmModes; ++j)
            p[i][j] = i == j ? s.pStay : (1.0 - s.pStay) / (kImmModes - 1);

    std::array<double, kImmModes> mu;
    mu.fill(1.0 / kImmModes);
    std::array<const CommonState *, kImmModes> xs;
    std::array<const CommonCovariance *, kImmModes> Ps;
    {
        int i = 0;
        forEachMode(modes, [&](auto &m) {
            xs[i] = &m.x;
            Ps[i] = &m.P;
            ++i;
        });
    }

    for (std::size_t k = 0; k < in.size(); ++k) {
        if (k == 0) {
            forEachMode(modes, [&](auto &m) {
                m.ekf.initialize(in[0].z);
                m.exportEstimate(padVariance);
            });
        } else {
            // Mixing: c_j = Σ_i p_ij μ_i, μ_i|j = p_ij μ_i / c_j, each mode starts from the mixture.
            std::array<double, kImmModes> c {};
            for (int j = 0; j < kImmModes; ++j)
                for (int i = 0; i < kImmModes; ++i)
                    c[j] += p[i][j] * mu[i];
            std::array<CommonState, kImmModes> mixedX;
            std::array<CommonCovariance, kImmModes> mixedP;
            for (int j = 0; j < kImmModes; ++j) {
                std::array<double, kImmModes> w;
                for (int i = 0; i < kImmModes; ++i)
                    w[i] = p[i][j] * mu[i] / c[j];
                combine(xs, Ps, w, mixedX[j], mixedP[j]);
            }
            const double T = in[k].t - in[k - 1].t;
            int j = 0;
            double maxLog = -std::numeric_limits<double>::infinity();
            forEachMode(modes, [&](auto &m) {
                m.importEstimate(mixedX[j], mixedP[j]);
                m.step(T, in[k].z);
                m.exportEstimate(padVariance);
                maxLog = std::max(maxLog, m.logLikelihood);
                ++j;
            });
            // μ_j ∝ Λ_j c_j, in log space: a glitch makes every Λ underflow to 0 otherwise.
            double sum = 0.0;
            j = 0;
            forEachMode(modes, [&](auto &m) {
                mu[j] = c[j] * std::exp(m.logLikelihood - maxLog);
                sum += mu[j];
                ++j;
            });
            for (double &v : mu)
                v /= sum;
        }
        ImmPoint &o = out[k];
        combine(xs, Ps, mu, o.state, o.covariance);
        o.modeProbability = mu;
    }
}

} // namespace skytrace
