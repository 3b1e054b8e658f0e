#include "envs/tasks/kitchen/door_pull_task.h"

#include "envs/tasks/expert.h"

#include <algorithm>
#include <cmath>

namespace mb {

DoorPullTask::DoorPullTask(const std::string& id, const std::string& camera, const std::string& body,
                           const std::string& door, const std::string& handle, double goal, const DoorPull& pull,
                           const Eigen::VectorXd& ik_seed)
    : KitchenTask(id, camera, body, door, goal), pull_(pull), ik_seed_(ik_seed) {
  const int h = scene_->bodies[interest_.body].model->linkIndex(handle);
  handle_in_door_ =
      (world_->linkPose(interest_.body, interest_.link).inverse() * world_->linkPose(interest_.body, h)).translation();
}

Eigen::Vector3d DoorPullTask::point() const {
  return jointFrame(interest_, interest_.value(*world_)) * handle_in_door_ + pull_.hook_up * Eigen::Vector3d::UnitZ();
}

Eigen::Isometry3d DoorPullTask::hook(double angle) const {
  const Eigen::Isometry3d door = jointFrame(interest_, angle);
  const Eigen::Vector3d out = door.linear() * Eigen::Vector3d(0, -1, 0);    // the door's normal, towards the robot
  const Eigen::Vector3d along = door.linear() * Eigen::Vector3d(1, 0, 0);   // along the door, hinge to free edge
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  // The hook's axis: towards the hinge (turned pull.yaw into the door), pull.pitch below horizontal.
  const Eigen::Vector3d level =
      pull_.yaw == 0 ? Eigen::Vector3d(along) : Eigen::Vector3d(std::cos(pull_.yaw) * along + std::sin(pull_.yaw) * out);
  g.linear().col(2) = -std::cos(pull_.pitch) * level - std::sin(pull_.pitch) * Eigen::Vector3d::UnitZ();
  // The closed fingers stacked across the axis, as near the door's normal as the axis allows.
  g.linear().col(0) = pull_.yaw == 0 ? out : Eigen::Vector3d(out - out.dot(g.linear().col(2)) * g.linear().col(2)).normalized();
  g.linear().col(1) = g.linear().col(2).cross(g.linear().col(0));
  g.translation() = door * handle_in_door_ + pull_.hook_up * Eigen::Vector3d::UnitZ() - pull_.behind * out;
  return g;
}

Eigen::VectorXd DoorPullTask::expertAction() {
  const double angle = interest_.value(*world_);
  const Eigen::Isometry3d now = hook(angle);
  const Eigen::Vector3d hand = tcp().translation();
  // Slide in behind the bar along the hook's axis, coming from the door's free edge; once there,
  // the target point moves on to the hook point of the door turned pull.lead further and
  // pull.deep along the hook's axis, fading in over the last 2 cm (the orientation stays the
  // current hook's).
  const double pull = 1 - smoothstep(0.01, 0.03, (hand - now.translation()).norm());
  Eigen::Isometry3d target = now;
  Eigen::Vector3d in = now.linear().col(2);
  if (pull_.approach) {
    const Eigen::Isometry3d door = jointFrame(interest_, angle);
    in = -std::cos(*pull_.approach) * (door.linear() * Eigen::Vector3d::UnitX()) +
         std::sin(*pull_.approach) * (door.linear() * Eigen::Vector3d::UnitY());
  }
  target.translation() = approachPoint(hand, now.translation(), in, pull_.standoff, 0.005, 0.03) +
                         hook(std::max(angle - pull * pull_.lead, pull_.swing_end)).translation() -
                         now.translation() + pull * pull_.deep * now.linear().col(2);
  return expertMove(target, kFingersClose, ik_seed_, pull_.gain);
}

}  // namespace mb
