#include "envs/tasks/robosuite/robosuite_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"

#include <filesystem>

namespace mb {

Camera roboSuiteAgentView(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, double distance) {
  Camera c;
  c.name = "agentview";
  c.eye = eye;
  c.target = eye + distance * direction;
  c.fovy_deg = 45;
  return c;
}

Camera roboSuiteAgentView() {
  // robosuite's table arena: pos (0.5, 0, 1.35), quat wxyz (0.653, 0.271, 0.271, 0.653), which
  // looks along (-0.708, 0, -0.706) (44.9 degrees down, no roll) at the table centre; fovy unset,
  // so MuJoCo's 45 degrees (docs/validity.md, "Cameras"). Target (-0.052, 0, 0.799): the table top.
  return roboSuiteAgentView(Eigen::Vector3d(0.5, 0.0, 1.35), Eigen::Vector3d(-0.708, 0.0, -0.706), 0.78);
}

Camera roboSuiteTwoArmAgentView() {
  // two_arm_peg_in_hole.py's override: pos (1.0666, 0, 2.0563), quat wxyz (0.653, 0.271, 0.271,
  // 0.653), the table arena's direction. Target (0.004, 0, 0.997): between the hands.
  return roboSuiteAgentView(Eigen::Vector3d(1.0666, 0.0, 2.0563), Eigen::Vector3d(-0.708, 0.0, -0.706), 1.5);
}

namespace {

/// robosuite's start joints (init_qpos of panda_robot.py and jaco_robot.py).
Eigen::VectorXd homeOf(RoboSuiteRobot robot) {
  Eigen::VectorXd q(7);
  if (robot == RoboSuiteRobot::Panda)
    q << 0, M_PI / 16, 0, -M_PI / 2 - M_PI / 3, 0, M_PI - 0.2, M_PI / 4;
  else
    q << 3.192, 3.680, -0.000, 1.170, 0.050, 3.760, 3.142;
  return q;
}

}  // namespace

std::string roboSuiteRobotName(RoboSuiteRobot robot) { return robot == RoboSuiteRobot::Panda ? "panda" : "jaco"; }

RoboSuiteArm pandaAtTable() { return armAtTable(RoboSuiteRobot::Panda); }

std::vector<RoboSuiteArm> opposedPandas() { return opposedArms(RoboSuiteRobot::Panda); }

RoboSuiteArm armAtTable(RoboSuiteRobot robot) {
  RoboSuiteArm a;
  a.name = roboSuiteRobotName(robot);
  a.description = "robots/" + a.name + ".yaml";
  a.base_pose = poseXYZYaw(-0.56, 0, 0.912);
  a.home = homeOf(robot);
  a.workspace.low = Eigen::Vector3d(-0.45, -0.4, kRoboSuiteTableTop + 0.005);
  a.workspace.high = Eigen::Vector3d(0.4, 0.4, kRoboSuiteTableTop + 0.6);
  return a;
}

std::vector<RoboSuiteArm> opposedArms(RoboSuiteRobot robot) {
  std::vector<RoboSuiteArm> arms;
  for (int i = 0; i < 2; ++i) {
    const double yaw = i == 0 ? M_PI / 2 : -M_PI / 2;
    const Eigen::Vector2d xy = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(-0.6, 0);
    RoboSuiteArm a;
    a.name = roboSuiteRobotName(robot) + std::to_string(i);
    a.description = "robots/" + roboSuiteRobotName(robot) + ".yaml";
    a.base_pose = poseXYZYaw(xy.x(), xy.y(), 0.912, yaw);
    a.home = homeOf(robot);
    // The space between the two bases, from 0.2 m below to 0.7 m above their height.
    a.workspace.low = Eigen::Vector3d(-0.5, -0.5, 0.712);
    a.workspace.high = Eigen::Vector3d(0.5, 0.5, 1.612);
    arms.push_back(a);
  }
  return arms;
}

RoboSuiteTask::RoboSuiteTask(const std::string& id, int horizon, RoboSuiteArena arena,
                             const std::vector<RoboSuiteArm>& arms) {
  info_.id = id;
  info_.suite = "robosuite";
  for (const RoboSuiteArm& a : arms) info_.robot += (info_.robot.empty() ? "" : ",") + std::filesystem::path(a.description).stem().string();
  info_.horizon = horizon;
  info_.action_repeat = 2;
  info_.success_steps = 5;
  info_.env_step_seconds = 0.05;
  info_.revision = 2;  // 2: agentview at robosuite's pose, continuous proprio and object state, clonable expert
  building_ = std::make_shared<Scene>();
  building_->timestep = 0.0025;
  if (arena == RoboSuiteArena::Table)
    addAssetBody(*building_, "table", "objects/table_robosuite.urdf", poseXYZYaw(0, 0, kTableTop), true, 1.0);
  for (const RoboSuiteArm& a : arms) {
    RobotConfig rc;
    rc.name = a.name;
    rc.description = assetPath(a.description);
    rc.base_pose = a.base_pose;
    rc.home = a.home;
    robots_.add(*building_, rc, [&](const Robot& r) { return std::make_unique<OscPoseController>(r, a.workspace); });
  }
}

void RoboSuiteTask::finalizeRoboSuite(std::vector<Camera> cameras) { finalize(building_, std::move(cameras)); }

void RoboSuiteTask::resetRobot() {
  for (int i = 0; i < robots_.size(); ++i) robots_.robot(i).resetArm(*world_, robots_.robot(i).config().home);
}

Eigen::VectorXd RoboSuiteTask::proprio() const {
  return robots_.compose([&](int i) {
    const Eigen::Isometry3d t = tcp(i);
    // The orientation as the rotation matrix's first two columns: continuous, unlike a quaternion,
    // whose sign flips when the gripper points down (w near 0).
    Eigen::VectorXd p(10);
    p.head<3>() = t.translation();
    p.segment<3>(3) = t.linear().col(0);
    p.segment<3>(6) = t.linear().col(1);
    p[9] = robots_.robot(i).gripperGap(*world_);
    return p;
  });
}

Eigen::VectorXd RoboSuiteTask::expertMove(const Eigen::Vector3d& position, const Eigen::Vector3d& rotation,
                                          double gain, double grip, double max_speed, int arm) const {
  Eigen::VectorXd a(7);
  a.head<3>() = saturate<Eigen::Vector3d>((position - tcp(arm).translation()) / 0.05, gain, max_speed);
  a.segment<3>(3) = saturate<Eigen::Vector3d>(rotation / 0.5, gain);
  a[6] = grip;
  return a;
}

}  // namespace mb
