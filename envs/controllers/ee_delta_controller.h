#pragma once
// Meta-World style control: 4-D action = end-effector position delta (fixed downward
// orientation) plus gripper effort, turned into arm joint servo targets by inverse kinematics.

#include "envs/controllers/controller.h"
#include "envs/controllers/workspace.h"
#include "envs/robots/robot.h"

namespace mb {

class EndEffectorDeltaController : public Controller {
 public:
  /// Controls `robot` (which must outlive it). `step` is the position change (m) of a unit action;
  /// `orientation` the fixed grasp-frame orientation (world frame); targets are clipped to `workspace`.
  EndEffectorDeltaController(const Robot& robot, const Workspace& workspace, double step,
                             const Eigen::Matrix3d& orientation);

  int actionSize() const override { return 4; }
  /// action[0..2] in [-1, 1] move the grasp-frame target by step * action (world frame); action[3]
  /// is the gripper effort: -1 opens fully, +1 closes (fingers squeeze with their force limit).
  void apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const override;

  const Workspace& workspace() const { return workspace_; }

 private:
  const Robot& robot_;
  Workspace workspace_;
  double step_;
  Eigen::Matrix3d orientation_;
};

}  // namespace mb
