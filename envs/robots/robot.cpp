#include "envs/robots/robot.h"

#include "envs/physics/urdf_loader.h"

#include <algorithm>
#include <stdexcept>

namespace mb {

Robot::Robot(Scene& scene, const RobotConfig& config)
    : config_(config), description_(loadRobotDescription(config.description)) {
  const RobotDescription& d = description_;
  auto model = std::make_shared<BodyModel>(loadUrdf(d.urdf, true));
  model_ = model;
  const auto link = [&](const std::string& name) {
    try {
      return model->linkIndex(name);
    } catch (const std::runtime_error&) {
      throw std::runtime_error(d.file + ": the URDF " + d.urdf + " has no link '" + name + "'");
    }
  };
  grasp_link_ = link(d.grasp_frame);
  const int hand = link(d.hand_root);
  chain_ = std::make_unique<KinematicChain>(*model, d.grasp_frame);
  if (config.home.size() != chain_->size())
    throw std::runtime_error(d.file + ": RobotConfig::home of '" + config.name + "' has " +
                             std::to_string(config.home.size()) + " joint positions, the arm has " +
                             std::to_string(chain_->size()) + " joints");
  const auto inHand = [&](int l) {
    while (l > 0 && l != hand) l = model->links[l].parent;
    return l == hand;
  };

  BodySpec spec;
  spec.name = config.name;
  spec.model = model;
  spec.pose = config.base_pose;
  spec.friction = 1.5;
  spec.roles.assign(model->links.size(), LinkRole::Robot);
  for (size_t i = 0; i < model->links.size(); ++i)
    if (inHand(static_cast<int>(i))) {
      spec.roles[i] = LinkRole::EndEffector;
      ee_links_.push_back(static_cast<int>(i));
    }
  for (int l : chain_->jointLinks()) spec.actuators.push_back({l, model->links[l].effort, 0.2, 1.0});

  fingers_open_.resize(d.fingers.size());
  fingers_closed_.resize(d.fingers.size());
  for (size_t f = 0; f < d.fingers.size(); ++f) {
    const FingerDescription& fd = d.fingers[f];
    const int l = link(fd.link);
    const LinkModel& lm = model->links[l];
    if (!lm.movable() || !inHand(l))
      throw std::runtime_error(d.file + ": finger '" + fd.link + "' must be a movable joint below the hand root '" +
                               d.hand_root + "'");
    if (lm.limited() && (std::min(fd.open, fd.closed) < lm.lower || std::max(fd.open, fd.closed) > lm.upper))
      throw std::runtime_error(d.file + ": finger '" + fd.link + "' open/closed values leave its joint range [" +
                               std::to_string(lm.lower) + ", " + std::to_string(lm.upper) + "]");
    finger_links_.push_back(l);
    fingers_open_[f] = fd.open;
    fingers_closed_[f] = fd.closed;
    spec.actuators.push_back({l, lm.effort, 0.2, 1.0});
  }
  body_ = static_cast<int>(scene.bodies.size());
  scene.bodies.push_back(std::move(spec));
}

Eigen::Isometry3d Robot::graspPose(const World& world) const { return world.linkPose(body_, grasp_link_); }

Eigen::VectorXd Robot::armPositions(const World& world) const {
  Eigen::VectorXd q(armSize());
  for (int k = 0; k < armSize(); ++k) q[k] = world.jointPosition(body_, chain_->jointLinks()[k]);
  return q;
}

Eigen::VectorXd Robot::armTargets(const World& world) const {
  Eigen::VectorXd q(armSize());
  for (int k = 0; k < armSize(); ++k) q[k] = world.actuatorTarget(body_, armActuator(k));
  return q;
}

Eigen::VectorXd Robot::fingerPositions(const World& world) const {
  Eigen::VectorXd q(fingerCount());
  for (int f = 0; f < fingerCount(); ++f) q[f] = world.jointPosition(body_, finger_links_[f]);
  return q;
}

double Robot::gripperOpening(const World& world) const {
  const Eigen::VectorXd q = fingerPositions(world);
  double sum = 0;
  for (int f = 0; f < fingerCount(); ++f) {
    const double away = fingers_open_[f] > fingers_closed_[f] ? q[f] - fingers_closed_[f] : fingers_closed_[f] - q[f];
    sum = f == 0 ? away : sum + away;
  }
  return sum;
}

double Robot::gripperGap(const World& world) const {
  const double opening = gripperOpening(world);
  const auto& table = description_.gap;
  if (table.empty()) return opening;
  if (opening <= table.front().first) return table.front().second;
  for (size_t i = 1; i < table.size(); ++i)
    if (opening <= table[i].first) {
      const double t = (opening - table[i - 1].first) / (table[i].first - table[i - 1].first);
      return table[i - 1].second + t * (table[i].second - table[i - 1].second);
    }
  return table.back().second;
}

double Robot::effortForGap(double gap) const {
  double opening = gap;
  const auto& table = description_.gap;
  if (!table.empty()) {
    opening = gap <= table.front().second ? table.front().first : table.back().first;
    for (size_t i = 1; i < table.size(); ++i)
      if (gap >= table[i - 1].second && gap <= table[i].second) {
        const double t = (gap - table[i - 1].second) / (table[i].second - table[i - 1].second);
        opening = table[i - 1].first + t * (table[i].first - table[i - 1].first);
        break;
      }
  }
  // commandGripper puts every finger (1 - effort) / 2 of its travel from closed: the opening is that
  // fraction of the summed travels.
  const double travel = (fingers_open_ - fingers_closed_).cwiseAbs().sum();
  return std::clamp(1 - 2 * opening / travel, -1.0, 1.0);
}

void Robot::resetArm(World& world, const Eigen::VectorXd& q) const {
  for (int k = 0; k < armSize(); ++k) {
    world.setJointPosition(body_, chain_->jointLinks()[k], q[k]);
    world.setActuatorTarget(body_, armActuator(k), q[k]);
  }
  resetFingers(world, fingers_open_);
}

void Robot::resetFingers(World& world, const Eigen::VectorXd& q) const {
  for (int f = 0; f < fingerCount(); ++f) {
    world.setJointPosition(body_, finger_links_[f], q[f]);
    world.setActuatorTarget(body_, fingerActuator(f), q[f]);
  }
}

void Robot::commandArm(World& world, const Eigen::VectorXd& q) const {
  for (int k = 0; k < armSize(); ++k) world.setActuatorTarget(body_, armActuator(k), q[k]);
}

void Robot::commandGripper(World& world, double effort) const {
  for (int f = 0; f < fingerCount(); ++f)
    world.setActuatorTarget(body_, fingerActuator(f),
                            fingers_closed_[f] + (fingers_open_[f] - fingers_closed_[f]) * 0.5 * (1.0 - effort));
}

Eigen::VectorXd Robot::inverseKinematics(const World& world, const Eigen::Isometry3d& target, bool orientation,
                                         const IkOptions& options) const {
  const Eigen::Isometry3d in_base = config_.base_pose.inverse() * target;
  return solveIk(*chain_, in_base, armTargets(world), orientation, options);
}

}  // namespace mb
