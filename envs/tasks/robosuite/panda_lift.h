#pragma once
// robosuite/panda-lift: pick up a cube from the table. Success: cube bottom more than 0.04 m
// above the table.

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class PandaLiftTask : public RoboSuiteTask {
 public:
  PandaLiftTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  Eigen::Isometry3d cube() const { return world_->linkPose(cube_, 0); }
  int cube_ = -1;
  static constexpr double kHalf = 0.021;  ///< cube half size (m)
};

}  // namespace mb
