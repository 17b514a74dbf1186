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
    case DivergenceReason::NisWindow:
        return QStringLiteral("nis_window");
    case DivergenceReason::NisMeanHigh:
        return QStringLiteral("nis_mean_high");
    case DivergenceReason::NisMeanLow:
        return QStringLiteral("nis_mean_low");
    case DivergenceReason::Speed:
        return QStringLiteral("speed");
    case DivergenceReason::TurnRate:
        return QStringLiteral("turn_rate");
    case DivergenceReason::NonFinite:
        return QStringLiteral("non_finite");
    case DivergenceReason::Innovations:
        return QStringLiteral("innovations");
    }
    return {};
}

QString ConsistencyFinding::description() const
{
    // Plain ASCII: it goes into LaTeX tables as it is (after escaping).
    switch (reason) {
    case DivergenceReason::None:
        return {};
    case DivergenceReason::NisWindow:
        return QStringLiteral(
            "windowed mean NIS %1 > %2 (chi-square bound, corrected for the windows) at k = %3")
            .arg(value, 0, 'f', 1)
            .arg(bound, 0, 'f', 2)
            .arg(firstK);
    case DivergenceReason::NisMeanHigh:
        return QStringLiteral("mean NIS %1 > %2 (chi-square bound over the segment)")
            .arg(value, 0, 'f', 2)
            .arg(bound, 0, 'f', 2);
    case DivergenceReason::NisMeanLow:
        return QStringLiteral("mean NIS %1 < %2 (chi-square bound over the segment)")
            .arg(value, 0, 'f', 2)
            .arg(bound, 0, 'f', 2);
    case DivergenceReason::Speed:
        return QStringLiteral("speed above %1 m/s from k = %2").arg(bound).arg(firstK);
    case DivergenceReason::TurnRate:
        return QStringLiteral("turn rate above %1 rad/s from k = %2").arg(bound).arg(firstK);
    case DivergenceReason::NonFinite:
        return QStringLiteral("non-finite state at k = %1").arg(firstK);
    case DivergenceReason::Innovations:
        return QStringLiteral("innovations above the outlier gate from k = %1: the outlier-screened filter "
                              "gave the track up twice within %2 points")
            .arg(firstK)
            .arg(int(bound));
    }
    return {};
}

namespace {

bool isFinite(const FilterPoint &p) noexcept { return p.state.allFinite() && p.covariance.allFinite(); }

// A NIS value of the screen that tests the filter: finite, of an accepted update.
bool accepted(const FilterPoint &p) noexcept { return std::isfinite(p.nis) && !p.gated && !p.reinitialized; }

} // namespace

FilterSettings outlierScreenSettings(const FilterSettings &settings, const DivergenceCriteria &criteria)
{
    FilterSettings screen = settings;
    screen.gating.enabled = true;
    screen.gating.probability = criteria.nisProbability;
    screen.gating.maxConsecutive = GatingOptions {}.maxConsecutive;
    screen.gating.maxSpeedMps = criteria.maxSpeedMps;
    screen.gating.maxTurnRateRadps = criteria.maxTurnRateRadps;
    screen.smoother = false;
    return screen;
}

ConsistencyFinding findLostTrack(std::span<const FilterPoint> run, std::span<const FilterPoint> screen,
    MotionModel model, const DivergenceCriteria &criteria) noexcept
{
    ConsistencyFinding found;
    const auto report = [&](int index, DivergenceReason reason, double value, double bound) {
        if (found && found.index <= index)
            return; // the earliest finding is the one reported
        found = { reason, index, -1, value, bound };
    };
    const int w = std::clamp(criteria.nisWindow, 1, kMaxNisWindow);
    // The run itself: not finite, or out of the physical bounds for w points in a row (a glitch pulls
    // a raw run's speed over the bound for a few points: outlier contamination, which the screen
    // tells apart).
    const bool hasTurnRate = modelInfo(model).has(kOmega);
    int speedRun = 0, omegaRun = 0;
    for (int k = 0; k < int(run.size()); ++k) {
        const FilterPoint &p = run[std::size_t(k)];
        if (!isFinite(p)) {
            report(k, DivergenceReason::NonFinite, std::numeric_limits<double>::quiet_NaN(),
                std::numeric_limits<double>::quiet_NaN());
            break;
        }
        speedRun = p.velocity().norm() > criteria.maxSpeedMps ? speedRun + 1 : 0;
        omegaRun = hasTurnRate && std::abs(p.state(kOmega)) > criteria.maxTurnRateRadps ? omegaRun + 1 : 0;
        if (speedRun == w) {
            report(k - w + 1, DivergenceReason::Speed, p.velocity().norm(), criteria.maxSpeedMps);
            break;
        }
        if (omegaRun == w) {
            report(
                k - w + 1, DivergenceReason::TurnRate, std::abs(p.state(kOmega)), criteria.maxTurnRateRadps);
            break;
        }
    }
    // The screen gives the track up where refused points agree with each other or come too many in a
    // row, or where its state leaves the physical bounds. Twice within 2w points is a track that does
    // not come back, lost from the first refusal before the first give-up; once is what a burst of
    // glitches can cause.
    int previous = -1, previousStart = -1;
    RestartCause previousCause = RestartCause::None;
    for (int k = 1; k < int(screen.size()); ++k) {
        const RestartCause cause = screen[std::size_t(k)].restart;
        if (cause != RestartCause::Refused && cause != RestartCause::Speed && cause != RestartCause::TurnRate)
            continue;
        int start = k;
        while (start > 0 && screen[std::size_t(start - 1)].gated)
            --start;
        if (previous >= 0 && k - previous <= 2 * w) {
            const DivergenceReason reason = previousCause == RestartCause::Speed ? DivergenceReason::Speed
                : previousCause == RestartCause::TurnRate                        ? DivergenceReason::TurnRate
                                                          : DivergenceReason::Innovations;
            const double bound = reason == DivergenceReason::Speed ? criteria.maxSpeedMps
                : reason == DivergenceReason::TurnRate             ? criteria.maxTurnRateRadps
                                                                   : double(2 * w);
            report(previousStart, reason, double(k), bound);
            break;
        }
        previous = k;
        previousStart = start;
        previousCause = cause;
    }
    return found;
}

