#pragma once
// metaworld/button-press-topdown: press a button on top of a box down to its end. Success: the
// cap's top within 0.024 m of its position at the end of the button's travel.

#include "envs/tasks/metaworld/metaworld_task.h"

namespace mb {

class ButtonPressTopdownTask : public MetaWorldTask {
 public:
  ButtonPressTopdownTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  /// Cap top (m, world), button joint (m, 0 up .. -0.06 pressed), goal: the cap top at the end of travel (m, world).
  Eigen::VectorXd objectState() const override;

 private:
  /// Centre of the cap's top face (m, world).
  Eigen::Vector3d capTop() const;
  int box_ = -1, button_link_ = -1;
  Eigen::Vector3d pressed_top_;  ///< goal: the cap top with the button at its end (m, world)
};

}  // namespace mb
