#pragma once
// metaworld/window-close: slide an open window shut by pushing its handle towards -x. Success:
// the handle within 0.05 m of the target along x (the slide at most 0.04 m open).

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class WindowCloseTask : public MetaWorldTask {
 public:
  WindowCloseTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Handle point (m, world), slide (m, 0 closed .. 0.2 open), target (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// Meta-World's observed handle point, sash + (0.01, -0.095, 0) (m, world).
  Eigen::Vector3d handle() const;
  int window_ = -1, sash_link_ = -1;
  Eigen::Vector3d target_;           ///< goal (m, world): the window's position, at the sash height
  static constexpr double kOpen = 0.2;  ///< slide at reset (m), Meta-World's
};

}  // namespace mb
