#include "envs/tasks/kitchen/sdoor_open.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/registry.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/sdoor-open", [] { return std::make_unique<SdoorOpenTask>(); });
}  // namespace

SdoorOpenTask::SdoorOpenTask()
    : KitchenTask("kitchen/sdoor-open", "right_cap2", "slide_cabinet", "slide_door", 0.44) {
  info_.revision = 9;  // the kitchen's revision 8 and the expert's gain 1.0 instead of 0.7
  handle_ = scene_->bodies[interest_.body].model->linkIndex("slide_handle");
}

Eigen::VectorXd SdoorOpenTask::ikSeed() {
  Eigen::VectorXd q(7);
  q << 0.858, -0.379, -0.878, -1.805, -0.951, 3.123, 1.448;
  return q;
}

Eigen::VectorXd SdoorOpenTask::expertAction() {
  const double q = interest_.value(*world_);
  const Eigen::Vector3d hand = tcp().translation();
  const Eigen::Vector3d contact = point() - kContact * Eigen::Vector3d::UnitX() - kShallow * Eigen::Vector3d::UnitY();
  // The push pose: approaching horizontally into the cabinet (+y), the closed fingers side by
  // side along x, so the outer face of one meets the bar's left side.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear().col(0) = Eigen::Vector3d::UnitZ();
  target.linear().col(1) = Eigen::Vector3d::UnitX();
  target.linear().col(2) = Eigen::Vector3d::UnitY();
  // Come in from the front left onto the contact point; once there, the target leads the bar
  // along +x by kLead, fading in over the last 2 cm.
  const double push = 1 - smoothstep(0.01, 0.03, (hand - contact).norm());
  const Eigen::Vector3d in = Eigen::Vector3d(1, kInSlope, 0).normalized();
  target.translation() = approachPoint(hand, contact, in, kStandoff, 0.005, 0.03) +
                         (std::min(q + push * kLead, kPushEnd) - q) * Eigen::Vector3d::UnitX();
  return expertMove(target, kFingersClose, ikSeed(), kGain);
}

}  // namespace mb
