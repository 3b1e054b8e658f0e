#pragma once
// The changing part of a simulation (the "data"): everything needed to put a World back where
// it was. Contact caches are not part of it: a restored World starts with empty caches, exactly
// like a freshly built one.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace mb {

/// State of one body. Base pose is the base link frame in the world frame (m); velocities are
/// world-frame linear (m/s) and angular (rad/s) velocities of the base link frame origin.
struct BodyState {
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
  std::vector<double> q;          ///< one per movable joint, in BodyModel link order (rad or m)
  std::vector<double> qdot;       ///< rad/s or m/s
  std::vector<double> targets;    ///< one per actuator, in BodySpec::actuators order (rad or m)
};

struct SimState {
  double time = 0;                ///< simulated seconds since build
  std::vector<BodyState> bodies;  ///< in Scene::bodies order

  /// Every number of the state in a fixed order (time first).
  std::vector<double> flatten() const;
  /// The inverse of flatten for a state shaped like `shape`; throws if the size does not match.
  static SimState unflatten(const std::vector<double>& values, const SimState& shape);
  /// 64-bit FNV-1a hash of the bytes of flatten(): equal states give equal hashes.
  uint64_t hash() const;
};

/// FNV-1a over raw bytes; `seed` chains several buffers.
uint64_t fnv1a(const void* data, size_t size, uint64_t seed = 1469598103934665603ull);

}  // namespace mb
