#pragma once
// kitchen/sdoor-open: slide the slide cabinet's door open, to 0.44 m (RoboHive v0.0.5's
// kitchen_sdoor_open-v3), seen from right_cap2. The expert pushes the handle bar to the robot's
// right with its closed fingers (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class SdoorOpenTask : public KitchenTask {
 public:
  SdoorOpenTask();
  Eigen::VectorXd expertAction() override;

 protected:
  /// The handle bar's centre (m, world frame).
  Eigen::Vector3d point() const override { return world_->linkPose(interest_.body, handle_).translation(); }

 private:
  /// The fixed start of the expert's inverse kinematics (rad): one solution of the push pose.
  static Eigen::VectorXd ikSeed();

  int handle_ = -1;  ///< link index of the handle bar

  static constexpr double kPushEnd = 0.44;       ///< m where the push stops (the door's limit)
  static constexpr double kLead = 0.12;          ///< m the push's target leads the bar once in contact
  /// From the bar's axis to the tcp (m): bar 0.012 + a closed finger's outer face 0.018 + 0.002.
  static constexpr double kContact = 0.032;
  /// How much nearer the robot (m, -y) than the bar's axis the tcp stays, so the fingers do not reach behind the bar.
  static constexpr double kShallow = 0.006;
  /// The line into the contact point comes from the front left: direction (1, kInSlope, 0).
  static constexpr double kInSlope = 0.6;
  /// How far back (m) along the line into the contact point the target stays while the tcp is off that line.
  static constexpr double kStandoff = 0.10;
  static constexpr double kGain = 1.0;           ///< gain on the joint step (expertMove)
};

}  // namespace mb
