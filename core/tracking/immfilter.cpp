#include "tracking/immfilter.h"

#include "tracking/chisquare.h"
#include "tracking/immmode.h"
#include "tracking/modelregistry.h"
#include "tracking/segmentfilterimpl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

namespace skytrace {

namespace {

// At most every model is a mode (Nested), or CV, two turns per rate and CA (FixedTurns); arrays are
// sized for that and the first `n` entries used.
constexpr int kMaxModes = std::max(kMotionModelCount, 2 + 2 * kMaxImmTurnRates + 2 * kMaxImmSpeedChanges);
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

// Modes less probable than this (predicted) do not count for the gate.
constexpr double kMinGatingWeight = 1e-3;

// Robust innovation-adaptive R for the IMM: per axis, the R̂ for which the median over the last
// `window` innovations of ν²/(H P⁻ Hᵀ + R̂) is χ²₁(0.5), refused innovations included (bisection in
// log R̂: the median is monotone in it). The median is not moved by glitches (up to half the window),
// and counting the refused points keeps the gate from censoring the large innovations that would
// raise R: covariance matching on the accepted ones alone shrinks R until the gate refuses good
// points (on the demo 73 of 240 refused), and mean(ν²) − mean(H P⁻ Hᵀ) with glitches in the window
// runs negative and to the floor.
class RobustRWindow
{
public:
    explicit RobustRWindow(const AdaptiveR &options) noexcept
        : m_window(std::clamp(options.window, 4, kMaxAdaptiveWindow))
        , m_floor(options.floorM * options.floorM)
    { }
    void push(const Eigen::Vector2d &nu, const Eigen::Matrix2d &priorPosition) noexcept
    {
        m_nu2[std::size_t(m_next)] = nu.cwiseProduct(nu);
        m_prior[std::size_t(m_next)] = priorPosition.diagonal();
        m_next = (m_next + 1) % m_window;
        m_count = std::min(m_count + 1, m_window);
    }
    std::optional<MeasurementNoise> estimate() const noexcept
    {
        if (2 * m_count < m_window)
            return std::nullopt;
        constexpr double kMedianChiSquare1 = 0.454936423119573; // χ²₁(0.5)
        std::array<double, kMaxAdaptiveWindow> v {};
        double r[2];
        for (int axis = 0; axis < 2; ++axis) {
            const auto medianRatio = [&](double R) {
                for (int i = 0; i < m_count; ++i)
                    v[std::size_t(i)]
                        = m_nu2[std::size_t(i)](axis) / (std::max(m_prior[std::size_t(i)](axis), 0.0) + R);
                std::nth_element(v.begin(), v.begin() + m_count / 2, v.begin() + m_count);
                return v[std::size_t(m_count / 2)];
            };
            double lo = std::log(m_floor), hi = std::log(kMaxMeasurementNoise);
            if (medianRatio(m_floor) <= kMedianChiSquare1) {
                r[axis] = m_floor;
                continue;
            }
            for (int it = 0; it < 60 && hi - lo > 1e-6; ++it) {
                const double mid = 0.5 * (lo + hi);
                (medianRatio(std::exp(mid)) > kMedianChiSquare1 ? lo : hi) = mid;
            }
            r[axis] = std::exp(0.5 * (lo + hi));
        }
        return MeasurementNoise { r[0], r[1] };
    }

private:
    int m_window;
    double m_floor;
    int m_count = 0;
    int m_next = 0;
    std::array<Eigen::Vector2d, kMaxAdaptiveWindow> m_nu2 {}, m_prior {};
};

} // namespace

std::array<ProcessNoise, kMotionModelCount> defaultImmProcessNoise(ImmModeSet modeSet)
{
    std::array<ProcessNoise, kMotionModelCount> q;
    for (const ModelInfo &m : motionModels())
        q[std::size_t(m.id)] = m.immQ;
    if (modeSet == ImmModeSet::FixedTurns) {
        // Without CT's ω to absorb the end of a speed change, CA must be looser to let CV take over
        // soon after it (docs/imm.md: 30 against 10 brings the delay into CV from 6.2 to 4.6 s).
        ProcessNoise &ca = q[std::size_t(MotionModel::CA)];
        ca.qx = ca.qy = 30.0;
    }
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
    if (s.modeSet == ImmModeSet::FixedTurns) {
        if (s.turnRates.empty() || int(s.turnRates.size()) > kMaxImmTurnRates)
            return QStringLiteral("imm: turn_rates must have 1 to %1 values, got %2")
                .arg(kMaxImmTurnRates)
                .arg(s.turnRates.size());
        for (double w : s.turnRates)
            if (!(std::isfinite(w) && w > 0.0))
                return QStringLiteral("imm: turn_rates must be positive finite numbers (rad/s), got %1")
                    .arg(QString::number(w));
        if (int(s.speedChanges.size()) > kMaxImmSpeedChanges)
            return QStringLiteral("imm: speed_changes must have at most %1 values, got %2")
                .arg(kMaxImmSpeedChanges)
                .arg(s.speedChanges.size());
        for (double a : s.speedChanges)
            if (!(std::isfinite(a) && a > 0.0))
                return QStringLiteral("imm: speed_changes must be positive finite numbers (m/s²), got %1")
                    .arg(QString::number(a));
        if (s.speedChanges.empty() && !s.caMode)
            return QStringLiteral("imm: without CA a speed change needs speed_changes");
        FilterSettings turn;
        turn.model = MotionModel::CV;
        turn.noise = s.noise;
        turn.q = s.q[std::size_t(MotionModel::CT)];
        turn.r = s.r;
        turn.init = s.init;
        if (auto problem = validate(turn))
            return QStringLiteral("imm (CT at fixed rates): %1").arg(*problem);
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

    // The modes and the model each reports as: a fixed list of small allocations per run.
    PerMode<std::unique_ptr<ImmMode>> modes;
    PerMode<MotionModel> reportedAs {};
    int n = 0;
    const auto add = [&](MotionModel m, std::unique_ptr<ImmMode> mode) {
        reportedAs[std::size_t(n)] = m;
        modes[std::size_t(n++)] = std::move(mode);
    };
    const auto registryMode
        = [&](MotionModel m) { return modelInfo(m).makeImmMode(s.q[std::size_t(m)], s.noise, s.r, s.init); };
    if (s.modeSet == ImmModeSet::Nested) {
        static const std::vector<MotionModel> models = immModels();
        for (MotionModel m : models)
            add(m, registryMode(m));
    } else {
        add(MotionModel::CV, registryMode(MotionModel::CV));
        for (double w : s.turnRates)
            for (double sign : { 1.0, -1.0 })
                add(MotionModel::CT,
                    std::make_unique<FixedTurnMode>(
                        sign * w, s.q[std::size_t(MotionModel::CT)], s.noise, s.r, s.init));
        for (double a : s.speedChanges)
            for (double sign : { 1.0, -1.0 })
                add(MotionModel::CA,
                    std::make_unique<FixedSpeedChangeMode>(
                        sign * a, s.q[std::size_t(MotionModel::CT)], s.noise, s.r, s.init));
        if (s.caMode)
            add(MotionModel::CA, registryMode(MotionModel::CA));
    }
    // Markov matrix over a step of T s, row = from, column = to: the per-second chain to the power T.
    PerMode<PerMode<double>> p {};
    const auto markov = [&](double T) {
        const double stay = T > 0.0 ? std::pow(s.pStay, T) : 1.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                p[i][j] = i == j ? stay : (1.0 - stay) / (n - 1);
    };

    PerMode<double> mu {};
    for (int i = 0; i < n; ++i)
        mu[i] = 1.0 / n;
    PerMode<CommonState> xs;
    PerMode<CommonCovariance> Ps;
    PerMode<double> logLikelihood {};
    PerMode<Eigen::Vector2d> nu;
    PerMode<Eigen::Matrix2d> S;

    const double gate = s.gating.enabled ? chiSquareQuantile(2, s.gating.probability)
                                         : std::numeric_limits<double>::infinity();
    tracking::RejectedPoints rejected;
    RobustRWindow window(s.adaptiveR);
    MeasurementNoise r = s.r;
    int consecutiveGated = 0;
    bool unconfirmed = true;
    const auto start = [&](const Eigen::Vector2d &z) {
        for (int i = 0; i < n; ++i) {
            mu[i] = 1.0 / n;
            modes[i]->initialize(z);
            modes[i]->exportEstimate(padVariance, xs[i], Ps[i]);
        }
        consecutiveGated = 0;
        rejected.clear();
        unconfirmed = true;
    };

    for (std::size_t k = 0; k < in.size(); ++k) {
        ImmPoint &o = out[k];
        o.nis = std::numeric_limits<double>::quiet_NaN();
        o.gated = o.reinitialized = false;
        if (k == 0) {
            start(in[0].z);
        } else {
            const double T = in[k].t - in[k - 1].t;
            markov(T);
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
                    // c_j = 0 only for T = 0 (no switching) and μ_j = 0: any mixture will do.
                    w[i] = c[j] > 0.0 ? p[i][j] * mu[i] / c[j] : mu[i];
                combine(n, xs, Ps, w, mixedX[j], mixedP[j]);
            }
            double maxLog = -std::numeric_limits<double>::infinity();
            for (int j = 0; j < n; ++j) {
                modes[j]->importEstimate(mixedX[j], mixedP[j]);
                modes[j]->predict(T);
                logLikelihood[j] = modes[j]->innovate(in[k].z, nu[j], S[j]);
                maxLog = std::max(maxLog, logLikelihood[j]);
            }
            bool refuse = false;
            Eigen::Vector2d mixNu = Eigen::Vector2d::Zero();
            Eigen::Matrix2d mixS = Eigen::Matrix2d::Zero();
            if (s.gating.enabled || s.adaptiveR.enabled) {
                // The mixture's predicted measurement: ẑ = Σ c_j ẑ_j, S = Σ c_j (S_j + (ẑ_j − ẑ)(ẑ_j − ẑ)ᵀ),
                // with ẑ_j = z − ν_j.
                for (int j = 0; j < n; ++j)
                    mixNu += c[j] * nu[j];
                for (int j = 0; j < n; ++j) {
                    const Eigen::Vector2d d = nu[j] - mixNu;
                    mixS += c[j] * (S[j] + d * d.transpose());
                }
                o.nis = mixNu.dot(mixS.ldlt().solve(mixNu));
                refuse = o.nis > gate;
                // A refused point that agrees with the one refused just before it (no farther apart
                // than the track's speed and 3σ of the noise allow) is the target manoeuvring, not a
                // second glitch: it is used.
                if (refuse && consecutiveGated > 0) {
                    Eigen::Vector2d v = Eigen::Vector2d::Zero();
                    for (int j = 0; j < n; ++j)
                        v += c[j] * mixedX[j].segment<2>(kVx);
                    if ((in[k].z - in[k - 1].z).norm() <= v.norm() * T + 3.0 * std::sqrt(r.rx + r.ry))
                        refuse = false;
                }
            }
            if (refuse && (unconfirmed || consecutiveGated >= s.gating.maxConsecutive)) {
                // Started on a point the next one refutes, or refused too often: start over at a
                // position a single glitch cannot move far.
                start(rejected.medianWith(in[k].z));
                o.reinitialized = true;
            } else if (refuse) {
                // Every mode keeps its prediction; μ its predicted value c.
                ++consecutiveGated;
                rejected.push(in[k].z);
                o.gated = true;
                for (int j = 0; j < n; ++j) {
                    mu[j] = c[j];
                    modes[j]->exportEstimate(padVariance, xs[j], Ps[j]);
                }
            } else {
                for (int j = 0; j < n; ++j) {
                    modes[j]->update();
                    modes[j]->exportEstimate(padVariance, xs[j], Ps[j]);
                }
                // μ_j ∝ Λ_j c_j, in log space: a glitch makes every Λ underflow to 0 otherwise.
                double sum = 0.0;
                for (int j = 0; j < n; ++j) {
                    mu[j] = c[j] * std::exp(logLikelihood[j] - maxLog);
                    sum += mu[j];
                }
                for (int j = 0; j < n; ++j)
                    mu[j] /= sum;
                consecutiveGated = 0;
                unconfirmed = false;
                rejected.clear();
            }
            if (s.adaptiveR.enabled && !o.reinitialized) {
                Eigen::Matrix2d R;
                R << r.rx, 0.0, 0.0, r.ry;
                window.push(mixNu, mixS - R); // H P⁻ Hᵀ of the mixture = S − R
                if (const auto estimate = window.estimate()) {
                    r = *estimate; // for the next step
                    for (int j = 0; j < n; ++j)
                        modes[j]->setMeasurementNoise(r);
                }
            }
        }
        combine(n, xs, Ps, mu, o.state, o.covariance);
        o.modeProbability.fill(0.0);
        for (int i = 0; i < n; ++i)
            o.modeProbability[std::size_t(reportedAs[std::size_t(i)])] += mu[i];
    }
}

} // namespace skytrace
