#pragma once
// Building blocks of the scripted experts, shared by every task. Experts are stateless: each step
// they pick their phase from what the policy is given (proprioception and object state), so they
// need no memory of their own, restore with the World, and can be cloned (docs/validity.md):
//  - moves are proportional to an error and saturate, keeping their direction (large actions);
//  - phase changes blend continuously where they can (funnel), and the gripper closes once, at a
//    margin, and stays closed while it holds something.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace mb {

/// Meta-World's proportional move: clip(gain * (waypoint - hand), -1, 1), per component.
inline Eigen::Vector3d moveToward(const Eigen::Vector3d& hand, const Eigen::Vector3d& waypoint, double gain) {
  return (gain * (waypoint - hand)).cwiseMax(-1.0).cwiseMin(1.0);
}

/// `gain * error`, scaled down as a whole (direction kept) so that no entry exceeds `limit` in
/// magnitude. Unlike a per-component clip, the move points at the goal however far it is.
template <typename Vector>
Vector saturate(const Vector& error, double gain, double limit = 1.0) {
  Vector v = gain * error;
  const double m = v.cwiseAbs().maxCoeff();
  if (m > limit) v *= limit / m;
  return v;
}

/// Hermite smoothstep: 0 for x <= edge0, 1 for x >= edge1, 3t^2 - 2t^3 between.
inline double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// Height (m) to keep above a grasp point while `lateral` (m, the horizontal distance to it)
/// shrinks: `hover` far away (lateral >= `funnel`), falling smoothly to 0 once lateral <= `aligned`.
/// Descending and aligning thus blend into one continuous move instead of two phases.
inline double funnelHeight(double lateral, double hover, double aligned, double funnel) {
  return hover * smoothstep(aligned, funnel, lateral);
}

/// A target on the line through `goal` along the unit direction `in` (the way the tool moves into
/// the goal): `standoff` (m) back from the goal while `tool` is off that line (its distance to the
/// line at least `funnel`, m), sliding into the goal as that distance falls to `aligned` (m).
/// Aligning and moving in blend into one continuous move (funnelHeight along any direction).
inline Eigen::Vector3d approachPoint(const Eigen::Vector3d& tool, const Eigen::Vector3d& goal,
                                     const Eigen::Vector3d& in, double standoff, double aligned, double funnel) {
  const Eigen::Vector3d rel = tool - goal;
  const double lateral = (rel - rel.dot(in) * in).norm();
  return goal - funnelHeight(lateral, standoff, aligned, funnel) * in;
}

/// Whether `hand` is within `xy` (m) of `point` horizontally.
inline bool aboveWithin(const Eigen::Vector3d& hand, const Eigen::Vector3d& point, double xy) {
  return (hand.head<2>() - point.head<2>()).norm() <= xy;
}

/// Whether the gripper holds an object of width `width` (m): the opening (m) has closed onto it
/// (below width + `slack`) while the grasp point is within `reach` (m). Used, with the closing
/// rule "close when within the grasp margin", so that the gripper closes once and never reopens.
inline bool holding(double opening, double width, double slack, double distance_to_grasp, double reach) {
  return opening < width + slack && distance_to_grasp < reach;
}

/// sin and cos of n times an angle: continuous features of an n-fold symmetric orientation (a
/// cube's yaw about its vertical axis, n = 4), unlike the angle folded into one period.
inline Eigen::Vector2d symmetricAngleFeatures(double angle, int n) {
  return {std::sin(n * angle), std::cos(n * angle)};
}

/// Gripper efforts of the 4-D and 7-D action spaces.
constexpr double kGripOpen = -1.0;
constexpr double kGripClose = 1.0;

}  // namespace mb
