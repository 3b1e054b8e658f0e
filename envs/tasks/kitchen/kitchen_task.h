#pragma once
// What every Franka Kitchen style task shares: the one kitchen scene (kitchen_scene.h) before a
// Panda-like arm, 9-D normalized joint velocity control, 80 ms env steps, no action repeat,
// horizon 50, and the original's success rule. A task differs from another only in its joint of
// interest, that joint's goal, its camera and its expert.

#include "envs/controllers/joint_velocity_controller.h"
#include "envs/robots/robot.h"
#include "envs/tasks/task.h"

#include <memory>

namespace mb {

class KitchenTask : public Task {
 public:
  /// A joint of the kitchen: body index, link index and its range (rad or m).
  struct Joint {
    int body = -1, link = -1;
    double lower = 0, upper = 0;
    double value(const World& w) const { return w.jointPosition(body, link); }
  };

 protected:
  /// Task `id` rendered from `camera` (left_cap2 or right_cap2); success when the joint `link` of
  /// body `body` is within 15 % of its range of `goal` (rad or m) and every other articulation of
  /// the kitchen within 15 % of its range of its start value (KitchenTask::successPredicate).
  KitchenTask(const std::string& id, const std::string& camera, const std::string& body, const std::string& link,
              double goal);
  int substepsPerEnvStep() const override { return 10; }  // 10 x 8 ms = 80 ms
  /// Per robot: arm joint positions (rad), then finger positions (m): 9 entries for the Panda.
  Eigen::VectorXd proprio() const override;
  /// The 9 kitchen joints in scene order (knob1..knob4, light switch, slide door, left and right
  /// hinge doors, microwave door; rad or m), then point() minus the tcp (m, world frame): the
  /// privileged state the state policy sees.
  Eigen::VectorXd objectState() const override;
  /// RoboHive v0.0.5's "solved": every joint within 15 % of its range of its goal (the task's joint
  /// of interest: its goal; the others: their start values), and the kettle within 0.45 m of its
  /// start along each axis and turned by less than 0.942 rad.
  bool successPredicate() const override;
  /// Puts the arm at its start perturbed from `rng` (resetRobot).
  void resetTask(std::mt19937_64& rng) override { resetRobot(rng); }

  /// The point the task works at (a handle, a knob's fin, the lever's tip; m, world frame).
  virtual Eigen::Vector3d point() const = 0;

  /// Arm and fingers at their start configuration (fingers open), each servoed joint moved by
  /// 0.05 * (u - 0.5) * its range with u ~ U[0, 1) from `rng` (Franka Kitchen's perturbation).
  void resetRobot(std::mt19937_64& rng);
  /// The task's one arm (robots().robot(0)).
  const Robot& robot() const { return robots_.robot(0); }
  Eigen::Isometry3d tcp() const { return robot().graspPose(*world_); }
  /// Expert action (9-D normalized joint velocities) towards tcp pose `goal` (world frame): for the
  /// arm, q* = inverse kinematics of `goal` started from the fixed joint configuration `seed` (rad;
  /// so q* is a smooth function of `goal` on one branch), then saturate((q* - q) / (vmax dt), gain)
  /// (direction kept, expert.h), q the measured joints; both fingers get `fingers` (kFingersOpen
  /// or kFingersClose).
  Eigen::VectorXd expertMove(const Eigen::Isometry3d& goal, double fingers, const Eigen::VectorXd& seed,
                             double gain) const;
  /// The frame of the joint `j` at value `q` (world): its parent link's current frame times the
  /// joint origin, turned (or moved) by q along the axis.
  Eigen::Isometry3d jointFrame(const Joint& j, double q) const;
  /// Finger actions of the experts: full speed open, full speed closed (a closed finger keeps
  /// squeezing: its target stays at the closed end of its range).
  static constexpr double kFingersOpen = 1.0;
  static constexpr double kFingersClose = -1.0;

  Joint joint(const std::string& body, const std::string& link) const;

  const JointVelocityController* controller_ = nullptr;  ///< the arm's controller (owned by robots_)
  std::vector<Joint> joints_;  ///< every articulated kitchen joint, reported in objectState
  Joint interest_;             ///< the task's joint of interest
  double goal_ = 0;            ///< its goal (rad or m)
  int kettle_ = -1;            ///< body index of the kettle
  Eigen::Isometry3d kettle_start_;  ///< the kettle's pose at the start (world)
  Eigen::VectorXd home_;       ///< start arm joints (rad) before the seeded perturbation
};

}  // namespace mb
