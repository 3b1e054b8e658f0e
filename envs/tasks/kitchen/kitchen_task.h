#pragma once
// What every Franka Kitchen style task shares: one kitchen scene (counter, burner knobs, light
// switch, slide cabinet, hinge cabinet, microwave, kettle) before a Panda-like arm, 9-D normalized
// joint position control, 80 ms env steps, no action repeat.

#include "envs/controllers/joint_position_controller.h"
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
  /// Arm at its start configuration plus a seeded perturbation of up to 0.05 rad per joint.
  void resetRobot(std::mt19937_64& rng);
  Eigen::Isometry3d tcp() const { return robot_->tcpPose(*world_); }
  /// Expert action: arm joint targets moved towards the inverse-kinematics solution of tcp pose
  /// `goal` (world frame) by at most `max_joint_step` rad per joint, fingers at `finger` m each.
  /// The solution is seeded with the start pose turned towards the goal, so that it stays on one
  /// branch whatever the arm's current pose.
  Eigen::VectorXd expertMove(const Eigen::Isometry3d& goal, double finger, double max_joint_step = 0.12) const;

  /// A joint of the kitchen: body index, link index, its range and the task goal value.
  struct Joint {
    int body = -1, link = -1;
    double lower = 0, upper = 0;
    double value(const World& w) const { return w.jointPosition(body, link); }
  };
  Joint joint(const std::string& body, const std::string& link) const;

  std::unique_ptr<Robot> robot_;
  std::unique_ptr<JointPositionController> controller_;
  std::vector<Joint> joints_;  ///< every articulated kitchen joint, reported in objectState
  Eigen::VectorXd home_;       ///< start arm joints (rad) before the seeded perturbation
};

}  // namespace mb
