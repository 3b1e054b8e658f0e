#pragma once
// kitchen/micro-open: open the microwave door (goal -1.25 rad, RoboHive v0.0.5's
// kitchen_micro_open-v3), seen from left_cap2. The expert hooks its closed fingers behind the
// handle bar and pulls the door open along its arc (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class MicroOpenTask : public KitchenTask {
 public:
  MicroOpenTask();
  Eigen::VectorXd expertAction() override;

 protected:
  /// The handle bar's point kHookUp above its centre (m, world frame).
  Eigen::Vector3d point() const override;

 private:
  /// The hook pose for door angle `angle` (rad), world frame: the tcp kBehind behind the bar
  /// (between bar and door), kHookUp above the bar's centre, pointing along the door towards the
  /// hinge and kPitch below horizontal, the closed fingers stacked across the door's normal.
  Eigen::Isometry3d hook(double angle) const;
  /// The fixed start of the expert's inverse kinematics (rad): one solution of the hook.
  static Eigen::VectorXd ikSeed();

  Eigen::Vector3d handle_in_door_;  ///< the bar's centre in the door link frame (m)

  /// The pull's last target (rad): inside the success band, within reach.
  static constexpr double kSwingEnd = -1.1;
  static constexpr double kLead = 0.3;           ///< rad the pull's target leads the door
  static constexpr double kPitch = 0.8;          ///< rad the hook points below horizontal
  static constexpr double kHookUp = 0.05;        ///< m above the bar's centre where the fingers hook it
  /// How far (m) the pull's target reaches past the hook along its axis, so the bar stays on the fingers.
  static constexpr double kDeep = 0.015;
  /// From the bar's axis to the tcp (m): bar 0.012 + half a finger's width 0.01 + 0.003.
  static constexpr double kBehind = 0.025;
  /// How far back (m) along the hook's axis the target stays while the tcp is off the line into the hook.
  static constexpr double kStandoff = 0.07;
  static constexpr double kGain = 1.0;           ///< gain on the joint step (expertMove)
};

}  // namespace mb
