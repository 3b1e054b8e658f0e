#include "envs/tasks/kitchen/micro_open.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/registry.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/micro-open", [] { return std::make_unique<MicroOpenTask>(); });
}  // namespace

MicroOpenTask::MicroOpenTask() : KitchenTask("kitchen/micro-open", "left_cap2", "microwave", "micro_door", -1.25) {
  const int handle = scene_->bodies[interest_.body].model->linkIndex("micro_handle");
  handle_in_door_ = (world_->linkPose(interest_.body, interest_.link).inverse() *
                     world_->linkPose(interest_.body, handle)).translation();
}

Eigen::Vector3d MicroOpenTask::point() const {
  return jointFrame(interest_, interest_.value(*world_)) * handle_in_door_ + kHookUp * Eigen::Vector3d::UnitZ();
}

Eigen::Isometry3d MicroOpenTask::hook(double angle) const {
  const Eigen::Isometry3d door = jointFrame(interest_, angle);
  const Eigen::Vector3d out = door.linear() * Eigen::Vector3d(0, -1, 0);    // the door's normal, towards the robot
  const Eigen::Vector3d along = door.linear() * Eigen::Vector3d(1, 0, 0);   // along the door, hinge to free edge
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  // The hook's axis: towards the hinge, kPitch below horizontal.
  g.linear().col(2) = -std::cos(kPitch) * along - std::sin(kPitch) * Eigen::Vector3d::UnitZ();
  g.linear().col(0) = out;
  g.linear().col(1) = g.linear().col(2).cross(out);
  g.translation() = door * handle_in_door_ + kHookUp * Eigen::Vector3d::UnitZ() - kBehind * out;
  return g;
}

Eigen::VectorXd MicroOpenTask::ikSeed() {
  Eigen::VectorXd q(7);
  q << 0.986, 0.949, 0.111, -1.788, -0.453, 3.500, -0.653;
  return q;
}

Eigen::VectorXd MicroOpenTask::expertAction() {
  const double angle = interest_.value(*world_);
  const Eigen::Isometry3d now = hook(angle);
  const Eigen::Vector3d hand = tcp().translation();
  // Slide in behind the bar along the hook's axis, coming from the door's free edge; once there,
  // the target point moves on to the hook point of the door turned kLead further and kDeep along
  // the hook's axis, fading in over the last 2 cm (the orientation stays the current hook's).
  const double pull = 1 - smoothstep(0.01, 0.03, (hand - now.translation()).norm());
  Eigen::Isometry3d target = now;
  target.translation() = approachPoint(hand, now.translation(), now.linear().col(2), kStandoff, 0.005, 0.03) +
                         hook(std::max(angle - pull * kLead, kSwingEnd)).translation() - now.translation() +
                         pull * kDeep * now.linear().col(2);
  return expertMove(target, kFingersClose, ikSeed(), kGain);
}

}  // namespace mb
