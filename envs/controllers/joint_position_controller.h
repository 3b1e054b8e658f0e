#pragma once
// Franka Kitchen style control: 9-D action = 7 arm joint targets and 2 finger targets, each
// normalized to its joint range ([-1, 1] maps onto [lower, upper]).

#include "envs/robots/robot.h"

#include <Eigen/Core>

namespace mb {

class JointPositionController {
 public:
  explicit JointPositionController(const Robot& robot);
  void apply(World& world, const Eigen::Matrix<double, 9, 1>& action) const;
  /// The normalized action that commands arm joint positions `q` (rad) and finger positions (m).
  Eigen::Matrix<double, 9, 1> normalize(const Eigen::VectorXd& q, double finger) const;

 private:
  const Robot& robot_;
};

}  // namespace mb
