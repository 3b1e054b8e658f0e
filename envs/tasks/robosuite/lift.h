#pragma once
// robosuite/panda-lift and robosuite/jaco-lift: pick up a cube from the table, with either arm. Success: cube bottom more than 0.04 m
// above the table. Object state: cube position (m, world), sin/cos of 4 x its yaw, the vector from
// the tcp to the cube (m, world), sin/cos of 4 x (cube yaw - gripper yaw).

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class LiftTask : public RoboSuiteTask {
 public:
  /// The lift task built with `robot` (id robosuite/NAME-lift).
  explicit LiftTask(RoboSuiteRobot robot);
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  Eigen::Isometry3d cube() const { return world_->linkPose(cube_, 0); }
  /// Yaw (rad) of a rotation's x axis about world z.
  static double yawOf(const Eigen::Matrix3d& r);
  /// Cube yaw minus gripper yaw, folded into [-pi/4, pi/4] (rad): the turn onto the nearest faces.
  double graspYawError() const;
  int cube_ = -1;
  static constexpr double kHalf = 0.021;  ///< cube half size (m)
};

}  // namespace mb
