#pragma once
// metaworld/door-open: pull a safe's hinged door open by its handle. Success: the handle within
// 0.08 m of the open target along x (the door turned by about 1.38 rad or more).

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class DoorOpenTask : public MetaWorldTask {
 public:
  DoorOpenTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Handle point (m, world), door angle (rad, 0 closed, negative open), target (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// A point given in the door frame (m; origin on the hinge axis, x along the closed panel) with
  /// the door at `angle` (rad), in the world frame.
  Eigen::Vector3d doorPoint(const Eigen::Vector3d& p, double angle) const;
  /// Meta-World's observed handle point (m, world).
  Eigen::Vector3d handle() const;
  int safe_ = -1, door_link_ = -1;
  Eigen::Vector3d target_;  ///< goal (m, world): the handle's open target, Meta-World's sample + (-0.3, -0.45, 0)
};

}  // namespace mb
