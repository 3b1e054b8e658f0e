#pragma once
// metaworld/drawer-close: push an open drawer closed. Success: the handle within 0.055 m of its
// closed position.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class DrawerCloseTask : public MetaWorldTask {
 public:
  DrawerCloseTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  Eigen::Vector3d handle() const;
  int drawer_ = -1, drawer_link_ = -1, handle_link_ = -1;
  Eigen::Vector3d closed_handle_;   ///< goal: handle position with the drawer closed (m, world)
  static constexpr double kOpen = 0.15;  ///< drawer opening at reset (m), Meta-World's maxDist
};

}  // namespace mb
