#pragma once
// Franka Kitchen style control (RoboHive's velocity mode): one normalized velocity per servo of a
// body, in [-1, 1], scaled to the joint's velocity limit and integrated over one env step from
// the measured joint position into the servo's position target.

#include "envs/controllers/controller.h"
#include "envs/physics/world.h"

#include <Eigen/Core>
#include <vector>

namespace mb {

class JointVelocityController : public Controller {
 public:
  /// Controls every actuator of body `body` of `scene`, in BodySpec::actuators order; each
  /// joint's velocity limit (rad/s or m/s) and range come from its URDF. `dt` is the env step (s).
  JointVelocityController(const Scene& scene, int body, double dt);

  /// Number of servos, the action's size.
  int actionSize() const override { return static_cast<int>(links_.size()); }

  /// Sets each servo target to q + action * vmax * dt, q the measured joint position, clipped to
  /// the joint's range. `action` has actionSize() entries in [-1, 1].
  void apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const override;
  /// The action, not clipped, that moves the first goal.size() servos from measured positions `q`
  /// to `goal` (rad or m) in one env step: (goal - q) / (vmax * dt). Experts saturate it (expert.h).
  Eigen::VectorXd stepTowards(const Eigen::VectorXd& q, const Eigen::VectorXd& goal) const;

 private:
  /// Measured positions (rad or m) of the controlled joints.
  Eigen::VectorXd positions(const World& world) const;

  int body_;
  double dt_;
  std::vector<int> links_;  ///< actuated BodyModel link per servo
  Eigen::VectorXd vmax_, lower_, upper_;
};

}  // namespace mb
