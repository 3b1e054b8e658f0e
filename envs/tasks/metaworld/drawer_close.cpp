#include "envs/tasks/metaworld/drawer_close.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/predicates.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/drawer-close", [] { return std::make_unique<DrawerCloseTask>(); });
}  // namespace

DrawerCloseTask::DrawerCloseTask() : MetaWorldTask("metaworld/drawer-close", 125) {
  drawer_ = addAssetBody(*building_, "drawer", "objects/drawer.urdf", poseXYZYaw(0, 0.9, 0), true, 1.0);
  drawer_link_ = building_->bodies[drawer_].model->linkIndex("drawer");
  handle_link_ = building_->bodies[drawer_].model->linkIndex("drawer_handle");
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

Eigen::Vector3d DrawerCloseTask::handle() const { return world_->linkPose(drawer_, handle_link_).translation(); }

void DrawerCloseTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  const Eigen::Vector3d cabinet = sampleUniform(rng, {-0.1, 0.9, 0.0}, {0.1, 0.9, 0.0});
  world_->setBasePose(drawer_, poseXYZYaw(cabinet.x(), cabinet.y(), cabinet.z()));
  world_->setJointPosition(drawer_, drawer_link_, 0.0);
  closed_handle_ = handle();
  world_->setJointPosition(drawer_, drawer_link_, kOpen);
}

bool DrawerCloseTask::successPredicate() const { return within(handle(), closed_handle_, 0.055); }

Eigen::VectorXd DrawerCloseTask::objectState() const {
  Eigen::VectorXd s(7);
  s << handle(), world_->jointPosition(drawer_, drawer_link_), closed_handle_;
  return s;
}

Eigen::VectorXd DrawerCloseTask::expertAction() {
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d d = handle();
  const Eigen::Vector3d behind(d.x(), d.y() - 0.06, d.z());  // on the robot's side of the handle
  if (std::abs(h.x() - d.x()) < 0.03 && std::abs(h.z() - d.z()) < 0.03 && h.y() < d.y() - 0.005)
    return expertMove({d.x(), closed_handle_.y(), d.z()}, 10, kGripClose);  // push it shut
  if (h.y() > d.y() - 0.035 && h.z() < d.z() + 0.05)
    return expertMove({h.x(), h.y() - 0.03, d.z() + 0.15}, 10, kGripClose);  // clear the drawer upwards
  if (aboveWithin(h, behind, 0.02)) return expertMove(behind, 10, kGripClose);  // descend behind the handle
  return expertMove({behind.x(), behind.y(), d.z() + 0.12}, 10, kGripClose);   // above and behind the handle
}

}  // namespace mb
