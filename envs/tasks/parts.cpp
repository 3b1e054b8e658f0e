#include "envs/tasks/parts.h"

#include "envs/physics/asset_path.h"
#include "envs/physics/urdf_loader.h"

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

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

int weldAsset(Scene& scene, int body, int parent_link, const std::string& urdf, const Eigen::Isometry3d& offset) {
  const std::string path = assetPath(urdf);
  const BodyModel asset = loadUrdf(path, true);
  BodySpec& spec = scene.bodies.at(body);
  auto model = std::make_shared<BodyModel>(*spec.model);
  const int first = static_cast<int>(model->links.size());
  for (size_t i = 0; i < asset.links.size(); ++i) {
    LinkModel l = asset.links[i];
    for (const LinkModel& existing : model->links)
      if (existing.name == l.name)
        throw std::runtime_error(path + ": link '" + l.name + "' is already a link of body '" + spec.name + "'");
    if (i == 0) {
      l.parent = parent_link;
      l.joint = JointType::Fixed;
      l.parent_to_joint = offset;
    } else {
      l.parent += first;
    }
    model->links.push_back(std::move(l));
  }
  if (!spec.roles.empty()) spec.roles.resize(model->links.size(), LinkRole::Scene);
  if (!spec.collides.empty()) spec.collides.resize(model->links.size(), true);
  spec.model = std::move(model);
  return first;
}

Eigen::Isometry3d poseXYZYaw(double x, double y, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

}  // namespace mb
