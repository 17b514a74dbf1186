#include "rf/multilaterationsolver.h"

#include "rf/tdoacrlb.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>

namespace skytrace::rf {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDivergedRange = 1e6; // m from the reference sensor: the solution ran away

struct LmRun
{
    Eigen::Vector3d position = Eigen::Vector3d::Constant(kNaN);
    double cost = kNaN;
    int iterations = 0;
    bool converged = false;
};

// Levenberg–Marquardt on r = m − h(p), cost rᵀ W r with W = I − 11ᵀ/N (the inverse of I + 11ᵀ).
template<int D>
LmRun runLevenbergMarquardt(const TdoaModel &model, const MeasurementVector &measured,
    const Eigen::Vector3d &start, const MultilaterationOptions &options) noexcept
{
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    const double n = double(model.sensorCount());

    auto toPosition = [&](const Vec &x) {
        Eigen::Vector3d p;
        p.template head<D>() = x;
        if constexpr (D == 2)
            p.z() = options.altitude;
        return p;
    };
    auto costOf = [&](const MeasurementVector &r) { return r.squaredNorm() - r.sum() * r.sum() / n; };

    LmRun run;
    Vec x = start.template head<D>();
    MeasurementVector r = measured - model.rangeDifferences(toPosition(x));
    double cost = costOf(r);
    if (!std::isfinite(cost))
        return run;

    double lambda = 1e-3;
    for (int it = 1; it <= options.maxIterations; ++it) {
        run.iterations = it;
        const MeasurementJacobian full = model.jacobian(toPosition(x));
        const auto jac = full.leftCols(D);
        const Vec jSum = jac.colwise().sum().transpose();
        const Mat a = jac.transpose() * jac - jSum * jSum.transpose() / n;
        const Vec g = jac.transpose() * r - jSum * (r.sum() / n);

        bool accepted = false;
        Vec step = Vec::Zero();
        while (lambda < 1e12) {
            Mat damped = a;
            damped.diagonal() += lambda * a.diagonal() + Vec::Constant(1e-12);
            step = damped.ldlt().solve(g);
            const Vec xNew = x + step;
            const MeasurementVector rNew = measured - model.rangeDifferences(toPosition(xNew));
            const double costNew = costOf(rNew);
            if (std::isfinite(costNew) && costNew <= cost) {
                x = xNew;
                r = rNew;
                cost = costNew;
                lambda = std::max(lambda * 0.1, 1e-12);
                accepted = true;
                break;
            }
            lambda *= 10.0;
        }
        if (!accepted) {
            // No step lowers the cost: a minimum (possibly only numerically) when the gradient vanishes.
            run.converged = g.norm() <= 1e-9 * (1.0 + a.norm());
            break;
        }
        if ((x - model.referenceSensor().template head<D>()).norm() > kDivergedRange)
            return run;
        if (step.norm() < options.stepTolerance) {
            run.converged = true;
            break;
        }
    }
    run.position = toPosition(x);
    run.cost = cost;
    return run;
}

template<int D>
MultilaterationResult solveIn(
    const MultilaterationSolver &solver, const TdoaModel &model, const MeasurementVector &measured) noexcept
{
    const MultilaterationOptions &options = solver.options();
    MultilaterationResult result;

    LmRun best;
    auto consider = [&](const LmRun &run) {
        if (!std::isfinite(run.cost))
            return;
        const bool better = !std::isfinite(best.cost) || (run.converged && !best.converged)
            || (run.converged == best.converged && run.cost < best.cost);
        if (better)
            best = run;
    };

    Eigen::Vector3d guesses[2];
    const int count = solver.closedFormGuesses(model, measured, guesses);
    for (int i = 0; i < count; ++i)
        consider(runLevenbergMarquardt<D>(model, measured, guesses[i], options));
    if (!best.converged) {
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d &s : model.sensors())
            centroid += s;
        centroid /= double(model.sensorCount());
        if constexpr (D == 2)
            centroid.z() = options.altitude;
        consider(runLevenbergMarquardt<D>(model, measured, centroid, options));
    }
    if (!std::isfinite(best.cost))
        return result;

    result.position = best.position;
    result.iterations = best.iterations;
    result.converged = best.converged;
    const MeasurementVector r = measured - model.rangeDifferences(best.position);
    result.residualRms = std::sqrt(r.squaredNorm() / double(r.size()));
    result.covariance.setZero();
    if constexpr (D == 2)
        result.covariance.topLeftCorner<2, 2>()
            = TdoaCrlb::horizontalCovariance(model.sensors(), best.position, options.timingSigmaNs);
    else
        result.covariance = TdoaCrlb::covariance3d(model.sensors(), best.position, options.timingSigmaNs);
    return result;
}

} // namespace

MultilaterationSolver::MultilaterationSolver(MultilaterationOptions options)
    : m_options(options)
{ }

