#pragma once
// kitchen/light-on: switch the light on, the lever to -0.7 rad (RoboHive v0.0.5's
// kitchen_light_on-v3), seen from right_cap2. The expert pushes the lever's tip to the robot's
// left with its closed fingers (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class LightOnTask : public KitchenTask {
 public:
  LightOnTask();
  Eigen::VectorXd expertAction() override;

 protected:
  /// The centre of the lever's tip (m, world frame).
  Eigen::Vector3d point() const override { return tip(interest_.value(*world_)); }

 private:
  /// The lever's tip centre at lever angle `angle` (rad), world frame.
  Eigen::Vector3d tip(double angle) const;
  /// The tcp's position pushing the tip at lever angle `angle`: kContact to its right (+x) and
  /// kDeep beyond it (+y); the fingers pass between the knob rows.
  Eigen::Vector3d contact(double angle) const { return tip(angle) + Eigen::Vector3d(kContact, kDeep, 0); }
  /// The fixed start of the expert's inverse kinematics (rad): one solution of the push pose.
  static Eigen::VectorXd ikSeed();

  static constexpr double kPushEnd = -0.7;       ///< rad of the push's last target: the lever's limit
  static constexpr double kLead = 0.5;           ///< rad the push's target leads the lever
  /// From the tip's centre to the tcp along x (m): ball 0.014 + a closed finger's outer face 0.018 + 0.002.
  static constexpr double kContact = 0.034;
  /// How far (m) the tcp reaches beyond the tip's centre (+y, into the hood), so the pads meet the ball's widest part.
  static constexpr double kDeep = 0.01;
  /// How far back (m) along the line into the contact point the target stays while the tcp is off that line.
  static constexpr double kStandoff = 0.07;
  static constexpr double kGain = 1.0;           ///< gain on the joint step (expertMove)
};

}  // namespace mb
