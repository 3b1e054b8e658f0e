#pragma once
// The one kitchen every Franka Kitchen style task shares, laid out as RoboHive v0.0.5's
// franka_kitchen.xml (docs/kitchen.md): world frame = the robot base's position with the
// original's world axes (x to the robot's right, y forward, z up), so an original world point p is
// our p - (0, 0, 1.8).

#include "envs/physics/scene.h"

#include <Eigen/Core>

namespace mb {

/// Where the original puts the pieces, in our world frame (m): the desk frame that carries the
/// counters and the stove, and the bodies that are placed by their own frame.
struct KitchenLayout {
  static Eigen::Vector3d desk() { return {-0.1, 0.75, -1.8}; }               ///< the original's `desk` body
  static Eigen::Vector3d lightHinge() { return {-0.400, 0.691, 0.480}; }     ///< lightswitch_joint axis
  /// Slide cabinet centre: the original's (0.300, 1.050, 0.800) moved 0.3 m right and 0.25 m
  /// nearer, to make room for the hinge cabinet within the arm's reach (docs/kitchen.md).
  static Eigen::Vector3d slideCabinet() { return {0.600, 0.800, 0.800}; }
  /// Hinge cabinet centre: the original's (-0.604, 1.030, 0.800) moved 0.3 m right, so that its
  /// left door can be opened by the arm, and 6 mm up, so that its doors clear the hood (docs/kitchen.md).
  static Eigen::Vector3d hingeCabinet() { return {-0.304, 1.030, 0.806}; }
  static Eigen::Vector3d microwave() { return {-0.850, 0.725, -0.200}; }     ///< microwave body (bottom centre)
  static constexpr double kMicrowaveYaw = 0.3;                               ///< rad about +z
  static Eigen::Vector3d kettle() { return {-0.269, 0.350, -0.182}; }        ///< kettle bottom, on the stove
};

/// Appends the kitchen's bodies to `scene`, in this order: counter, burners (stove, hood and the
/// four knobs), light, slide_cabinet, hinge_cabinet, microwave (all fixed), kettle (floating).
/// Throws std::runtime_error naming the file if an asset is missing or malformed.
void addKitchen(Scene& scene);

}  // namespace mb
