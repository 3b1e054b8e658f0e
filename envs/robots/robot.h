#pragma once
// An arm with a hand, placed in a Scene, as its description file says (robot_description.h,
// docs/robots.md): any number of arm joints (the chain from the base to the grasp frame) and of
// fingers. The robot is one body of the scene and owns its slice of the actuators: the arm's
// servos first (base to tip), then one per finger in description order.

#include "envs/physics/scene.h"
#include "envs/physics/world.h"
#include "envs/robots/kinematic_chain.h"
#include "envs/robots/robot_description.h"

#include <memory>
#include <string>
#include <vector>

namespace mb {

/// How to put a robot into a scene.
struct RobotConfig {
  std::string name = "robot";  ///< body name in the Scene (unique)
  std::string description;     ///< path of the robot description file (docs/robots.md)
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< base link frame in the world frame
  Eigen::VectorXd home;        ///< arm joint positions at reset (rad), one per arm joint
};

class Robot {
 public:
  /// Reads the description and its URDF and appends the robot to `scene` as one body: a position
  /// servo on each arm joint, then on each finger, with the URDF effort limits as force limits;
  /// link roles: the hand root and its descendants EndEffector, the rest Robot. Throws
  /// std::runtime_error naming the file if a named link is missing, a finger is not a movable
  /// joint of the hand or its open/closed values leave the joint's range, or `home` has the wrong size.
  Robot(Scene& scene, const RobotConfig& config);

  int body() const { return body_; }
  const KinematicChain& chain() const { return *chain_; }
  const RobotConfig& config() const { return config_; }
  const RobotDescription& description() const { return description_; }
  /// Number of arm joints (the chain from the base link to the grasp frame).
  int armSize() const { return chain_->size(); }
  /// Number of fingers (actuated finger joints) of the hand.
  int fingerCount() const { return static_cast<int>(finger_links_.size()); }
  /// Actuator index (BodySpec::actuators of body()) of arm joint k and of finger f.
  int armActuator(int k) const { return k; }
  int fingerActuator(int f) const { return armSize() + f; }
  /// BodyModel link index of the grasp frame.
  int graspLink() const { return grasp_link_; }
  /// BodyModel link indices of the end-effector links (the hand root and everything below it).
  const std::vector<int>& endEffectorLinks() const { return ee_links_; }

  /// The grasp frame in the world frame; its z axis points out of the hand along the approach.
  Eigen::Isometry3d graspPose(const World& world) const;
  /// Measured arm joint positions (rad).
  Eigen::VectorXd armPositions(const World& world) const;
  /// Current arm servo targets (rad).
  Eigen::VectorXd armTargets(const World& world) const;
  /// Measured finger joint positions (m or rad), in description order.
  Eigen::VectorXd fingerPositions(const World& world) const;
  /// Finger joint values of the open and of the closed hand (description order).
  const Eigen::VectorXd& fingersOpen() const { return fingers_open_; }
  const Eigen::VectorXd& fingersClosed() const { return fingers_closed_; }
  /// How far the hand is open: the sum over fingers of each joint's distance from its closed value
  /// towards open (joint units; for the two-finger gripper the gap between the pads in m, 0 closed,
  /// 0.08 fully open).
  double gripperOpening(const World& world) const;
  /// The gap (m) between the hand's opposed pads at the grasp frame: the description's gap table
  /// at gripperOpening (linear between its rows, held at its first and last), or the opening itself
  /// where the description has no table (the two-finger gripper's opening is its gap).
  double gripperGap(const World& world) const;
  /// The gripper effort (commandGripper) whose finger targets give the gap `gap` (m): the inverse
  /// of the gap table (or of the opening without one), every finger at the same fraction of its
  /// travel; clipped to [-1, 1].
  double effortForGap(double gap) const;

  /// Puts the arm at `q` at rest with its servos holding it, fingers open (for resets).
  void resetArm(World& world, const Eigen::VectorXd& q) const;
  /// Puts the fingers at `q` (description order) at rest with their servos holding them (for resets).
  void resetFingers(World& world, const Eigen::VectorXd& q) const;
  /// Arm servo targets (rad).
  void commandArm(World& world, const Eigen::VectorXd& q) const;
  /// Finger servo targets from a gripper effort in [-1, 1]: -1 open, +1 closed, linear between
  /// (target = closed + (open - closed) * (1 - effort) / 2 for each finger).
  void commandGripper(World& world, double effort) const;
  /// Joint positions that put the grasp frame at `target` (world frame), starting from the current
  /// servo targets; with `orientation` false only the position is matched.
  Eigen::VectorXd inverseKinematics(const World& world, const Eigen::Isometry3d& target, bool orientation,
                                    const IkOptions& options = {}) const;

 private:
  RobotConfig config_;
  RobotDescription description_;
  std::shared_ptr<const BodyModel> model_;
  std::unique_ptr<KinematicChain> chain_;
  int body_ = -1;
  int grasp_link_ = -1;
  std::vector<int> ee_links_;
  std::vector<int> finger_links_;
  Eigen::VectorXd fingers_open_, fingers_closed_;
};

}  // namespace mb
