#include "tracking/consistency.h"

#include "tracking/camodel.h"
#include "tracking/ctmodel.h"
#include "tracking/cvmodel.h"

#include <Eigen/Cholesky>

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

template<typename Model>
double modelNees(const CommonState &truth, const FilterPoint &estimate) noexcept
{
    typename Model::State e;
    typename Model::Matrix P;
    for (int i = 0; i < Model::N; ++i) {
        const int ci = Model::kCommonIndex[i];
        e(i) = truth(ci) - estimate.state(ci);
        for (int j = 0; j < Model::N; ++j)
            P(i, j) = estimate.covariance(ci, Model::kCommonIndex[j]);
    }
    return normalizedSquare<Model::N>(e, P);
}

} // namespace

int stateDimension(MotionModel model) noexcept
{
    switch (model) {
    case MotionModel::CV:
        return tracking::CvModel::N;
    case MotionModel::CA:
        return tracking::CaModel::N;
    case MotionModel::CT:
        return tracking::CtModel::N;
    }
    return 0;
}

double positionNees(const Eigen::Vector2d &truthPosition, const FilterPoint &estimate) noexcept
{
    const Eigen::Vector2d e = truthPosition - estimate.position();
    const Eigen::Matrix2d P = estimate.positionCovariance();
    return normalizedSquare<2>(e, P);
}

double stateNees(const CommonState &truth, const FilterPoint &estimate, MotionModel model) noexcept
{
    switch (model) {
    case MotionModel::CV:
        return modelNees<tracking::CvModel>(truth, estimate);
    case MotionModel::CA:
        return modelNees<tracking::CaModel>(truth, estimate);
    case MotionModel::CT:
        return modelNees<tracking::CtModel>(truth, estimate);
    }
    return std::numeric_limits<double>::quiet_NaN();
}

} // namespace skytrace
