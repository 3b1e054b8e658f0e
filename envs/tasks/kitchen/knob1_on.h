#pragma once
// kitchen/knob1-on: turn knob1 (the lower right knob of the hood's 2 x 2 grid) on, to -1.57 rad
// (RoboHive v0.0.5's kitchen_knob1_on-v3), seen from left_cap2. The expert cages the knob's fin
// between its slightly opened fingers and turns the hand about the knob's axis (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class Knob1OnTask : public KitchenTask {
 public:
  Knob1OnTask();
  Eigen::VectorXd expertAction() override;

 protected:
  /// The point on the fin the cage's centre holds (m, world frame).
  Eigen::Vector3d point() const override { return cage(interest_.value(*world_)).translation(); }

 private:
  /// The cage pose at knob angle `angle` (rad), world frame: approaching horizontally into the
  /// hood (+y at angle 0), the fingers on either side of the fin, the tcp kUp along the fin from
  /// the knob's axis and kDepth in front of the hood's face; it turns with the knob about its axis.
  Eigen::Isometry3d cage(double angle) const;
  /// The fixed start of the expert's inverse kinematics (rad): one solution of the cage poses.
  static Eigen::VectorXd ikSeed();

  static constexpr double kLead = 0.6;       ///< rad the turn's target leads the knob, far from the goal
  static constexpr double kBand = 0.2;       ///< rad from the goal within which the lead falls off linearly
  static constexpr double kDepth = 0.032;    ///< m in front of the hood's face (the knob's joint origin) of the tcp
  static constexpr double kUp = 0.015;       ///< m along the fin from the knob's axis to the tcp
  static constexpr double kFinger = 0.009;   ///< m each finger stands open in the cage: pads 2 mm either side of the 14 mm fin
  static constexpr double kOpen = 0.03;      ///< m each finger stands open while the pads are in front of the fin
  /// The fingers close from kOpen to kFinger as the tcp comes from kShutFar to kShutNear (m) in
  /// front of the cage along its axis (the pads' tips reach the fin's face at 0.026).
  static constexpr double kShutFar = 0.035, kShutNear = 0.015;
  /// The turn fades in as the tcp comes from kTurnFar to kTurnNear (m) of the cage.
  static constexpr double kTurnFar = 0.04, kTurnNear = 0.015;
  static constexpr double kStandoff = 0.07;  ///< m back along the approach while the tcp is far off its line
  /// The standoff falls from full to 0 as the tcp's distance to the approach line falls from
  /// kFunnel to kAligned (m); wide, so the noise of a caged hand does not pull it off the fin.
  static constexpr double kFunnel = 0.05, kAligned = 0.015;
  static constexpr double kGain = 1.0;       ///< gain on the joint step (expertMove)
};

}  // namespace mb
