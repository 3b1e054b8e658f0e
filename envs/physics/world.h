#pragma once
// A Bullet Featherstone world built from a Scene. Holds the changing state; the Scene stays fixed.

#include "envs/physics/scene.h"
#include "envs/physics/sim_state.h"

#include <memory>

namespace mb {

/// A contact between two links, as found by the last step (world frame, meters, newtons).
struct Contact {
  int body_a, link_a, body_b, link_b;   ///< body index in the Scene, link index in its BodyModel
  Eigen::Vector3d position_on_b;
  Eigen::Vector3d normal_on_b;          ///< from b towards a
  double normal_force = 0;
};

class World {
 public:
  /// Builds Bullet objects for every body of `scene`, each at its BodySpec pose with zero joint
  /// positions and velocities, actuator targets at zero.
  explicit World(std::shared_ptr<const Scene> scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return *scene_; }

  /// Advances by `substeps` fixed sub-steps of Scene::timestep.
  void step(int substeps = 1);

  /// The complete state. setState rebuilds the Bullet world: contact caches start empty, so
  /// stepping from a restored state is bit-identical to stepping from a freshly built world set
  /// to that state.
  SimState state() const;
  void setState(const SimState& state);

  /// Pose of a link frame in the world frame (m); link is a BodyModel index (0 = base).
  Eigen::Isometry3d linkPose(int body, int link) const;

  /// Joint position (rad or m) and velocity of a movable link's joint.
  double jointPosition(int body, int link) const;
  double jointVelocity(int body, int link) const;
  /// Sets a joint position and velocity directly (for resets; not physical motion).
  void setJointPosition(int body, int link, double q, double qdot = 0);
  /// Sets the base pose (world frame) and zeroes the base velocity (for resets).
  void setBasePose(int body, const Eigen::Isometry3d& pose);

  /// Position target (rad or m) of actuator `actuator` (index into BodySpec::actuators).
  void setActuatorTarget(int body, int actuator, double target);
  double actuatorTarget(int body, int actuator) const;

  /// Contacts of the last step with positive normal force.
  std::vector<Contact> contacts() const;
  /// Whether any link of body_a touches any link of body_b (link -1 means any link).
  bool inContact(int body_a, int link_a, int body_b, int link_b) const;

 private:
  struct Impl;
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Impl> impl_;
  void build();
};

}  // namespace mb
