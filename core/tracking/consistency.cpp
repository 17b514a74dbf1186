#include "tracking/consistency.h"

#include "tracking/chisquare.h"
#include "tracking/modelregistry.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace skytrace {

namespace {

template<int N>
double normalizedSquare(
    const Eigen::Matrix<double, N, 1> &error, const Eigen::Matrix<double, N, N> &covariance) noexcept
{
    const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(covariance);
    if (llt.info() != Eigen::Success)
        return std::numeric_limits<double>::quiet_NaN();
    // eᵀP⁻¹e = |L⁻¹e|² with P = LLᵀ.
    return llt.matrixL().solve(error).squaredNorm();
}

} // namespace

int stateDimension(MotionModel model) noexcept { return modelInfo(model).stateSize(); }

double positionNees(const Eigen::Vector2d &truthPosition, const FilterPoint &estimate) noexcept
{
    const Eigen::Vector2d e = truthPosition - estimate.position();
    const Eigen::Matrix2d P = estimate.positionCovariance();
    return normalizedSquare<2>(e, P);
}

double stateNees(const CommonState &truth, const FilterPoint &estimate, MotionModel model) noexcept
{
    // The model's components of the error and the covariance; at most the whole common state, on the
    // stack (MaxRows: no heap allocation).
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kCommonStateSize, 1>;
    using Matrix
        = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kCommonStateSize, kCommonStateSize>;
    const std::span<const int> index = modelInfo(model).commonIndex;
    const int n = int(index.size());
    Vector e(n);
    Matrix P(n, n);
    for (int i = 0; i < n; ++i) {
        const int ci = index[std::size_t(i)];
        e(i) = truth(ci) - estimate.state(ci);
        for (int j = 0; j < n; ++j)
            P(i, j) = estimate.covariance(ci, index[std::size_t(j)]);
    }
    const Eigen::LLT<Matrix> llt(P);
    if (llt.info() != Eigen::Success)
        return std::numeric_limits<double>::quiet_NaN();
    return llt.matrixL().solve(e).squaredNorm();
}

QString divergenceReasonKey(DivergenceReason reason)
{
    switch (reason) {
    case DivergenceReason::None:
        return {};
    case DivergenceReason::Nis:
        return QStringLiteral("nis");
    case DivergenceReason::Speed:
        return QStringLiteral("speed");
    case DivergenceReason::TurnRate:
        return QStringLiteral("turn_rate");
    case DivergenceReason::NonFinite:
        return QStringLiteral("non_finite");
    }
    return {};
}

QString RunConsistency::description() const
{
    // Plain ASCII: it goes into LaTeX tables as it is (after escaping).
    switch (reason) {
    case DivergenceReason::None:
        return {};
    case DivergenceReason::Nis:
        return QStringLiteral("windowed mean NIS %1 > %2 (chi-square bound) at k = %3")
            .arg(value, 0, 'f', 1)
            .arg(bound, 0, 'f', 2)
            .arg(firstK);
    case DivergenceReason::Speed:
        return QStringLiteral("speed %1 m/s > %2 m/s at k = %3").arg(value, 0, 'f', 1).arg(bound).arg(firstK);
    case DivergenceReason::TurnRate:
        return QStringLiteral("turn rate %1 rad/s > %2 rad/s at k = %3")
            .arg(value, 0, 'f', 2)
            .arg(bound)
            .arg(firstK);
    case DivergenceReason::NonFinite:
        return QStringLiteral("non-finite state at k = %1").arg(firstK);
    }
    return {};
}

namespace {

bool isFinite(const FilterPoint &p) noexcept { return p.state.allFinite() && p.covariance.allFinite(); }

// bounds[m] = χ²_{2m}(p)/m, the bound of the mean of m NIS values, for m = 1…kMaxNisWindow.
const std::array<double, kMaxNisWindow + 1> &meanNisBounds(double p) noexcept
{
    thread_local double cachedP = std::numeric_limits<double>::quiet_NaN();
    thread_local std::array<double, kMaxNisWindow + 1> bounds {};
    if (!(p == cachedP)) {
        bounds[0] = std::numeric_limits<double>::quiet_NaN();
        for (int m = 1; m <= kMaxNisWindow; ++m)
            bounds[std::size_t(m)] = chiSquareQuantile(2 * m, p) / m;
        cachedP = p;
    }
    return bounds;
}

} // namespace