int MultilaterationSolver::closedFormGuesses(
    const TdoaModel &model, const MeasurementVector &rd, Eigen::Vector3d out[2]) const noexcept
{
    // With s'_i = s_i − s_ref, p' = p − s_ref, d0 = ‖p'‖ and r_i the range differences,
    // ‖p' − s'_i‖² = (d0 + r_i)²  ⇔  s'_iᵀ p' + r_i d0 = (‖s'_i‖² − r_i²) / 2: linear in (p', d0).
    const bool known = m_options.mode == MultilaterationOptions::Mode::KnownAltitude;
    const int dims = known ? 2 : 3;
    const int m = model.measurementCount();
    const Eigen::Vector3d ref = model.referenceSensor();
    const double zRel = known ? m_options.altitude - ref.z() : 0.0;
    if (m < dims || !rd.allFinite())
        return 0;

    // dims + 1 columns (3 in KnownAltitude, 4 in Full3D): the column count is dynamic with a fixed
    // maximum, so there is no allocation and no resize of a fixed 4-column type to 3 (an Eigen
    // assertion in Debug).
    using Design = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxSensors, 4>;
    Design a(m, dims + 1);
    MeasurementVector b(m);
    for (int j = 0; j < m; ++j) {
        const Eigen::Vector3d s = model.sensors()[size_t(model.sensorOfMeasurement(j))] - ref;
        a.row(j).head(dims) = s.head(dims).transpose();
        a(j, dims) = rd[j];
        b[j] = 0.5 * (s.squaredNorm() - rd[j] * rd[j]) - (known ? s.z() * zRel : 0.0);
    }
    auto toPosition = [&](const Eigen::Vector4d &theta) {
        Eigen::Vector3d p = ref;
        p.head(dims) += theta.head(dims);
        if (known)
            p.z() = m_options.altitude;
        return p;
    };

    if (m >= dims + 1) {
        // Over-determined: least squares in (p', d0), ignoring d0 = ‖p'‖ (a starting point only).
        Eigen::Matrix4d ata = Eigen::Matrix4d::Identity();
        Eigen::Vector4d atb = Eigen::Vector4d::Zero();
        ata.topLeftCorner(dims + 1, dims + 1) = a.transpose() * a;
        atb.head(dims + 1) = a.transpose() * b;
        const Eigen::FullPivLU<Eigen::Matrix4d> lu(ata);
        if (!lu.isInvertible())
            return 0;
        const Eigen::Vector4d theta = lu.solve(atb);
        if (!theta.allFinite())
            return 0;
        out[0] = toPosition(theta);
        return 1;
    }

    // Exactly determined: p' = u + v d0 from the sensor block, then ‖p'‖² + z'² = d0² is a quadratic.
    Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    Eigen::Vector3d rcol = Eigen::Vector3d::Zero();
    s.topLeftCorner(dims, dims) = a.leftCols(dims).topRows(dims);
    rhs.head(dims) = b.head(dims);
    rcol.head(dims) = a.col(dims).head(dims);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(s);
    if (!lu.isInvertible())
        return 0;
    Eigen::Vector3d u = lu.solve(rhs);
    Eigen::Vector3d v = -lu.solve(rcol);
    if (known) {
        u.z() = 0.0;
        v.z() = 0.0;
    }
    const double qa = v.squaredNorm() - 1.0;
    const double qb = 2.0 * u.dot(v);
    const double qc = u.squaredNorm() + zRel * zRel;
    int count = 0;
    auto add = [&](double d0) {
        if (d0 > 0.0 && std::isfinite(d0) && count < 2) {
            Eigen::Vector4d theta = Eigen::Vector4d::Zero();
            theta.head(3) = u + v * d0;
            out[count++] = toPosition(theta);
        }
    };
    if (std::abs(qa) < 1e-12) {
        if (std::abs(qb) > 1e-12)
            add(-qc / qb);
        return count;
    }
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) {
        add(-qb / (2.0 * qa)); // noise pushed the roots complex: take the closest real point
        return count;
    }
    const double sq = std::sqrt(disc);
    add((-qb + sq) / (2.0 * qa));
    add((-qb - sq) / (2.0 * qa));
    return count;
}

MultilaterationResult MultilaterationSolver::solve(
    const TdoaModel &model, const MeasurementVector &tdoasNs) const noexcept
{
    if (tdoasNs.size() != model.measurementCount() || !tdoasNs.allFinite())
        return {};
    MeasurementVector rd(tdoasNs.size());
    for (int j = 0; j < tdoasNs.size(); ++j)
        rd[j] = nsToMetres(tdoasNs[j]);
    if (m_options.mode == MultilaterationOptions::Mode::KnownAltitude) {
        if (model.measurementCount() < 2 || !std::isfinite(m_options.altitude))
            return {};
        return solveIn<2>(*this, model, rd);
    }
    if (model.measurementCount() < 3)
        return {};
    return solveIn<3>(*this, model, rd);
}

} // namespace skytrace::rf