ConsistencyFinding findInconsistency(
    std::span<const FilterPoint> screen, const DivergenceCriteria &criteria) noexcept
{
    // Half the false-alarm probability to the segment's mean (two-sided), half to its worst window
    // (one-sided, Bonferroni over the n − w + 1 windows): by the union bound at most falseAlarm in
    // all, at any length. The screen's gate truncates the NIS at χ²₂(p), which only lowers the upper
    // tails (and moves the mean by ~(1 − p)·χ²₂(p), 0.7 % at p = 0.999: within the lower tail's slack).
    const double alpha = std::clamp(criteria.falseAlarm, 1e-12, 0.5);
    const int w = std::clamp(criteria.nisWindow, 1, kMaxNisWindow);
    int n = 0;
    double sum = 0;
    for (const FilterPoint &p : screen)
        if (accepted(p)) {
            ++n;
            sum += p.nis;
        }
    if (n == 0)
        return {};
    // The sum of n NIS values of a consistent filter is χ² with 2n degrees of freedom.
    const double upperTail = 1.0 - chiSquareCdf(2 * n, sum);
    const double lowerTail = chiSquareCdf(2 * n, sum);
    if (upperTail < alpha / 4)
        return { DivergenceReason::NisMeanHigh, -1, -1, sum / n,
            chiSquareQuantile(2 * n, 1.0 - alpha / 4) / n };
    if (lowerTail < alpha / 4)
        return { DivergenceReason::NisMeanLow, -1, -1, sum / n, chiSquareQuantile(2 * n, alpha / 4) / n };
    if (n <= w)
        return {}; // one window: the mean's test is the window's
    // The largest sum of w consecutive accepted values, then (only if it fails) the first window over
    // the bound.
    const int windows = n - w + 1;
    const double windowAlpha = alpha / 2 / windows;
    std::vector<double> values;
    values.reserve(std::size_t(n));
    std::vector<int> at;
    at.reserve(std::size_t(n));
    for (int k = 0; k < int(screen.size()); ++k)
        if (accepted(screen[std::size_t(k)])) {
            values.push_back(screen[std::size_t(k)].nis);
            at.push_back(k);
        }
    double window = 0, largest = 0;
    for (int i = 0; i < n; ++i) {
        window += values[std::size_t(i)];
        if (i >= w)
            window -= values[std::size_t(i - w)];
        if (i >= w - 1)
            largest = std::max(largest, window);
    }
    if (1.0 - chiSquareCdf(2 * w, largest) >= windowAlpha)
        return {};
    const double bound = chiSquareQuantile(2 * w, 1.0 - windowAlpha);
    window = 0;
    for (int i = 0; i < n; ++i) {
        window += values[std::size_t(i)];
        if (i >= w)
            window -= values[std::size_t(i - w)];
        if (i >= w - 1 && window > bound)
            return { DivergenceReason::NisWindow, at[std::size_t(i)], -1, window / w, bound / w };
    }
    return {};
}

RunConsistency assessConsistency(std::span<const FilterPoint> run, std::span<const FilterPoint> screen,
    MotionModel model, const DivergenceCriteria &criteria) noexcept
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
    double tested = 0;
    for (int k = 0; k < int(screen.size()); ++k) {
        const FilterPoint &p = screen[std::size_t(k)];
        if (p.gated)
            c.outlierIndex.push_back(k);
        if (accepted(p)) {
            ++c.testedNisCount;
            tested += p.nis;
        }
    }
    if (c.testedNisCount > 0)
        c.testedNisMean = tested / c.testedNisCount;
    c.outliers = int(c.outlierIndex.size());
    c.lostTrack = findLostTrack(run, screen, model, criteria);
    c.inconsistent = findInconsistency(screen, criteria);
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
