#pragma once
// metaworld/bin-picking: pick a cube out of one bin and put it into the other. Success: the cube
// within 0.05 m of the goal bin's centre on the table.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class BinPickingTask : public MetaWorldTask {
 public:
  BinPickingTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Cube centre (m, world), goal: the goal bin's centre on the table (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// The cube's centre (m, world).
  Eigen::Vector3d cube() const;
  int cube_ = -1, bins_ = -1;
  Eigen::Vector3d goal_;  ///< the goal bin's centre on the table (m, world), Meta-World's (0.12, 0.7, 0)
};

}  // namespace mb
