#pragma once
// What every Franka Kitchen style task shares: one kitchen scene (counter, burner knobs, light
// switch, slide cabinet, hinge cabinet, microwave, kettle) before a Panda-like arm, 9-D normalized
// joint velocity control, 80 ms env steps, no action repeat.

#include "envs/controllers/joint_velocity_controller.h"
#include "envs/robots/robot.h"
#include "envs/tasks/task.h"

#include <memory>

namespace mb {

class KitchenTask : public Task {
 protected:
  KitchenTask(const std::string& id, int horizon, const std::vector<std::string>& cameras);
  void applyAction(const Eigen::VectorXd& action) override;
  int substepsPerEnvStep() const override { return 10; }  // 10 x 8 ms = 80 ms
  Eigen::VectorXd proprio() const override;
  std::vector<Eigen::Vector3d> markerPoints() const override;
  Eigen::VectorXd objectState() const override;
  /// Arm and fingers at their start configuration, each of the 9 joints moved by
  /// 0.05 * (u - 0.5) * its range with u ~ U[0, 1) from `rng` (Franka Kitchen's perturbation).
  void resetRobot(std::mt19937_64& rng);
  Eigen::Isometry3d tcp() const { return robot_->tcpPose(*world_); }
  /// Expert action (9-D normalized joint velocities) towards tcp pose `goal` (world frame): for the
  /// arm, q* = inverse kinematics of `goal` started from the fixed joint configuration `seed` (rad;
  /// so q* is a smooth function of `goal` on one branch), then saturate((q* - q) / (vmax dt), gain)
  /// (direction kept, expert.h), q the measured joints; both fingers get `fingers` (kFingersOpen
  /// or kFingersClose).
  Eigen::VectorXd expertMove(const Eigen::Isometry3d& goal, double fingers, const Eigen::VectorXd& seed,
                             double gain) const;
  /// Finger actions of the experts: full speed open, full speed closed (a closed finger keeps
  /// squeezing: its target stays at the closed end of its range).
  static constexpr double kFingersOpen = 1.0;
  static constexpr double kFingersClose = -1.0;

  /// A joint of the kitchen: body index, link index, its range and the task goal value.
  struct Joint {
    int body = -1, link = -1;
    double lower = 0, upper = 0;
    double value(const World& w) const { return w.jointPosition(body, link); }
  };
  Joint joint(const std::string& body, const std::string& link) const;

  std::unique_ptr<Robot> robot_;
  std::unique_ptr<JointVelocityController> controller_;
  std::vector<Joint> joints_;  ///< every articulated kitchen joint, reported in objectState
  Eigen::VectorXd home_;       ///< start arm joints (rad) before the seeded perturbation
};

}  // namespace mb
