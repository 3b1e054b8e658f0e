#pragma once
// RoboSuite style control: 7-D action = grasp-frame position delta (up to max_translation m),
// rotation delta as an axis-angle vector (up to max_rotation rad), gripper; joint servos underneath.

#include "envs/controllers/controller.h"
#include "envs/controllers/workspace.h"
#include "envs/robots/robot.h"

#include <Eigen/Core>

namespace mb {

class OscPoseController : public Controller {
 public:
  /// Controls `robot` (which must outlive it); position targets are clipped to `workspace` (world
  /// frame); a unit action moves by `max_translation` (m) and turns by `max_rotation` (rad).
  OscPoseController(const Robot& robot, const Workspace& workspace, double max_translation = 0.05,
                    double max_rotation = 0.5);

  /// action[0..2]: position delta / max_translation (world frame); action[3..5]: rotation delta /
  /// max_rotation as axis-angle in the world frame; action[6]: -1 open, +1 close.
  void apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const override;
  int actionSize() const override { return 7; }

 private:
  const Robot& robot_;
  Workspace workspace_;
  double max_translation_, max_rotation_;
};

}  // namespace mb
