#include "envs/controllers/joint_velocity_controller.h"

#include <stdexcept>

namespace mb {

JointVelocityController::JointVelocityController(const Scene& scene, int body, double dt) : body_(body), dt_(dt) {
  const BodySpec& spec = scene.bodies.at(body);
  const int n = static_cast<int>(spec.actuators.size());
  vmax_.resize(n);
  lower_.resize(n);
  upper_.resize(n);
  for (int k = 0; k < n; ++k) {
    const LinkModel& l = spec.model->links[spec.actuators[k].link];
    if (!(l.velocity > 0) || !l.limited())
      throw std::runtime_error(spec.name + ": joint of link '" + l.name + "' needs a velocity limit and a range");
    links_.push_back(spec.actuators[k].link);
    vmax_[k] = l.velocity;
    lower_[k] = l.lower;
    upper_[k] = l.upper;
  }
}

Eigen::VectorXd JointVelocityController::positions(const World& world) const {
  Eigen::VectorXd q(actionSize());
  for (int k = 0; k < actionSize(); ++k) q[k] = world.jointPosition(body_, links_[k]);
  return q;
}

void JointVelocityController::apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const {
  const Eigen::VectorXd target = (positions(world) + dt_ * action.cwiseProduct(vmax_)).cwiseMax(lower_).cwiseMin(upper_);
  for (int k = 0; k < actionSize(); ++k) world.setActuatorTarget(body_, k, target[k]);
}

Eigen::VectorXd JointVelocityController::stepTowards(const Eigen::VectorXd& q, const Eigen::VectorXd& goal) const {
  return (goal - q).cwiseQuotient(dt_ * vmax_.head(goal.size()));
}

}  // namespace mb
