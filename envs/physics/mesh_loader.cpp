#include "envs/physics/mesh_loader.h"

#include "common/input_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

namespace mb {

namespace {

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                const Eigen::Vector3d& scale, Geometry& g) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  aiMatrix3x3 rotation(transform);
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(g.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      aiVector3D p = transform * mesh->mVertices[v];
      g.vertices.emplace_back(float(p.x * scale.x()), float(p.y * scale.y()), float(p.z * scale.z()));
      aiVector3D n = mesh->HasNormals() ? rotation * mesh->mNormals[v] : aiVector3D(0, 0, 1);
      Eigen::Vector3f nf(float(n.x / scale.x()), float(n.y / scale.y()), float(n.z / scale.z()));
      g.normals.push_back(nf.norm() > 0 ? nf.normalized() : Eigen::Vector3f::UnitZ());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      g.triangles.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                               base + int(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) appendNode(scene, node->mChildren[c], transform, scale, g);
}

}  // namespace

void loadMesh(const std::string& path, const Eigen::Vector3d& scale, Geometry& g) {
  requireRegularFile(path, "mesh");  // a folder or device is an error naming it, not assimp's
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals);
  if (!scene || !scene->mRootNode)
    throw std::runtime_error(path + ": cannot read mesh: " + importer.GetErrorString());
  g.kind = Geometry::Kind::Mesh;
  g.mesh_file = path;
  g.vertices.clear();
  g.normals.clear();
  g.triangles.clear();
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), scale, g);
  if (g.triangles.empty()) throw std::runtime_error(path + ": mesh holds no triangles");
}

}  // namespace mb
