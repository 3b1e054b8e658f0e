#pragma once
// What every RoboSuite style task shares: an arena (robosuite's table, or the empty floor of the
// two-arm tasks), one or more arms, each with its own operational-space pose controller (7-D per
// arm, side by side), 20 Hz control, action repeat 2.

#include "envs/controllers/osc_pose_controller.h"
#include "envs/robots/robot.h"
#include "envs/tasks/task.h"

#include <memory>

namespace mb {

/// World z (m) of the surface of robosuite's table.
inline constexpr double kRoboSuiteTableTop = 0.8;

/// One arm of a RoboSuite style task: which robot, where, its start and its controller's box.
struct RoboSuiteArm {
  std::string name;             ///< body name in the scene (unique)
  std::string description;      ///< robot description file, relative to assets/ (docs/robots.md)
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  ///< base link frame (world)
  Eigen::VectorXd home;         ///< arm joints at reset (rad)
  Workspace workspace;          ///< box (world frame) bounding the arm's grasp-frame targets
};

/// robosuite's arenas: TableArena (the 0.8 m table with its top at z 0.8) or EmptyArena (nothing
/// but the floor, which the scene does not model).
enum class RoboSuiteArena { Table, Empty };

/// The single-arm robots robosuite's tasks are built with (docs/robots.md): the Panda-like arm
/// with the two-finger gripper, the Jaco-like arm with the three-finger hand.
enum class RoboSuiteRobot { Panda, Jaco };
/// The robot's name as task ids, body names and description files spell it ("panda", "jaco").
std::string roboSuiteRobotName(RoboSuiteRobot robot);
/// robosuite's arm at the end of the table: base at (-0.56, 0, 0.912) (the "table" offset
/// -0.16 - 0.8 / 2 and the mount height, the same for both robots), the robot's start joints
/// (robosuite's init_qpos), body named after the robot.
RoboSuiteArm armAtTable(RoboSuiteRobot robot);
/// armAtTable(RoboSuiteRobot::Panda): start joints (0, pi/16, 0, -pi/2 - pi/3, 0, pi - 0.2, pi/4).
RoboSuiteArm pandaAtTable();
/// robosuite's two-arm "opposed" configuration of two arms of `robot` (bodies NAME0, NAME1): arm i
/// at yaw theta_i (+pi/2, -pi/2), position Rz(theta_i) (-0.6, 0, 0) at height 0.912, facing each
/// other across the world origin; the robot's start joints.
std::vector<RoboSuiteArm> opposedArms(RoboSuiteRobot robot);
/// opposedArms(RoboSuiteRobot::Panda) (bodies "panda0", "panda1").
std::vector<RoboSuiteArm> opposedPandas();

class RoboSuiteTask : public Task {
 protected:
  /// Builds `arena`, then `arms` in action order (each with an OSC_POSE controller) into building_.
  RoboSuiteTask(const std::string& id, int horizon, RoboSuiteArena arena, const std::vector<RoboSuiteArm>& arms);
  void finalizeRoboSuite(std::vector<Camera> cameras);

  int substepsPerEnvStep() const override { return 20; }  // 20 x 2.5 ms = 50 ms (20 Hz control)
  /// Per arm: grasp-frame position (m, world), the grasp frame's x and y axes (world), the gap
  /// between the hand's pads (m, Robot::gripperGap): 10 entries per arm, side by side.
  Eigen::VectorXd proprio() const override;
  /// Every arm at its home, hands open.
  void resetRobot();
  /// Grasp frame of arm `arm` (world frame).
  Eigen::Isometry3d tcp(int arm = 0) const { return robots_.robot(arm).graspPose(*world_); }
  /// Gap (m) between the pads of arm `arm`'s hand (Robot::gripperGap).
  double gripperGap(int arm = 0) const { return robots_.robot(arm).gripperGap(*world_); }
  /// Expert action (7-D) of arm `arm`: grasp frame towards `position` (m, world frame) and turned
  /// by `rotation` (axis-angle, rad, world frame), each proportional with gain `gain` and saturated
  /// with its direction kept (translation at `max_speed`, a fraction of the largest step), gripper
  /// effort `grip`.
  Eigen::VectorXd expertMove(const Eigen::Vector3d& position, const Eigen::Vector3d& rotation, double gain,
                             double grip, double max_speed = 1.0, int arm = 0) const;

  static constexpr double kTableTop = kRoboSuiteTableTop;  ///< m, world z of the table surface
  std::shared_ptr<Scene> building_;
};

/// A camera named 'agentview' at `eye` (world frame, m) looking along the unit vector `direction`
/// at the point `distance` m along it, with MuJoCo's default fovy of 45 degrees, as robosuite's
/// arenas and task overrides place theirs.
Camera roboSuiteAgentView(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, double distance);
/// RoboSuite's 'agentview' style camera: in front of the table, facing the robot (world frame).
Camera roboSuiteAgentView();
/// The two-arm tasks' agentview (robosuite's TwoArmPegInHole override): pos (1.0666, 0, 2.0563),
/// looking along (-0.708, 0, -0.706) at the space between the opposed arms, fovy 45 (world frame).
Camera roboSuiteTwoArmAgentView();

}  // namespace mb
