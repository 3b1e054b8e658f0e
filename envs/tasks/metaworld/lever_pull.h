#pragma once
// metaworld/lever-pull: raise a lever from pointing at the robot to vertical. Success: the lever
// within pi/24 rad of vertical.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class LeverPullTask : public MetaWorldTask {
 public:
  LeverPullTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Ball centre (m, world), lever joint (rad, 0 pointing at the robot, -pi/2 vertical), target:
  /// the ball centre with the lever vertical (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// Ball centre (m, world) with the lever raised by `raise` (rad above horizontal).
  Eigen::Vector3d ballAt(double raise) const;
  /// How far the lever is raised (rad above horizontal, = -joint).
  double raised() const;
  int lever_ = -1, lever_link_ = -1;
  Eigen::Vector3d target_;  ///< the ball with the lever vertical (m, world), Meta-World's sample + (0.12, 0, 0.45)
};

}  // namespace mb
