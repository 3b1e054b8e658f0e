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
  info_.success_steps = 10;
  info_.env_step_seconds = 0.0125;
  info_.revision = 2;  // 2: corner camera at Meta-World's pose
  building_ = std::make_shared<Scene>();
  building_->timestep = 0.0025;
  addAssetBody(*building_, "table", "objects/table_metaworld.urdf", poseXYZYaw(0, 0.6, 0), true, 1.0);
  RobotConfig rc;
  rc.name = "sawyer";
  rc.description = assetPath("robots/sawyer.yaml");
  rc.base_pose = poseXYZYaw(0, 0, 0, M_PI / 2);  // the arm's +x faces the table (world +y)
  rc.home.resize(7);
  rc.home << 0, -1.18, 0, 2.18, 0, 0.57, 3.3161;  // Sawyer's neutral pose, refined by IK below
  Workspace ws;
  ws.low = Eigen::Vector3d(-0.525, 0.348, -0.0525);
  ws.high = Eigen::Vector3d(0.525, 1.025, 0.7);
  robots_.add(*building_, rc, [&](const Robot& r) {
    return std::make_unique<EndEffectorDeltaController>(r, ws, 0.01, hand_orientation_);
  });
}

void MetaWorldTask::finalizeMetaWorld(std::vector<Camera> cameras) {
  finalize(building_, std::move(cameras));
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = hand_orientation_;
  target.translation() = hand_init_;
  IkOptions o;
  o.iterations = 300;
  const Robot& arm = robot();
  home_ = solveIk(arm.chain(), arm.config().base_pose.inverse() * target, arm.config().home, true, o);
  const Eigen::Vector3d reached = (arm.config().base_pose * arm.chain().forward(home_)).translation();
  if ((reached - hand_init_).norm() > 1e-3)
    throw std::runtime_error(info_.id + ": the arm cannot reach its start position");
}

void MetaWorldTask::resetRobot() { robot().resetArm(*world_, home_); }

Eigen::VectorXd MetaWorldTask::proprio() const {
  return robots_.compose([&](int i) {
    const Robot& r = robots_.robot(i);
    const Eigen::VectorXd q = r.armPositions(*world_);
    Eigen::VectorXd p(4 + q.size());
    p.head<3>() = r.graspPose(*world_).translation();
    p[3] = r.gripperOpening(*world_);
    p.tail(q.size()) = q;
    return p;
  });
}

Eigen::VectorXd MetaWorldTask::expertMove(const Eigen::Vector3d& waypoint, double gain, double grip) const {
  Eigen::VectorXd a(4);
  a.head<3>() = moveToward(hand(), waypoint, gain);
  a[3] = grip;
  return a;
}

}  // namespace mb
