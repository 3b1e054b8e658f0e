#pragma once
// kitchen/micro-open: open the microwave door. Success: the door joint within 15 % of its range
// of the goal angle. The expert grasps the handle once and swings it along the door's arc
// (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class MicroOpenTask : public KitchenTask {
 public:
  MicroOpenTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Every kitchen joint (KitchenTask), then the handle bar's centre minus the tcp (m, world frame).
  Eigen::VectorXd objectState() const override;

 private:
  /// Grasp pose of the handle for door angle `angle` (rad), world frame: the tcp at the bar's
  /// centre, approaching into the door kPitch below horizontal, fingers closing across the bar.
  Eigen::Isometry3d handleGrasp(double angle) const;
  /// The fixed start of the expert's inverse kinematics (rad): one solution of the grasp.
  static Eigen::VectorXd ikSeed();

  Joint door_;
  Eigen::Vector3d handle_in_door_;  ///< the bar's centre in the door link frame (m)

  static constexpr double kGoal = -1.25;         ///< rad, RoboHive v0.0.5's kitchen_micro_open-v3 goal
  static constexpr double kSwingEnd = -1.1;      ///< rad where the swing stops: inside the success band, within reach
  static constexpr double kLead = 0.18;          ///< rad the swing's target pose leads the door
  static constexpr double kPitch = 0.5;          ///< rad the approach points below horizontal
  static constexpr double kStandoff = 0.08;      ///< m out from the handle while the tcp is off the approach line
  static constexpr double kCloseMargin = 0.04;   ///< m from the handle where the fingers close
  static constexpr double kHandleWidth = 0.02;   ///< m, the bar's width between the pads
  static constexpr double kGain = 0.7;           ///< gain on the joint step (expertMove)
};

}  // namespace mb
