#pragma once
// kitchen/micro-open: open the microwave door. Success: door joint within 15 % of its range
// from the goal angle.

#include "envs/tasks/kitchen/kitchen_task.h"

namespace mb {

class MicroOpenTask : public KitchenTask {
 public:
  MicroOpenTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;

 private:
  /// Grasp pose of the handle for door angle `angle` (world frame).
  Eigen::Isometry3d handleGrasp(double angle) const;
  Joint door_;
  int handle_link_ = -1;
  Eigen::Vector3d handle_in_door_;  ///< handle point in the door link frame (m)
  static constexpr double kGoal = -0.75;  ///< rad, Franka Kitchen's microwave goal
};

}  // namespace mb
