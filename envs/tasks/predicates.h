#pragma once
// Success predicates shared by tasks.

#include <Eigen/Core>
#include <cmath>

namespace mb {

/// Whether two points (m, same frame) are within `tolerance` (m).
inline bool within(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  return (a - b).norm() <= tolerance;
}

/// Whether a joint value is within `fraction` of its range [lower, upper] from `goal`
/// (Franka Kitchen's rule).
inline bool jointNearGoal(double q, double goal, double lower, double upper, double fraction) {
  return std::abs(q - goal) <= fraction * std::abs(upper - lower);
}

}  // namespace mb
