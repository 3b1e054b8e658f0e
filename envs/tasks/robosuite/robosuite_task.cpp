#include "envs/tasks/robosuite/robosuite_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"

namespace mb {

Camera roboSuiteAgentView() {
  // robosuite's table arena: pos (0.5, 0, 1.35), quat wxyz (0.653, 0.271, 0.271, 0.653), which
  // looks along (-0.708, 0, -0.706) (44.9 degrees down, no roll) at the table centre; fovy unset,
  // so MuJoCo's 45 degrees (docs/validity.md, "Cameras").
  Camera c;
  c.name = "agentview";
  c.eye = Eigen::Vector3d(0.5, 0.0, 1.35);
  c.target = c.eye + 0.78 * Eigen::Vector3d(-0.708, 0.0, -0.706);  // (-0.052, 0, 0.799): the table top
  c.fovy_deg = 45;
  return c;
}

RoboSuiteTask::RoboSuiteTask(const std::string& id, int horizon) {
  info_.id = id;
  info_.suite = "robosuite";
  info_.robot = "panda";
  info_.horizon = horizon;
  info_.action_repeat = 2;
  info_.action_dim = 7;
  info_.success_steps = 5;
  info_.env_step_seconds = 0.05;
  info_.revision = 2;  // 2: agentview at robosuite's pose, continuous proprio and object state, clonable expert
  building_ = std::make_shared<Scene>();
  building_->timestep = 0.0025;
  addAssetBody(*building_, "table", "objects/table_robosuite.urdf", poseXYZYaw(0, 0, kTableTop), true, 1.0);
  RobotConfig rc;
  rc.name = "panda";
  rc.urdf = assetPath("robots/panda.urdf");
  rc.base_pose = poseXYZYaw(-0.56, 0, 0.912);
  rc.home.resize(7);
  rc.home << 0, M_PI / 16, 0, -M_PI / 2 - M_PI / 3, 0, M_PI - 0.2, M_PI / 4;  // robosuite's Panda start
  robot_ = std::make_unique<Robot>(*building_, rc);
  Workspace ws;
  ws.low = Eigen::Vector3d(-0.45, -0.4, kTableTop + 0.005);
  ws.high = Eigen::Vector3d(0.4, 0.4, kTableTop + 0.6);
  controller_ = std::make_unique<OscPoseController>(*robot_, ws);
}

void RoboSuiteTask::finalizeRoboSuite(std::vector<Camera> cameras) { finalize(building_, std::move(cameras)); }

void RoboSuiteTask::resetRobot() { robot_->resetArm(*world_, robot_->config().home); }

void RoboSuiteTask::applyAction(const Eigen::VectorXd& a) { controller_->apply(*world_, a.head<7>()); }

Eigen::VectorXd RoboSuiteTask::proprio() const {
  const Eigen::Isometry3d t = tcp();
  // The orientation as the rotation matrix's first two columns: continuous, unlike a quaternion,
  // whose sign flips when the gripper points down (w near 0).
  Eigen::VectorXd p(10);
  p.head<3>() = t.translation();
  p.segment<3>(3) = t.linear().col(0);
  p.segment<3>(6) = t.linear().col(1);
  p[9] = robot_->gripperOpening(*world_);
  return p;
}

std::vector<Eigen::Vector3d> RoboSuiteTask::markerPoints() const { return {tcp().translation()}; }

Eigen::VectorXd RoboSuiteTask::expertMove(const Eigen::Vector3d& position, const Eigen::Vector3d& rotation,
                                          double gain, double grip, double max_speed) const {
  Eigen::VectorXd a(7);
  a.head<3>() = saturate<Eigen::Vector3d>((position - tcp().translation()) / 0.05, gain, max_speed);
  a.segment<3>(3) = saturate<Eigen::Vector3d>(rotation / 0.5, gain);
  a[6] = grip;
  return a;
}

}  // namespace mb
