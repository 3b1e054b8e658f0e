#pragma once
// What every Meta-World style task shares: the Sawyer-like arm at the end of a table, 4-D
// end-effector delta control with a fixed downward gripper, 12.5 ms env steps, action repeat 2.

#include "envs/controllers/ee_delta_controller.h"
#include "envs/robots/robot.h"
#include "envs/tasks/task.h"

#include <memory>

namespace mb {

class MetaWorldTask : public Task {
 public:
  /// Gripper orientation of the Meta-World tasks (world frame): approach axis down, fingers along
  /// x, or along y (Meta-World's own finger direction) when `fingers_along_y`.
  static Eigen::Matrix3d downward(bool fingers_along_y = false);

 protected:
  /// Builds the arena (table, robot) into `scene`; the subclass then adds its objects and calls
  /// finalizeMetaWorld.
  MetaWorldTask(const std::string& id, int horizon);
  /// As above, with the fixed gripper orientation `hand_orientation` (world frame, e.g. downward(true)).
  MetaWorldTask(const std::string& id, int horizon, const Eigen::Matrix3d& hand_orientation);
  void finalizeMetaWorld(std::vector<Camera> cameras);

  int substepsPerEnvStep() const override { return 5; }  // 5 x 2.5 ms, Meta-World's frame skip
  /// Per robot: grasp-frame position (m, world), gripper opening (m), arm joint positions (rad):
  /// 11 entries for the Sawyer.
  Eigen::VectorXd proprio() const override;
  /// Puts the arm at its home (grasp frame at hand_init, gripper down and open).
  void resetRobot();
  /// The task's one arm (robots().robot(0)).
  const Robot& robot() const { return robots_.robot(0); }
  Eigen::Vector3d hand() const { return robot().graspPose(*world_).translation(); }
  /// Meta-World expert action: move toward `waypoint` with gain `gain`, gripper effort `grip`.
  Eigen::VectorXd expertMove(const Eigen::Vector3d& waypoint, double gain, double grip) const;

  std::shared_ptr<Scene> building_;  ///< the scene under construction (before finalize)
  Eigen::Vector3d hand_init_{0, 0.6, 0.2};   ///< m, world frame
  Eigen::VectorXd home_;                     ///< arm joints putting the tcp at hand_init_
  Eigen::Matrix3d hand_orientation_;         ///< the fixed tcp orientation (world frame)
};

/// The Meta-World 'corner' style camera used by several tasks (world frame).
Camera metaWorldCorner(const std::string& name);
/// Meta-World's 'corner3' camera (world frame): above and to the right of the table, looking down.
Camera metaWorldCorner3(const std::string& name);

}  // namespace mb
