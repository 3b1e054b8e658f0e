#include "envs/tasks/kitchen/kitchen_scene.h"

#include "envs/tasks/parts.h"

namespace mb {

void addKitchen(Scene& scene) {
  using L = KitchenLayout;
  const Eigen::Vector3d d = L::desk(), l = L::lightHinge(), s = L::slideCabinet(), h = L::hingeCabinet(),
                        m = L::microwave(), k = L::kettle();
  addAssetBody(scene, "counter", "objects/kitchen_counter.urdf", poseXYZYaw(d.x(), d.y(), d.z()), true);
  addAssetBody(scene, "burners", "objects/kitchen_burners.urdf", poseXYZYaw(d.x(), d.y(), d.z()), true);
  addAssetBody(scene, "light", "objects/kitchen_light.urdf", poseXYZYaw(l.x(), l.y(), l.z()), true);
  addAssetBody(scene, "slide_cabinet", "objects/kitchen_slide_cabinet.urdf", poseXYZYaw(s.x(), s.y(), s.z()), true);
  addAssetBody(scene, "hinge_cabinet", "objects/kitchen_hinge_cabinet.urdf", poseXYZYaw(h.x(), h.y(), h.z()), true);
  addAssetBody(scene, "microwave", "objects/kitchen_microwave.urdf",
               poseXYZYaw(m.x(), m.y(), m.z(), L::kMicrowaveYaw), true);
  addAssetBody(scene, "kettle", "objects/kitchen_kettle.urdf", poseXYZYaw(k.x(), k.y(), k.z()), false);
}

}  // namespace mb
