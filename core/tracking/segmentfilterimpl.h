#pragma once

// The per-segment filter run for one motion model type (runSegmentFilter's implementation, see
// segmentfilter.h): instantiated once per model by the registry (modelregistry.cpp), nowhere else.

#include "tracking/chisquare.h"
#include "tracking/commonstate.h"
#include "tracking/ekf.h"
#include "tracking/rtssmoother.h"
#include "tracking/segmentfilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace skytrace::tracking {

// The measurements a gated run has refused since its last accepted one (the newest kMaxRejected).
// When the track is given up, the filter restarts at their component-wise median together with the
// current point: restarting at the current point alone restarts on a glitch whenever that point is
// one (demo: the gated run's max error 222.6 m against the ungated run's 195.3 m).
class RejectedPoints
{
public:
    static constexpr int kMaxRejected = 15;
    void clear() noexcept { m_count = 0; }
    void push(const Eigen::Vector2d &z) noexcept
    {
        m_points[std::size_t(m_next)] = z;
        m_next = (m_next + 1) % kMaxRejected;
        m_count = std::min(m_count + 1, kMaxRejected);
    }
    // Median of the refused points and `current` (the mean of the two middle values for an even count).
    Eigen::Vector2d medianWith(const Eigen::Vector2d &current) const noexcept
    {
        std::array<double, kMaxRejected + 1> xs {}, ys {};
        int n = 0;
        for (int i = 0; i < m_count; ++i, ++n) {
            xs[std::size_t(n)] = m_points[std::size_t(i)].x();
            ys[std::size_t(n)] = m_points[std::size_t(i)].y();
        }
        xs[std::size_t(n)] = current.x();
        ys[std::size_t(n)] = current.y();
        ++n;
        return { median(xs.data(), n), median(ys.data(), n) };
    }

private:
    static double median(double *v, int n) noexcept
    {
        std::sort(v, v + n);
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
    std::array<Eigen::Vector2d, kMaxRejected> m_points {};
    int m_count = 0;
    int m_next = 0;
};

// Windowed covariance matching (AdaptiveR): the last `window` accepted updates' ν² and H P⁻ Hᵀ per
// axis, summed as they come and go; fixed storage, no allocation.
class InnovationWindow
{
public:
    explicit InnovationWindow(const AdaptiveR &options) noexcept
        : m_window(std::clamp(options.window, 1, kMaxAdaptiveWindow))
        , m_floor(options.floorM * options.floorM)
    { }
    void clear() noexcept
    {
        m_count = 0;
        m_next = 0;
        m_sum.setZero();
    }
    // ν of an accepted update and the prior position covariance it was measured against.
    void push(const Eigen::Vector2d &nu, const Eigen::Matrix2d &priorPosition) noexcept
    {
        const Eigen::Vector2d sample = nu.cwiseProduct(nu) - priorPosition.diagonal();
        if (m_count == m_window)
            m_sum -= m_samples[std::size_t(m_next)];
        else
            ++m_count;
        m_samples[std::size_t(m_next)] = sample;
        m_sum += sample;
        m_next = (m_next + 1) % m_window;
    }
    // R̂ once half the window is filled; nullopt before.
    std::optional<MeasurementNoise> estimate() const noexcept
    {
        if (2 * m_count < m_window)
            return std::nullopt;
        const Eigen::Vector2d mean = m_sum / double(m_count);
        return MeasurementNoise { std::max(m_floor, mean.x()), std::max(m_floor, mean.y()) };
    }

private:
    int m_window;
    double m_floor;
    int m_count = 0;
    int m_next = 0;
    Eigen::Vector2d m_sum = Eigen::Vector2d::Zero();
    std::array<Eigen::Vector2d, kMaxAdaptiveWindow> m_samples {};
};

// Scatters a model-sized estimate into the common layout; absent components stay 0.
template<typename Model>
void writeEstimate(const typename Model::State &s, const typename Model::Matrix &P, FilterPoint &out) noexcept
{
    out.state.setZero();
    out.covariance.setZero();
    for (int i = 0; i < Model::N; ++i) {
        const int ci = Model::kCommonIndex[i];
        out.state(ci) = s(i);
        for (int j = 0; j < Model::N; ++j)
            out.covariance(ci, Model::kCommonIndex[j]) = P(i, j);
    }
}

// The model's state index of ω, −1 if it has none.
template<typename Model>
inline constexpr int kOmegaIndex = [] {
    for (int i = 0; i < Model::N; ++i)
        if (Model::kCommonIndex[std::size_t(i)] == kOmega)
            return i;
    return -1;
}();

// A point after the run stopped on a non-finite estimate: no estimate (NaN state and covariance).
inline void markNonFinite(FilterPoint &out, const MeasurementNoise &r) noexcept
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    out.state.setConstant(nan);
    out.covariance.setConstant(nan);
    out.nis = nan;
    out.gated = false;
    out.reinitialized = false;
    out.restart = RestartCause::None;
    out.r = r;
}

// Whether the estimate is made of numbers: a NaN or an infinity in the state or the covariance
// never leaves it again (every later step multiplies it in).
template<typename Model>
bool finiteEstimate(const Ekf<Model> &ekf) noexcept
{
    return ekf.state().allFinite() && ekf.covariance().allFinite();
}

