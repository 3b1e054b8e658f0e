#include "envs/tasks/kitchen/kitchen_task.h"

#include "envs/physics/asset_path.h"
#include "envs/tasks/expert.h"
#include "envs/tasks/kitchen/kitchen_scene.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/predicates.h"
#include "envs/tasks/samplers.h"

#include <algorithm>

namespace mb {

namespace {

// Franka Kitchen's cameras relative to the robot base (world axes; docs/kitchen.md): left_cap2
// looks at knob1's body, right_cap2 at the microwave body's origin, as in the original.
Camera kitchenCamera(const std::string& name) {
  Camera c;
  c.name = name;
  c.fovy_deg = 39.8;
  if (name == "left_cap2") {
    c.eye = Eigen::Vector3d(-1.4, -1.0, 0.0);
    c.target = Eigen::Vector3d(-0.133, 0.678, 0.426);
  } else {  // right_cap2
    c.eye = Eigen::Vector3d(1.3, -0.7, 1.6);
    c.target = Eigen::Vector3d(-0.85, 0.725, -0.2);
  }
  return c;
}

}  // namespace

KitchenTask::KitchenTask(const std::string& id, const std::string& camera, const std::string& body,
                         const std::string& link, double goal) {
  info_.id = id;
  info_.suite = "kitchen";
  info_.robot = "panda";
  info_.horizon = 50;
  info_.action_repeat = 1;
  info_.success_steps = 5;
  info_.env_step_seconds = 0.08;
  // 6: the shared kitchen at the original's layout, the original's success rule over every
  // articulation; 7: the wall cabinets moved within the arm's reach, knob friction 0.15 N m
  // (docs/kitchen.md); 8: the arm's gravity compensated, 10 solver iterations.
  info_.revision = 8;
  info_.cameras = {camera};
  auto scene = std::make_shared<Scene>();
  scene->timestep = 0.008;
  addKitchen(*scene);
  RobotConfig rc;
  rc.name = "panda";
  rc.description = assetPath("robots/panda.yaml");
  rc.base_pose = poseXYZYaw(0, 0, 0, M_PI / 2);
  rc.home.resize(7);
  rc.home << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;  // Panda's ready pose, the IK seed below
  const Robot& arm = robots_.add(*scene, rc, [&](const Robot& r) {
    return std::make_unique<JointVelocityController>(*scene, r.body(), info_.env_step_seconds);
  });
  controller_ = static_cast<const JointVelocityController*>(&robots_.controller(0));
  // The arm's weight cancelled as Franka's own controller does, so that 10 solver iterations
  // (Bullet's default) hold it as well as 20 did without (docs/kitchen.md, "Speed").
  scene->bodies[arm.body()].gravity_compensation = true;
  scene->solver_iterations = 10;
  // Start: tcp 0.3 m above the counter in front of the stove, gripper pointing down.
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // base frame
  start.translation() = Eigen::Vector3d(0.4, 0.0, 0.3);                                       // base frame
  IkOptions o;
  o.iterations = 300;
  home_ = solveIk(arm.chain(), start, rc.home, true, o);
  std::vector<Camera> cams;
  for (const auto& name : {"left_cap2", "right_cap2"}) cams.push_back(kitchenCamera(name));
  finalize(scene, cams);
  for (size_t b = 0; b < scene_->bodies.size(); ++b) {
    if (static_cast<int>(b) == robot().body()) continue;
    const BodyModel& m = *scene_->bodies[b].model;
    for (size_t l = 1; l < m.links.size(); ++l)
      if (m.links[l].movable()) joints_.push_back({int(b), int(l), m.links[l].lower, m.links[l].upper});
  }
  interest_ = joint(body, link);
  goal_ = goal;
  kettle_ = scene_->bodyIndex("kettle");
  kettle_start_ = world_->linkPose(kettle_, 0);
}

KitchenTask::Joint KitchenTask::joint(const std::string& body, const std::string& link) const {
  const int b = scene_->bodyIndex(body);
  const int l = scene_->bodies[b].model->linkIndex(link);
  const LinkModel& lm = scene_->bodies[b].model->links[l];
  return {b, l, lm.lower, lm.upper};
}

void KitchenTask::resetRobot(std::mt19937_64& rng) {
  const Robot& arm = robot();
  const BodySpec& spec = scene_->bodies[arm.body()];
  const int n = arm.armSize(), fingers = arm.fingerCount();
  Eigen::VectorXd q(n + fingers);
  q << home_, arm.fingersOpen();
  for (int k = 0; k < n + fingers; ++k) {  // the body's servos: arm joints, then fingers
    const LinkModel& l = spec.model->links[spec.actuators[k].link];
    q[k] = std::clamp(q[k] + 0.05 * (l.upper - l.lower) * sampleUniform(rng, -0.5, 0.5), l.lower, l.upper);
  }
  arm.resetArm(*world_, q.head(n));
  arm.resetFingers(*world_, q.tail(fingers));
}

Eigen::VectorXd KitchenTask::proprio() const {
  return robots_.compose([&](int i) {
    const Robot& r = robots_.robot(i);
    Eigen::VectorXd p(r.armSize() + r.fingerCount());
    p << r.armPositions(*world_), r.fingerPositions(*world_);
    return p;
  });
}

Eigen::VectorXd KitchenTask::objectState() const {
  Eigen::VectorXd s(joints_.size() + 3);
  for (size_t i = 0; i < joints_.size(); ++i) s[i] = joints_[i].value(*world_);
  s.tail<3>() = point() - tcp().translation();
  return s;
}

bool KitchenTask::successPredicate() const {
  for (const Joint& j : joints_) {
    const bool mine = j.body == interest_.body && j.link == interest_.link;
    if (!jointNearGoal(j.value(*world_), mine ? goal_ : 0.0, j.lower, j.upper, 0.15)) return false;
  }
  const Eigen::Isometry3d k = world_->linkPose(kettle_, 0);
  const Eigen::Vector3d moved = k.translation() - kettle_start_.translation();
  const double turned = Eigen::AngleAxisd(kettle_start_.linear().transpose() * k.linear()).angle();
  return moved.cwiseAbs().maxCoeff() < 0.45 && turned < 0.942;
}

Eigen::Isometry3d KitchenTask::jointFrame(const Joint& j, double q) const {
  const LinkModel& l = scene_->bodies[j.body].model->links[j.link];
  const Eigen::Isometry3d frame = world_->linkPose(j.body, l.parent) * l.parent_to_joint;
  if (l.joint == JointType::Prismatic) return frame * Eigen::Translation3d(q * l.axis);
  return frame * Eigen::AngleAxisd(q, l.axis);
}

Eigen::VectorXd KitchenTask::expertMove(const Eigen::Isometry3d& goal, double fingers, const Eigen::VectorXd& seed,
                                        double gain) const {
  IkOptions o;
  o.iterations = 100;
  const Robot& arm = robot();
  const Eigen::VectorXd q_star = solveIk(arm.chain(), arm.config().base_pose.inverse() * goal, seed, true, o);
  const Eigen::VectorXd q = arm.armPositions(*world_);
  Eigen::VectorXd a(controller_->actionSize());
  a.head(arm.armSize()) = saturate(Eigen::VectorXd(controller_->stepTowards(q, q_star)), gain);
  a.tail(arm.fingerCount()).setConstant(fingers);
  return a;
}

}  // namespace mb
