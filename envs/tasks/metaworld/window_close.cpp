#include "envs/tasks/metaworld/window_close.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <cmath>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/window-close", [] { return std::make_unique<WindowCloseTask>(); });
constexpr double kSashHeight = 0.2;  ///< sash centre above the window frame (m), assets/objects/window.urdf
/// From the observed handle point to where the tcp pushes: the bar is 0.024 m to -x of the point;
/// the closed fingers (0.018 m half width) touch the bar (radius 0.008) from +x, 1.5 cm above its
/// centre, so that the palm clears the bar's top.
const Eigen::Vector3d kPushOffset(-0.024 + 0.008 + 0.018 + 0.004, 0, 0.015);
}  // namespace

WindowCloseTask::WindowCloseTask() : MetaWorldTask("metaworld/window-close", 125) {
  window_ = addAssetBody(*building_, "window", "objects/window.urdf", poseXYZYaw(0, 0.8, 0), true, 1.0);
  sash_link_ = building_->bodies[window_].model->linkIndex("sash");
  hand_init_ = Eigen::Vector3d(0, 0.4, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

Eigen::Vector3d WindowCloseTask::handle() const {
  return world_->linkPose(window_, sash_link_) * Eigen::Vector3d(0.01, -0.095, 0);
}

void WindowCloseTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (0, 0.75) .. (0, 0.9): only the distance from the robot varies.
  const Eigen::Vector3d p = sampleUniform(rng, {0.0, 0.75, 0.0}, {0.0, 0.9, 0.0});
  world_->setBasePose(window_, poseXYZYaw(p.x(), p.y(), p.z()));
  world_->setJointPosition(window_, sash_link_, kOpen);
  target_ = p + Eigen::Vector3d(0, 0, kSashHeight);
}

bool WindowCloseTask::successPredicate() const { return std::abs(handle().x() - target_.x()) <= 0.05; }

Eigen::VectorXd WindowCloseTask::objectState() const {
  Eigen::VectorXd s(7);
  s << handle(), world_->jointPosition(window_, sash_link_), target_;
  return s;
}

Eigen::VectorXd WindowCloseTask::expertAction() {
  // Meta-World's policy (gain 25, gripper closed): beside the handle on its +x side, then push it
  // towards -x past the closed position. Here the phases blend: the hand stays 5 cm in front of
  // the handle until it is lined up beside it in x, moves in, and the push grows as it comes level
  // with the handle in y; it aims 1 cm past the closed position.
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d g = handle() + kPushOffset;
  const double closed_x = target_.x() + kPushOffset.x();  // 1 cm past closed: the point is 0.01 m to +x of the sash
  const double in_front = 0.05 * smoothstep(0.005, 0.02, std::abs(h.x() - g.x()));
  const double push = 1 - smoothstep(0.008, 0.02, std::abs(h.y() - g.y()));
  return expertMove({g.x() + push * (closed_x - g.x()), g.y() - in_front, g.z()}, 25, kGripClose);
}

}  // namespace mb
