#pragma once
// Scene parts shared by tasks: fixed or floating bodies read from the project's URDF assets, and
// assets welded into a link of another body (robosuite's objects merged into a robot's hand).

#include "envs/physics/scene.h"

#include <string>

namespace mb {

/// Appends the body of asset `urdf` (path relative to assets/) to `scene` at `pose` (world
/// frame) and returns its body index. Throws std::runtime_error naming the file on bad URDFs.
int addAssetBody(Scene& scene, const std::string& name, const std::string& urdf, const Eigen::Isometry3d& pose,
                 bool fixed_base, double friction = 1.0);

/// Welds the asset `urdf` (path relative to assets/) into link `parent_link` (BodyModel index) of
/// body `body` of `scene`: the asset's root link becomes a child of that link through a fixed joint
/// at `offset` (the root link frame in the parent link frame), its other links keep their joints.
/// The welded links are drawn as scene objects (kept in the no-robot view) and collide with other
/// bodies, not with the body they are welded to. Returns the BodyModel index of the welded root
/// link. Throws std::runtime_error naming the file on bad URDFs or a link name the body has already.
int weldAsset(Scene& scene, int body, int parent_link, const std::string& urdf, const Eigen::Isometry3d& offset);

/// A pose from a position (m) and a rotation about world z (rad).
Eigen::Isometry3d poseXYZYaw(double x, double y, double z, double yaw = 0);

}  // namespace mb
