#pragma once
// Static description of a simulated scene (the "model"): bodies with their placement, contact
// materials and actuators, and the time step. A World is built from it; a Scene never changes
// during simulation.

#include "envs/physics/body_model.h"

#include <memory>
#include <string>
#include <vector>

namespace mb {

/// A position servo on one joint: drives the joint towards its target within a force limit.
struct ActuatorSpec {
  int link = -1;          ///< index of the actuated link in the body's BodyModel
  double max_force = 0;   ///< N m (revolute) or N (prismatic)
  double kp = 0.2;        ///< position gain of Bullet's joint motor (dimensionless, per sub-step)
  double kd = 1.0;        ///< velocity gain of Bullet's joint motor (dimensionless)
};

/// What a link is, for the renderer's views: `no-robot` hides Robot links and keeps EndEffector ones.
enum class LinkRole { Scene, Robot, EndEffector };

/// One body of the scene and how it is placed and simulated.
struct BodySpec {
  std::string name;                                  ///< unique in the scene
  std::shared_ptr<const BodyModel> model;            ///< shared, immutable
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< base link frame in the world frame at build time
  double friction = 1.0;                             ///< Coulomb friction coefficient of its contacts
  /// Torsional friction (m): a contact resists spinning about its normal with a torque up to this
  /// times its normal force (Bullet combines it with the other body's `friction`). 0: none.
  double spinning_friction = 0.0;
  /// Rolling friction (m): a contact resists rolling with a torque up to this times its normal
  /// force (Bullet combines it with the other body's `friction`). 0: none.
  double rolling_friction = 0.0;
  double restitution = 0.0;
  std::vector<ActuatorSpec> actuators;
  /// Whether World adds, before every sub-step, joint torques (N m or N) that exactly cancel the
  /// weight of the body's links at its measured joint positions, as a robot arm's own controller
  /// does, so that its servos need no position error to hold it up.
  bool gravity_compensation = false;
  /// Per link (BodyModel index): whether it collides at all. Empty means every link collides.
  std::vector<bool> collides;
  /// Per link (BodyModel index): its role for the views. Empty means every link is Scene.
  std::vector<LinkRole> roles;

  LinkRole role(int link) const { return roles.empty() ? LinkRole::Scene : roles[link]; }
};

/// Scene description: the world frame has z up, gravity along -z.
struct Scene {
  std::vector<BodySpec> bodies;
  double gravity = 9.81;       ///< m/s^2, along -z
  double timestep = 0.0025;    ///< physics sub-step (s)
  int solver_iterations = 20;

  /// Index of the body called `name`; throws std::runtime_error if absent.
  int bodyIndex(const std::string& name) const;
};

}  // namespace mb
