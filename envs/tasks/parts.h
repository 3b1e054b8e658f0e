#pragma once
// Scene parts shared by tasks: fixed or floating bodies read from the project's URDF assets.

#include "envs/physics/scene.h"

#include <string>

namespace mb {

/// Appends the body of asset `urdf` (path relative to assets/) to `scene` at `pose` (world
/// frame) and returns its body index. Throws std::runtime_error naming the file on bad URDFs.
int addAssetBody(Scene& scene, const std::string& name, const std::string& urdf, const Eigen::Isometry3d& pose,
                 bool fixed_base, double friction = 1.0);

/// A pose from a position (m) and a rotation about world z (rad).
Eigen::Isometry3d poseXYZYaw(double x, double y, double z, double yaw = 0);

}  // namespace mb
