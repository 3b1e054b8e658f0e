#include "envs/tasks/metaworld/metaworld_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"

#include <stdexcept>

namespace mb {

Eigen::Matrix3d MetaWorldTask::downward(bool fingers_along_y) {
  Eigen::Matrix3d r;  // the tcp's y axis is the fingers' direction, its z axis the approach
  if (fingers_along_y) {
    r.col(0) = Eigen::Vector3d(-1, 0, 0);
    r.col(1) = Eigen::Vector3d(0, 1, 0);
  } else {
    r.col(0) = Eigen::Vector3d(0, 1, 0);
    r.col(1) = Eigen::Vector3d(1, 0, 0);
  }
  r.col(2) = Eigen::Vector3d(0, 0, -1);
  return r;
}

Camera metaWorldCorner(const std::string& name) {
  // Meta-World's xyz_base.xml: corner at (-1.1, -0.4, 0.6), xyaxes (-1, 1, 0; -0.2, -0.2, -1), which
  // looks along (0.680, 0.680, -0.272); fovy unset, so MuJoCo's 45 degrees. Meta-World's image up
  // is world-down (its frames come out upside down); this one is drawn upright (docs/validity.md).
  Camera c;
  c.name = name;
  c.eye = Eigen::Vector3d(-1.1, -0.4, 0.6);
  c.target = c.eye + 1.5 * Eigen::Vector3d(0.680, 0.680, -0.272);  // (-0.08, 0.62, 0.19): above the table centre
  c.fovy_deg = 45;
  return c;
}

Camera metaWorldCorner3(const std::string& name) {
  // Meta-World's xyz_base.xml: corner3 at (0.9, 0, 1.5), euler (3.5, 2.7, 1.0), fovy 45, which looks
  // along (-0.427, 0.317, -0.847) (docs/metaworld.md). Drawn upright (world z up), like corner.
  Camera c;
  c.name = name;
  c.eye = Eigen::Vector3d(0.9, 0, 1.5);
  c.target = c.eye + 1.5 * Eigen::Vector3d(-0.427, 0.317, -0.847);  // (0.26, 0.48, 0.23)
  c.fovy_deg = 45;
  return c;
}

MetaWorldTask::MetaWorldTask(const std::string& id, int horizon) : MetaWorldTask(id, horizon, downward()) {}

MetaWorldTask::MetaWorldTask(const std::string& id, int horizon, const Eigen::Matrix3d& hand_orientation)
    : hand_orientation_(hand_orientation) {
  info_.id = id;
  info_.suite = "metaworld";
  info_.robot = "sawyer";
  info_.horizon = horizon;
  info_.action_repeat = 2;
  info_.action_dim = 4;
  info_.success_steps = 10;
  info_.env_step_seconds = 0.0125;
  info_.revision = 2;  // 2: corner camera at Meta-World's pose
  building_ = std::make_shared<Scene>();
  building_->timestep = 0.0025;
  addAssetBody(*building_, "table", "objects/table_metaworld.urdf", poseXYZYaw(0, 0.6, 0), true, 1.0);
  RobotConfig rc;
  rc.name = "sawyer";
  rc.urdf = assetPath("robots/sawyer.urdf");
  rc.base_pose = poseXYZYaw(0, 0, 0, M_PI / 2);  // the arm's +x faces the table (world +y)
  rc.home.resize(7);
  rc.home << 0, -1.18, 0, 2.18, 0, 0.57, 3.3161;  // Sawyer's neutral pose, refined by IK below
  robot_ = std::make_unique<Robot>(*building_, rc);
  Workspace ws;
  ws.low = Eigen::Vector3d(-0.525, 0.348, -0.0525);
  ws.high = Eigen::Vector3d(0.525, 1.025, 0.7);
  controller_ = std::make_unique<EndEffectorDeltaController>(*robot_, ws, 0.01, hand_orientation_);
}

void MetaWorldTask::finalizeMetaWorld(std::vector<Camera> cameras) {
  finalize(building_, std::move(cameras));
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = hand_orientation_;
  target.translation() = hand_init_;
  IkOptions o;
  o.iterations = 300;
  home_ = solveIk(robot_->chain(), robot_->config().base_pose.inverse() * target, robot_->config().home, true, o);
  const Eigen::Vector3d reached = (robot_->config().base_pose * robot_->chain().forward(home_)).translation();
  if ((reached - hand_init_).norm() > 1e-3)
    throw std::runtime_error(info_.id + ": the arm cannot reach its start position");
}

void MetaWorldTask::resetRobot() { robot_->resetArm(*world_, home_); }

void MetaWorldTask::applyAction(const Eigen::VectorXd& a) { controller_->apply(*world_, a.head<4>()); }

Eigen::VectorXd MetaWorldTask::proprio() const {
  Eigen::VectorXd p(11);
  p.head<3>() = hand();
  p[3] = robot_->gripperOpening(*world_);
  p.tail<7>() = robot_->armPositions(*world_);
  return p;
}

std::vector<Eigen::Vector3d> MetaWorldTask::markerPoints() const { return {hand()}; }

Eigen::VectorXd MetaWorldTask::expertMove(const Eigen::Vector3d& waypoint, double gain, double grip) const {
  Eigen::VectorXd a(4);
  a.head<3>() = moveToward(hand(), waypoint, gain);
  a[3] = grip;
  return a;
}

}  // namespace mb
