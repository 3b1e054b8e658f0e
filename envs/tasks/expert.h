#pragma once
// Building blocks of the scripted experts. Experts are stateless: each step they pick their
// phase from privileged state, so they need no memory of their own and restore with the World.

#include <Eigen/Core>
#include <algorithm>

namespace mb {

/// Meta-World's proportional move: clip(gain * (waypoint - hand), -1, 1), per component.
inline Eigen::Vector3d moveToward(const Eigen::Vector3d& hand, const Eigen::Vector3d& waypoint, double gain) {
  return (gain * (waypoint - hand)).cwiseMax(-1.0).cwiseMin(1.0);
}

/// Whether `hand` is within `xy` (m) of `point` horizontally.
inline bool aboveWithin(const Eigen::Vector3d& hand, const Eigen::Vector3d& point, double xy) {
  return (hand.head<2>() - point.head<2>()).norm() <= xy;
}

/// Gripper efforts of the 4-D and 7-D action spaces.
constexpr double kGripOpen = -1.0;
constexpr double kGripClose = 1.0;

}  // namespace mb
