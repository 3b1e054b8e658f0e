#include "envs/tasks/kitchen/light_on.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/registry.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/light-on", [] { return std::make_unique<LightOnTask>(); });
}  // namespace

LightOnTask::LightOnTask() : KitchenTask("kitchen/light-on", "right_cap2", "light", "light_switch", -0.7) {}

Eigen::Vector3d LightOnTask::tip(double angle) const {
  return jointFrame(interest_, angle) * Eigen::Vector3d(0, -0.0815, 0);
}

Eigen::VectorXd LightOnTask::ikSeed() {
  Eigen::VectorXd q(7);
  q << -1.315, -1.277, 1.315, -2.035, -0.690, 3.418, -0.461;
  return q;
}

Eigen::VectorXd LightOnTask::expertAction() {
  const double angle = interest_.value(*world_);
  const Eigen::Vector3d hand = tcp().translation();
  // The push pose: approaching horizontally into the hood (+y), the closed fingers side by side
  // along x, so the outer face of one meets the tip.
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear().col(0) = -Eigen::Vector3d::UnitZ();
  target.linear().col(1) = -Eigen::Vector3d::UnitX();
  target.linear().col(2) = Eigen::Vector3d::UnitY();
  // Come in from the front right, diagonally (clear of the knobs' fins), onto the contact point;
  // once there, the target moves on to the contact point of the lever turned kLead further,
  // fading in over the last 2 cm.
  const Eigen::Vector3d now = contact(angle);
  const double push = 1 - smoothstep(0.01, 0.03, (hand - now).norm());
  const Eigen::Vector3d in = Eigen::Vector3d(-1, 1, 0).normalized();
  target.translation() = approachPoint(hand, now, in, kStandoff, 0.005, 0.03) +
                         contact(std::max(angle - push * kLead, kPushEnd)) - now;
  return expertMove(target, kFingersClose, ikSeed(), kGain);
}

}  // namespace mb
