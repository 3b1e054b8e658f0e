#include "envs/robots/robot.h"

#include "envs/physics/urdf_loader.h"

#include <stdexcept>

namespace mb {

Robot::Robot(Scene& scene, const RobotConfig& config) : config_(config) {
  auto model = std::make_shared<BodyModel>(loadUrdf(config.urdf, true));
  model_ = model;
  tcp_link_ = model->linkIndex("tcp");
  const int gripper = model->linkIndex("gripper_base");
  finger_links_ = {model->linkIndex("left_finger"), model->linkIndex("right_finger")};
  chain_ = std::make_unique<KinematicChain>(*model, "tcp");
  if (chain_->size() != 7)
    throw std::runtime_error(config.urdf + ": expected 7 arm joints from the base to 'tcp', found " +
                             std::to_string(chain_->size()));
  if (config.home.size() != 7) throw std::runtime_error(config.urdf + ": RobotConfig::home needs 7 joint positions");

  BodySpec spec;
  spec.name = config.name;
  spec.model = model;
  spec.pose = config.base_pose;
  spec.friction = 1.5;
  spec.roles.assign(model->links.size(), LinkRole::Robot);
  for (size_t i = 0; i < model->links.size(); ++i) {
    int link = static_cast<int>(i);
    while (link > 0 && link != gripper) link = model->links[link].parent;
    if (link == gripper) {
      spec.roles[i] = LinkRole::EndEffector;
      ee_links_.push_back(static_cast<int>(i));
    }
  }
  for (int link : chain_->jointLinks())
    spec.actuators.push_back({link, model->links[link].effort * config.arm_force_scale, 0.2, 1.0});
  for (int link : finger_links_) spec.actuators.push_back({link, config.finger_force, 0.2, 1.0});
  body_ = static_cast<int>(scene.bodies.size());
  scene.bodies.push_back(std::move(spec));
}

Eigen::Isometry3d Robot::tcpPose(const World& world) const { return world.linkPose(body_, tcp_link_); }

Eigen::VectorXd Robot::armPositions(const World& world) const {
  Eigen::VectorXd q(7);
  for (int k = 0; k < 7; ++k) q[k] = world.jointPosition(body_, chain_->jointLinks()[k]);
  return q;
}

Eigen::VectorXd Robot::armTargets(const World& world) const {
  Eigen::VectorXd q(7);
  for (int k = 0; k < 7; ++k) q[k] = world.actuatorTarget(body_, k);
  return q;
}

Eigen::Vector2d Robot::fingerPositions(const World& world) const {
  return {world.jointPosition(body_, finger_links_[0]), world.jointPosition(body_, finger_links_[1])};
}

double Robot::gripperOpening(const World& world) const { return fingerPositions(world).sum(); }

void Robot::resetArm(World& world, const Eigen::VectorXd& q) const {
  for (int k = 0; k < 7; ++k) {
    world.setJointPosition(body_, chain_->jointLinks()[k], q[k]);
    world.setActuatorTarget(body_, k, q[k]);
  }
  for (int f = 0; f < 2; ++f) {
    world.setJointPosition(body_, finger_links_[f], kFingerTravel);
    world.setActuatorTarget(body_, 7 + f, kFingerTravel);
  }
}

void Robot::commandArm(World& world, const Eigen::VectorXd& q) const {
  for (int k = 0; k < 7; ++k) world.setActuatorTarget(body_, k, q[k]);
}

void Robot::commandFingers(World& world, double per_finger) const {
  for (int f = 0; f < 2; ++f) world.setActuatorTarget(body_, 7 + f, per_finger);
}

Eigen::VectorXd Robot::inverseKinematics(const World& world, const Eigen::Isometry3d& target, bool orientation,
                                         const IkOptions& options) const {
  const Eigen::Isometry3d in_base = config_.base_pose.inverse() * target;
  return solveIk(*chain_, in_base, armTargets(world), orientation, options);
}

}  // namespace mb
