#include "envs/tasks/robosuite/robosuite_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/parts.h"

namespace mb {

Camera roboSuiteAgentView() {
  Camera c;
  c.name = "agentview";
  c.eye = Eigen::Vector3d(0.5, 0.0, 1.35);  // robosuite's agentview position
  c.target = Eigen::Vector3d(-0.25, 0.0, 0.93);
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
  Eigen::VectorXd p(15);
  p.head<3>() = t.translation();
  p.segment<4>(3) = Eigen::Quaterniond(t.linear()).coeffs();
  p[7] = robot_->gripperOpening(*world_);
  p.tail<7>() = robot_->armPositions(*world_);
  return p;
}

std::vector<Eigen::Vector3d> RoboSuiteTask::markerPoints() const { return {tcp().translation()}; }

Eigen::VectorXd RoboSuiteTask::expertMove(const Eigen::Isometry3d& goal, double gain, double grip,
                                          double max_speed) const {
  const Eigen::Isometry3d t = tcp();
  Eigen::VectorXd a(7);
  a.head<3>() = (gain * (goal.translation() - t.translation()) / 0.05).cwiseMax(-max_speed).cwiseMin(max_speed);
  const Eigen::AngleAxisd err(goal.linear() * t.linear().transpose());
  a.segment<3>(3) = (gain * err.angle() * err.axis() / 0.5).cwiseMax(-1.0).cwiseMin(1.0);
  a[6] = grip;
  return a;
}

}  // namespace mb
