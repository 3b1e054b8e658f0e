#pragma once
// metaworld/coffee-pull: pull a mug out from under a coffee machine's spout to a goal on the
// table. Success: the mug within 0.07 m of the goal.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class CoffeePullTask : public MetaWorldTask {
 public:
  CoffeePullTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Mug bottom centre (m, world), goal (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// The mug's bottom centre (m, world).
  Eigen::Vector3d mug() const;
  int mug_ = -1, machine_ = -1;
  Eigen::Vector3d goal_;  ///< where the mug's bottom centre must go (m, world, on the table)
};

}  // namespace mb
