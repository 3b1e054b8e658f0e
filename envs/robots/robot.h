#pragma once
// A 7-DoF arm with the project's two-finger gripper, placed in a Scene: keeps the indices of its
// body, joints and actuators, and offers the few kinematic queries and commands tasks need.

#include "envs/physics/scene.h"
#include "envs/physics/world.h"
#include "envs/robots/kinematic_chain.h"

#include <memory>
#include <string>
#include <vector>

namespace mb {

/// How to put an arm into a scene.
struct RobotConfig {
  std::string name = "robot";          ///< body name in the Scene
  std::string urdf;                    ///< path of the URDF file
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< base link frame in the world frame
  Eigen::VectorXd home;                ///< arm joint positions at reset (rad), size 7
  double finger_force = 70;            ///< force limit of each finger servo (N)
  double arm_force_scale = 1.0;        ///< multiplies the URDF effort limits of the arm servos
};

class Robot {
 public:
  /// Loads the URDF, appends the arm to `scene` (actuators on the 7 arm joints, then the two
  /// fingers; link roles: gripper_base and its descendants EndEffector, the rest Robot).
  /// Throws std::runtime_error naming the URDF if it lacks the gripper links.
  Robot(Scene& scene, const RobotConfig& config);

  int body() const { return body_; }
  const KinematicChain& chain() const { return *chain_; }
  const RobotConfig& config() const { return config_; }
  int tcpLink() const { return tcp_link_; }
  /// BodyModel link indices of the end-effector links (gripper_base, fingers, tcp).
  const std::vector<int>& endEffectorLinks() const { return ee_links_; }

  /// Tool center point (between the fingertip pads) in the world frame; its z axis points out of
  /// the gripper along the approach direction.
  Eigen::Isometry3d tcpPose(const World& world) const;
  /// Measured arm joint positions (rad).
  Eigen::VectorXd armPositions(const World& world) const;
  /// Current arm servo targets (rad).
  Eigen::VectorXd armTargets(const World& world) const;
  /// Gap between the fingertip pads (m): 0 closed, 0.08 fully open.
  double gripperOpening(const World& world) const;
  /// Finger joint positions (m each, 0..0.04).
  Eigen::Vector2d fingerPositions(const World& world) const;

  /// Puts the arm at `q` at rest with its servos holding it, fingers open (for resets).
  void resetArm(World& world, const Eigen::VectorXd& q) const;
  /// Arm servo targets (rad).
  void commandArm(World& world, const Eigen::VectorXd& q) const;
  /// Finger servo target (m per finger, 0 closed .. 0.04 open).
  void commandFingers(World& world, double per_finger) const;
  /// Joint positions that put the tcp at `target` (world frame), starting from the current servo
  /// targets; with `orientation` false only the position is matched.
  Eigen::VectorXd inverseKinematics(const World& world, const Eigen::Isometry3d& target, bool orientation,
                                    const IkOptions& options = {}) const;

  static constexpr double kFingerTravel = 0.04;  ///< m per finger

 private:
  RobotConfig config_;
  std::shared_ptr<const BodyModel> model_;
  std::unique_ptr<KinematicChain> chain_;
  int body_ = -1;
  int tcp_link_ = -1;
  std::vector<int> ee_links_;
  std::vector<int> finger_links_;
};

}  // namespace mb
