#pragma once
// robosuite/panda-nut-assembly-square: robosuite's NutAssemblySquare (NutAssembly with the square nut
// alone): pick the square nut up by its handle and put it over the square peg. Success: the nut's
// centre within 0.03 m of the peg's axis in x and y, below z 0.87 (m, world; the table top + 0.05),
// with the tcp more than 0.0424 m from it. Object state: nut position (m, world), sin/cos of its yaw
// (the handle's direction), the vector from the tcp to the grasp point on the handle (m, world),
// sin/cos of 2 x (handle yaw - gripper yaw), the vector from the nut to the peg (m, world), sin/cos
// of 4 x the nut's yaw, the turn (rad) the expert gives the held nut before lowering it and its
// sin/cos. Not registered: its expert is not yet one that can be cloned (docs/robosuite.md).

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class PandaNutAssemblySquareTask : public RoboSuiteTask {
 public:
  PandaNutAssemblySquareTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  Eigen::Isometry3d nut() const { return world_->linkPose(nut_, 0); }
  /// Where the fingers take the handle (m, world): kGrasp out from the nut's centre along the handle.
  Eigen::Vector3d graspPoint() const;
  /// Handle yaw minus gripper yaw, folded into [-pi/2, pi/2] (rad): the turn that puts the fingers
  /// across the handle (either way round).
  double graspYawError() const;
  /// The turn about world z (rad) that brings the nut's yaw onto the nearest multiple of pi/2 at which
  /// the handle does not point away from the robot (the tcp could not reach over the peg).
  double placeTurn() const;
  int nut_ = -1;
  double home_yaw_ = 0;  ///< rad, the gripper's yaw at the arm's home
};

}  // namespace mb
