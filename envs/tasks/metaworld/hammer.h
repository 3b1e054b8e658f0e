#pragma once
// metaworld/hammer: pick up a hammer and drive a nail into a box with it. Success: the nail
// driven in by more than 0.09 m.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class HammerTask : public MetaWorldTask {
 public:
  HammerTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Handle centre (m, world), striking face centre (m, world), nail joint (m, 0 .. 0.1 driven
  /// in), nail head's front face centre (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// Centre of the striking face, (0.16, 0.072, 0) in the hammer frame (m, world).
  Eigen::Vector3d face() const;
  /// Centre of the nail head's front face (m, world).
  Eigen::Vector3d nailHead() const;
  int hammer_ = -1, box_ = -1, nail_link_ = -1;
};

}  // namespace mb
