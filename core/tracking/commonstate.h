#pragma once

// The common 7-component state [x, y, vx, vy, ax, ay, ω] (DESIGN §7 "imm") in which every model's
// estimate is reported, so that results of CV, CA and CT runs (and the IMM) have one layout. A model
// maps its own components into it through Model::kCommonIndex; components a model does not have are
// reported as 0 with zero variance by runSegmentFilter, and padded with the prior variance by the IMM.

#include <Eigen/Core>

namespace skytrace {

inline constexpr int kCommonStateSize = 7;
using CommonState = Eigen::Matrix<double, kCommonStateSize, 1>;
using CommonCovariance = Eigen::Matrix<double, kCommonStateSize, kCommonStateSize>;

// Positions of the components in CommonState.
enum CommonComponent : int
{
    kX = 0,
    kY = 1,
    kVx = 2,
    kVy = 3,
    kAx = 4,
    kAy = 5,
    kOmega = 6
};

} // namespace skytrace
