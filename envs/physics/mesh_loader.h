#pragma once
// Triangle meshes read through assimp.

#include "envs/physics/body_model.h"

#include <string>

namespace mb {

/// Reads every mesh of the file at `path` into `geometry` (vertices scaled by `scale`, in the mesh
/// frame, meters; smooth per-vertex normals). Throws std::runtime_error naming the file and the
/// problem when the file is missing, unreadable or holds no triangles.
void loadMesh(const std::string& path, const Eigen::Vector3d& scale, Geometry& geometry);

}  // namespace mb
