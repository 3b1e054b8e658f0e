#pragma once
// robosuite/panda-two-arm-peg-in-hole and robosuite/jaco-two-arm-peg-in-hole: robosuite's
// TwoArmPegInHole, two Pandas or two Jacos facing each other
// ("opposed"), the peg welded into arm 0's hand and the plate with the square hole into arm 1's
// from the start; align the peg with the hole's axis and push it through. Success (robosuite's):
// the hole's centre within 0.06 m of the peg's axis, -0.12 <= t <= 0.14 m along it from the peg's
// centre, and the axes within acos(0.95). Object state: peg centre (m, world), peg axis (world,
// unit, out of the hand), hole centre (robosuite's point, m, world), hole axis (world, unit), the
// vector from the peg's centre to the hole's centre (m), and t (m), d (m), |cos| of the success test.

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class TwoArmPegInHoleTask : public RoboSuiteTask {
 public:
  /// The task built with two arms of `robot` (id robosuite/NAME-two-arm-peg-in-hole).
  explicit TwoArmPegInHoleTask(RoboSuiteRobot robot);
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  /// robosuite's _compute_orientation: t (m) along the peg axis from the peg's centre to the
  /// hole's centre, d (m) from the hole's centre to the peg's axis, |cos| of the angle between
  /// the peg's and the hole's axes.
  struct Alignment {
    double t, d, cos;
  };
  Alignment alignment() const;
  /// The peg's frame (world): origin at its centre, z along its axis, out of the hand.
  Eigen::Isometry3d peg() const { return world_->linkPose(robots_.robot(0).body(), peg_link_); }
  /// The plate's frame (world): origin at the hole's geometric centre, z the hole's axis.
  Eigen::Isometry3d plate() const { return world_->linkPose(robots_.robot(1).body(), plate_link_); }
  /// robosuite's hole centre: 0.01 m off the geometric centre along the plate's -x (it takes
  /// 0.1 where the hole's centre is at 0.11 of its plate frame).
  Eigen::Vector3d holeCentre() const { return plate() * Eigen::Vector3d(-0.01, 0, 0); }
  /// Gripper effort that puts arm `arm`'s pads `width` (m) apart: its fingers on the welded object.
  double gripOn(int arm, double width) const;
  int peg_link_ = -1, plate_link_ = -1;
  RoboSuiteRobot robot_;
  /// The expert's goal of the hole arm: grasp frame pose (world) with the plate level, its hole's
  /// centre at hole_goal_.
  Eigen::Isometry3d hole_arm_goal_;
  Eigen::Vector3d hole_goal_;  ///< m, world: where the expert brings the hole's centre
  /// The peg arm's grasp orientation (world) at its home: the peg pointing straight down.
  Eigen::Matrix3d peg_arm_rotation_;
};

}  // namespace mb
