#pragma once
// robosuite/panda-door and robosuite/jaco-door: open a latched door, with either arm (robosuite's Door with use_latch): turn the handle,
// then pull the door open. Success: hinge angle above 0.3 rad. Object state: the grasp point on
// the handle's base (m, world), the door's outward normal (world, unit), hinge and latch angles
// (rad), the vector from the tcp to the grasp point (m, world).

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class DoorTask : public RoboSuiteTask {
 public:
  /// The door task built with `robot` (id robosuite/NAME-door).
  explicit DoorTask(RoboSuiteRobot robot);
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  double hinge() const { return world_->jointPosition(door_, hinge_link_); }
  double latch() const { return world_->jointPosition(door_, latch_link_); }
  /// The latch frame (world): its y axis is the handle's axis, -y towards the robot side.
  Eigen::Isometry3d latchFrame() const { return world_->linkPose(door_, latch_link_); }
  /// Where the tcp grasps the handle's base: on its axis, kGraspDepth out from the latch (world).
  Eigen::Vector3d graspPoint() const;
  /// The grasp orientation (world): approach into the door along the handle axis, fingers
  /// closing across it along the latch's z axis.
  Eigen::Matrix3d graspRotation() const;

  int door_ = -1, frame_ = -1, hinge_link_ = -1, latch_link_ = -1;
  double approach_grip_ = -1;  ///< gripper effort while approaching the handle (-1: fully open)
  double approach_gain_ = 0.6;  ///< proportional gain of the approach to the handle
  Eigen::Vector2d close_band_{0.01, 0.025};  ///< the gripper closes as the tcp comes from [1] to [0] m of the grasp point
  static constexpr double kGraspDepth = 0.07;  ///< m from the latch axis origin, out along the handle
  static constexpr double kBaseRadius = 0.025;  ///< m, the handle base cylinder
};

}  // namespace mb
