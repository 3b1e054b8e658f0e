#include "envs/tasks/parts.h"

#include "envs/physics/asset_path.h"
#include "envs/physics/urdf_loader.h"

#include <map>
#include <memory>
#include <mutex>

namespace mb {

int addAssetBody(Scene& scene, const std::string& name, const std::string& urdf, const Eigen::Isometry3d& pose,
                 bool fixed_base, double friction) {
  BodySpec spec;
  spec.name = name;
  spec.model = std::make_shared<BodyModel>(loadUrdf(assetPath(urdf), fixed_base));
  spec.pose = pose;
  spec.friction = friction;
  scene.bodies.push_back(std::move(spec));
  return static_cast<int>(scene.bodies.size()) - 1;
}

Eigen::Isometry3d poseXYZYaw(double x, double y, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace mb