int firstDivergence(std::span<const FilterPoint> run, MotionModel model, const DivergenceCriteria &criteria,
    RunConsistency *out) noexcept
{
    // The sum of w NIS values of a consistent filter is χ² with 2w degrees of freedom. The quantiles
    // are iterative: computed once per thread and probability, not per run (live reruns call this for
    // every segment and run).
    const int w = std::clamp(criteria.nisWindow, 1, kMaxNisWindow);
    const bool hasTurnRate = modelInfo(model).has(kOmega);
    const auto &bounds = meanNisBounds(criteria.nisProbability);
    const double nisBound = bounds[std::size_t(w)];
    // Running sum over the last w finite NIS values (a ring of their values).
    double ring[kMaxNisWindow];
    int filled = 0, head = 0;
    double sum = 0;
    const auto report = [&](int index, DivergenceReason reason, double value, double bound) {
        if (out) {
            out->reason = reason;
            out->firstIndex = index;
            out->value = value;
            out->bound = bound;
        }
        return index;
    };
    for (int k = 0; k < int(run.size()); ++k) {
        const FilterPoint &p = run[std::size_t(k)];
        if (!isFinite(p)) // before the bounds: a NaN speed is no speed above a bound
            return report(k, DivergenceReason::NonFinite, std::numeric_limits<double>::quiet_NaN(),
                std::numeric_limits<double>::quiet_NaN());
        const double speed = p.velocity().norm();
        if (!(speed <= criteria.maxSpeedMps))
            return report(k, DivergenceReason::Speed, speed, criteria.maxSpeedMps);
        if (hasTurnRate) {
            const double omega = std::abs(p.state(kOmega));
            if (!(omega <= criteria.maxTurnRateRadps))
                return report(k, DivergenceReason::TurnRate, omega, criteria.maxTurnRateRadps);
        }
        if (p.reinitialized) {
            filled = head = 0;
            sum = 0;
            continue;
        }
        if (!std::isfinite(p.nis) || p.gated) // a gated point's NIS is the value the gate refused
            continue;
        if (filled == w) {
            sum -= ring[head];
        } else {
            ++filled;
        }
        ring[head] = p.nis;
        sum += p.nis;
        head = (head + 1) % w;
        // A full window is the criterion; a run shorter than one window is judged as one window.
        const bool judged = filled == w || k + 1 == int(run.size());
        const double bound = filled == w ? nisBound : bounds[std::size_t(filled)];
        if (judged && sum / filled > bound)
            return report(k, DivergenceReason::Nis, sum / filled, bound);
    }
    return -1;
}

RunConsistency assessConsistency(
    std::span<const FilterPoint> run, MotionModel model, const DivergenceCriteria &criteria) noexcept
{
    RunConsistency c;
    c.ran = !run.empty();
    // Two-sided 95 % interval of one χ²₂ value: −2 ln(1 − p) at p = 0.025 and 0.975.
    const double lower = chiSquareQuantile(2, 0.025);
    const double upper = chiSquareQuantile(2, 0.975);
    double sum = 0;
    int outside = 0;
    for (const FilterPoint &p : run) {
        if (!std::isfinite(p.nis) || p.reinitialized || p.gated)
            continue;
        ++c.nisCount;
        sum += p.nis;
        if (p.nis < lower || p.nis > upper)
            ++outside;
    }
    if (c.nisCount > 0) {
        c.nisMean = sum / c.nisCount;
        c.nisOutside95 = double(outside) / c.nisCount;
    }
    firstDivergence(run, model, criteria, &c);
    if (c.reason != DivergenceReason::NonFinite) {
        if (const int k = firstNonFinite(run); k >= 0) {
            c.reason = DivergenceReason::NonFinite;
            c.firstIndex = k;
            c.value = c.bound = std::numeric_limits<double>::quiet_NaN();
        }
    }
    return c;
}

int firstNonFinite(std::span<const FilterPoint> run) noexcept
{
    for (std::size_t k = 0; k < run.size(); ++k)
        if (!isFinite(run[k]))
            return int(k);
    return -1;
}

} // namespace skytrace
