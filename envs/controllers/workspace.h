#pragma once
// An axis-aligned box of the world frame that bounds end-effector targets.

#include <Eigen/Core>

namespace mb {

struct Workspace {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(-1e9);   ///< m, world frame
  Eigen::Vector3d high = Eigen::Vector3d::Constant(1e9);   ///< m, world frame
  Eigen::Vector3d clip(const Eigen::Vector3d& p) const { return p.cwiseMax(low).cwiseMin(high); }
};

}  // namespace mb