// runSegmentFilter for one model (the registry's ModelInfo::run).
template<typename Model>
void runModel(std::span<const Measurement> in, const FilterSettings &settings,
    std::vector<FilterPoint> &filtered, std::vector<FilterPoint> *smoothed) noexcept
{
    using State = typename Model::State;
    using Matrix = typename Model::Matrix;

    // One smoother per thread and model: its buffers outlive the call so that repeated runs (live
    // editing reruns every segment) do not allocate.
    thread_local RtsSmoother<Model::N> smoother;
    const bool smooth = smoothed != nullptr && settings.smoother;
    if (smooth)
        smoother.reset(in.size());

    const GatingOptions &gating = settings.gating;
    const double gate
        = gating.enabled ? chiSquareQuantile(2, gating.probability) : std::numeric_limits<double>::infinity();

    Ekf<Model> ekf(settings.q, settings.noise, settings.r, settings.init);
    filtered.resize(in.size());
    int consecutiveGated = 0;
    bool unconfirmed = true; // (re)initialised and no update accepted since
    RejectedPoints rejected;
    // Physical bounds of a gated run's prediction (GatingOptions).
    // RestartCause::None inside them (and for ungated runs), else which bound the state left.
    const auto outOfBounds = [&](const State &s) noexcept {
        if (!gating.enabled)
            return RestartCause::None;
        if (!(s.template segment<2>(2).norm() <= gating.maxSpeedMps))
            return RestartCause::Speed;
        if constexpr (kOmegaIndex<Model> >= 0)
            if (!(std::abs(s(kOmegaIndex<Model>)) <= gating.maxTurnRateRadps))
                return RestartCause::TurnRate;
        return RestartCause::None;
    };
    State prior = State::Zero();
    Matrix priorCov = Matrix::Identity();
    InnovationWindow window(settings.adaptiveR);
    MeasurementNoise r = settings.r;
    std::size_t stoppedAt = in.size(); // the first point whose estimate was not finite
    for (std::size_t k = 0; k < in.size(); ++k) {
        FilterPoint &out = filtered[k];
        out.r = r;
        out.nis = std::numeric_limits<double>::quiet_NaN();
        out.gated = false;
        out.reinitialized = false;
        out.restart = RestartCause::None;
        bool restart = false;
        if (k == 0) {
            ekf.initialize(in[k].z);
            restart = true;
        } else {
            ekf.predict(in[k].t - in[k - 1].t);
            if (!finiteEstimate(ekf)) { // checked before a restart could hide it
                stoppedAt = k;
                break;
            }
            if (smooth) {
                prior = ekf.state();
                priorCov = ekf.covariance();
            }
            const auto innovation = ekf.innovation(in[k].z);
            out.nis = innovation.nis;
            const auto restartAt = [&](const Eigen::Vector2d &z, RestartCause cause) noexcept {
                ekf.initialize(z);
                out.reinitialized = true;
                out.restart = cause;
                consecutiveGated = 0;
                rejected.clear();
                restart = true;
            };
            if (const RestartCause bound = outOfBounds(ekf.state());
                bound != RestartCause::None || (innovation.nis > gate && unconfirmed)) {
                // Lost (the prediction is not physical) or started on a point the next one refutes.
                restartAt(rejected.medianWith(in[k].z),
                    bound != RestartCause::None ? bound : RestartCause::Unconfirmed);
            } else if (innovation.nis > gate) {
                // Two refused points in a row that agree with each other (no farther apart than the
                // track's speed and 3σ of the noise allow) are the target elsewhere, not two glitches:
                // the track is lost, as after maxConsecutive refusals.
                const bool agree = consecutiveGated > 0
                    && (in[k].z - in[k - 1].z).norm()
                        <= ekf.state().template segment<2>(2).norm() * (in[k].t - in[k - 1].t)
                            + 3.0 * std::sqrt(r.rx + r.ry);
                if (consecutiveGated >= gating.maxConsecutive || agree) {
                    // Start over, at a position a single glitch cannot move far.
                    restartAt(rejected.medianWith(in[k].z), RestartCause::Refused);
                } else {
                    ++consecutiveGated;
                    rejected.push(in[k].z);
                    out.gated = true;
                }
            } else {
                consecutiveGated = 0;
                unconfirmed = false;
                rejected.clear();
                if (settings.adaptiveR.enabled) // H P⁻ Hᵀ = S − R
                    window.push(innovation.nu, innovation.S - ekf.measurementNoise());
                ekf.update(innovation);
                if (!finiteEstimate(ekf)) {
                    stoppedAt = k;
                    break;
                }
                if (settings.adaptiveR.enabled)
                    if (const auto estimate = window.estimate()) {
                        r = *estimate; // for the next update
                        ekf.setMeasurementNoise(r);
                    }
                // The update itself left the physical bounds.
                if (const RestartCause bound = outOfBounds(ekf.state()); bound != RestartCause::None)
                    restartAt(in[k].z, bound);
            }
        }
        if (restart)
            unconfirmed = true;
        writeEstimate<Model>(ekf.state(), ekf.covariance(), out);
        if (smooth)
            smoother.push(prior, priorCov, ekf.transition(), ekf.state(), ekf.covariance(), restart);
    }
    // Stopped: that point and every later one have no estimate (NaN), not the NaN of a filter run on.
    for (std::size_t k = stoppedAt; k < in.size(); ++k)
        markNonFinite(filtered[k], r);

    if (!smoothed)
        return;
    if (!smooth) {
        smoothed->clear();
        return;
    }
    smoother.smooth(); // over the points before the stop: a NaN would reach every point backwards
    smoothed->resize(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        FilterPoint &out = (*smoothed)[k];
        if (k < smoother.size())
            writeEstimate<Model>(smoother.state(k), smoother.covariance(k), out);
        else
            markNonFinite(out, r);
        out.nis = filtered[k].nis;
        out.gated = filtered[k].gated;
        out.reinitialized = filtered[k].reinitialized;
        out.restart = filtered[k].restart;
    }
}

} // namespace skytrace::tracking
