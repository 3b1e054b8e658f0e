#include "envs/tasks/kitchen/kitchen_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/samplers.h"

namespace mb {

namespace {

Camera kitchenCamera(const std::string& name) {
  Camera c;
  c.name = name;
  c.fovy_deg = 50;
  if (name == "left_cap2") {
    c.eye = Eigen::Vector3d(0.35, -0.55, 0.85);
    c.target = Eigen::Vector3d(-0.45, 0.55, 0.15);
  } else {  // right_cap2
    c.eye = Eigen::Vector3d(-0.35, -0.55, 0.85);
    c.target = Eigen::Vector3d(0.35, 0.6, 0.35);
  }
  return c;
}

}  // namespace

KitchenTask::KitchenTask(const std::string& id, int horizon, const std::vector<std::string>& cameras) {
  info_.id = id;
  info_.suite = "kitchen";
  info_.robot = "panda";
  info_.horizon = horizon;
  info_.action_repeat = 1;
  info_.action_dim = 9;
  info_.success_steps = 5;
  info_.env_step_seconds = 0.08;
  info_.cameras = cameras;
  auto scene = std::make_shared<Scene>();
  scene->timestep = 0.0025;
  // The kitchen before the robot (base at the world origin, facing +y); see docs/tasks.md.
  addAssetBody(*scene, "counter", "objects/kitchen_counter.urdf", poseXYZYaw(0, 0.75, 0), true);
  addAssetBody(*scene, "burners", "objects/kitchen_burners.urdf", poseXYZYaw(0.05, 0.62, 0), true);
  addAssetBody(*scene, "light", "objects/kitchen_light.urdf", poseXYZYaw(-0.25, 0.72, 0.25), true);
  addAssetBody(*scene, "slide_cabinet", "objects/kitchen_slide_cabinet.urdf", poseXYZYaw(0.3, 0.72, 0.55), true);
  addAssetBody(*scene, "hinge_cabinet", "objects/kitchen_hinge_cabinet.urdf", poseXYZYaw(-0.45, 0.72, 0.55), true);
  addAssetBody(*scene, "microwave", "objects/kitchen_microwave.urdf", poseXYZYaw(-0.55, 0.42, 0), true);
  addAssetBody(*scene, "kettle", "objects/kitchen_kettle.urdf", poseXYZYaw(-0.1, 0.45, 0.0), false);
  RobotConfig rc;
  rc.name = "panda";
  rc.urdf = assetPath("robots/panda.urdf");
  rc.base_pose = poseXYZYaw(0, 0, 0, M_PI / 2);
  rc.home.resize(7);
  rc.home << 0, -0.3, 0, -2.2, 0, 2.0, M_PI / 4;
  robot_ = std::make_unique<Robot>(*scene, rc);
  controller_ = std::make_unique<JointPositionController>(*robot_);
  std::vector<Camera> cams;
  for (const auto& name : {"left_cap2", "right_cap2"}) cams.push_back(kitchenCamera(name));
  finalize(scene, cams);
  for (size_t b = 0; b < scene_->bodies.size(); ++b) {
    if (static_cast<int>(b) == robot_->body()) continue;
    const BodyModel& m = *scene_->bodies[b].model;
    for (size_t l = 1; l < m.links.size(); ++l)
      if (m.links[l].movable()) joints_.push_back({int(b), int(l), m.links[l].lower, m.links[l].upper});
  }
}

KitchenTask::Joint KitchenTask::joint(const std::string& body, const std::string& link) const {
  const int b = scene_->bodyIndex(body);
  const int l = scene_->bodies[b].model->linkIndex(link);
  const LinkModel& lm = scene_->bodies[b].model->links[l];
  return {b, l, lm.lower, lm.upper};
}

void KitchenTask::resetRobot(std::mt19937_64& rng) {
  Eigen::VectorXd q = robot_->config().home;
  for (int i = 0; i < 7; ++i) q[i] += sampleUniform(rng, -0.05, 0.05);
  robot_->resetArm(*world_, q);
}

void KitchenTask::applyAction(const Eigen::VectorXd& a) { controller_->apply(*world_, a.head<9>()); }

Eigen::VectorXd KitchenTask::proprio() const {
  Eigen::VectorXd p(9);
  p.head<7>() = robot_->armPositions(*world_);
  p.tail<2>() = robot_->fingerPositions(*world_);
  return p;
}

Eigen::VectorXd KitchenTask::objectState() const {
  Eigen::VectorXd s(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) s[i] = joints_[i].value(*world_);
  return s;
}

std::vector<Eigen::Vector3d> KitchenTask::markerPoints() const { return {tcp().translation()}; }

Eigen::VectorXd KitchenTask::expertMove(const Eigen::Isometry3d& goal, double finger, double max_step,
                                        double max_turn) const {
  const Eigen::Isometry3d t = tcp();
  Eigen::Isometry3d next = goal;
  const Eigen::Vector3d d = goal.translation() - t.translation();
  if (d.norm() > max_step) next.translation() = t.translation() + d * (max_step / d.norm());
  const Eigen::Quaterniond q0(t.linear()), q1(goal.linear());
  const double angle = q0.angularDistance(q1);
  if (angle > max_turn) next.linear() = q0.slerp(max_turn / angle, q1).toRotationMatrix();
  IkOptions o;
  o.iterations = 50;
  const Eigen::VectorXd q = robot_->inverseKinematics(*world_, next, true, o);
  return controller_->normalize(q, finger);
}

}  // namespace mb
