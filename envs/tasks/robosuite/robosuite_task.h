#pragma once
// What every RoboSuite style single-arm task shares: a Panda-like arm at the end of a table,
// operational-space pose control (7-D) at 20 Hz, action repeat 2.

#include "envs/controllers/osc_pose_controller.h"
#include "envs/robots/robot.h"
#include "envs/tasks/task.h"

#include <memory>

namespace mb {

class RoboSuiteTask : public Task {
 protected:
  /// Builds the arena (table with its top at z = kTableTop, robot) into building_.
  RoboSuiteTask(const std::string& id, int horizon);
  void finalizeRoboSuite(std::vector<Camera> cameras);

  void applyAction(const Eigen::VectorXd& action) override;
  int substepsPerEnvStep() const override { return 20; }  // 20 x 2.5 ms = 50 ms (20 Hz control)
  /// tcp position (m, world), the tcp rotation's x and y axes (world), gripper opening (m), arm
  /// joint positions (rad): 17 entries.
  Eigen::VectorXd proprio() const override;
  std::vector<Eigen::Vector3d> markerPoints() const override;
  void resetRobot();
  Eigen::Isometry3d tcp() const { return robot_->tcpPose(*world_); }
  /// Expert action: tcp towards `position` (m, world frame) and turned by `rotation` (axis-angle,
  /// rad, world frame), each proportional with gain `gain` and saturated with its direction kept
  /// (translation at `max_speed`, a fraction of the largest step), gripper effort `grip`.
  Eigen::VectorXd expertMove(const Eigen::Vector3d& position, const Eigen::Vector3d& rotation, double gain,
                             double grip, double max_speed = 1.0) const;

  static constexpr double kTableTop = 0.8;  ///< m, world z of the table surface
  std::shared_ptr<Scene> building_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<OscPoseController> controller_;
};

/// RoboSuite's 'agentview' style camera: in front of the table, facing the robot (world frame).
Camera roboSuiteAgentView();

}  // namespace mb
