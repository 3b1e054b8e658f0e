#pragma once
// Reads a URDF file into a BodyModel through urdfdom; meshes through assimp.

#include "envs/physics/body_model.h"

#include <string>

namespace mb {

/// Reads the URDF at `path`. Mesh file names resolve relative to the URDF's folder.
/// `fixed_base` welds the root link to the world; otherwise the body floats.
/// Throws std::runtime_error naming the file and the problem (missing file, XML or URDF error,
/// a missing mesh, a joint type the simulator does not support, a non-positive mass).
BodyModel loadUrdf(const std::string& path, bool fixed_base);

}  // namespace mb
