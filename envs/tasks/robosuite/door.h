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
  /// Where the tcp grasps the handle (grasp_.point, world).
  Eigen::Vector3d graspPoint() const;
  /// The grasp orientation (world): approach into the door along the handle axis, fingers
  /// closing across it along the latch's z axis.
  Eigen::Matrix3d graspRotation() const;

  /// Where and how the expert grasps the handle: the Panda's two pads on the base, 7 cm out along
  /// the handle from the latch axis (the defaults); the Jaco's three fingers there too, with its
  /// own approach.
  struct Grasp {
    Eigen::Vector3d point{0, -0.07, 0};  ///< grasp point (m, latch frame)
    double width = 0.05;                 ///< m, the part the fingers close on (the base's diameter)
    double hold_slack = 0.012;           ///< m: holding while the gap is below width + this
    double approach_grip = -1;           ///< gripper effort on the way in (-1: fully open)
    double approach_gain = 0.6;          ///< proportional gain of the approach
    Eigen::Vector2d close_band{0.01, 0.025};  ///< m: the gripper closes as the tcp comes from [1] to [0] of the grasp point
  };
  static Grasp jacoGrasp();

  int door_ = -1, frame_ = -1, hinge_link_ = -1, latch_link_ = -1;
  Grasp grasp_;
};

}  // namespace mb
