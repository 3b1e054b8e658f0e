#include "envs/tasks/metaworld/door_open.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/door-open", [] { return std::make_unique<DoorOpenTask>(); });
const Eigen::Vector3d kHinge(-0.185, -0.1, 0.15);     ///< hinge in the safe frame (m), assets/objects/door.urdf
const Eigen::Vector3d kHandle(0.376, -0.107, 0);      ///< Meta-World's handle point in the door frame (m)
/// Where the tcp hooks the handle (door frame, m): between the bar (y -0.12, radius 0.023) and the
/// panel, its fingers against the bar's back, beyond the panel's free edge (x 0.365) so that the
/// palm clears the panel as the door turns; 1 cm below the bar's axis, the palm above the bar.
const Eigen::Vector3d kHook(0.38, -0.088, -0.005);
constexpr double kLead = 0.35;         ///< the pull aims this far (rad) ahead of the door along its arc
constexpr double kOpenStop = -1.62;    ///< the pull's last target angle (rad), past success (-1.38)
}  // namespace

DoorOpenTask::DoorOpenTask() : MetaWorldTask("metaworld/door-open", 125) {
  safe_ = addAssetBody(*building_, "door", "objects/door.urdf", poseXYZYaw(0.1, 0.95, 0), true, 1.0);
  door_link_ = building_->bodies[safe_].model->linkIndex("door");
  hand_init_ = Eigen::Vector3d(0, 0.6, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner3"};
  finalizeMetaWorld({metaWorldCorner3("corner3")});
}

Eigen::Vector3d DoorOpenTask::doorPoint(const Eigen::Vector3d& p, double angle) const {
  return world_->linkPose(safe_, 0) * (kHinge + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * p);
}

Eigen::Vector3d DoorOpenTask::handle() const { return world_->linkPose(safe_, door_link_) * kHandle; }

void DoorOpenTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (0, 0.85) .. (0.1, 0.95) for the safe; the door starts closed.
  const Eigen::Vector3d p = sampleUniform(rng, {0.0, 0.85, 0.0}, {0.1, 0.95, 0.0});
  world_->setBasePose(safe_, poseXYZYaw(p.x(), p.y(), p.z()));
  world_->setJointPosition(safe_, door_link_, 0.0);
  target_ = p + Eigen::Vector3d(-0.3, -0.45, kHinge.z());
}

bool DoorOpenTask::successPredicate() const { return std::abs(handle().x() - target_.x()) <= 0.08; }

Eigen::VectorXd DoorOpenTask::objectState() const {
  Eigen::VectorXd s(7);
  s << handle(), world_->jointPosition(safe_, door_link_), target_;
  return s;
}

Eigen::VectorXd DoorOpenTask::expertAction() {
  // Meta-World's policy (gain 25, gripper closed): above the handle, down behind its bar, then
  // towards the open side. Here: over the hook point and down into it in one move (the hover falls
  // as the hand lines up), then along the door's arc, kLead ahead of the door, until kOpenStop. The
  // pull fades in as the hand comes down level with the hook, so the phases blend. The hand may
  // slide along the bar: within 3 cm of the hook along it counts as hooked.
  const Eigen::Vector3d h = hand();
  const double angle = world_->jointPosition(safe_, door_link_);
  const Eigen::Isometry3d door = world_->linkPose(safe_, door_link_);
  const Eigen::Vector3d local = door.inverse() * h - kHook;  // hand relative to the hook (door frame)
  const double lateral = std::hypot(std::max(0.0, std::abs(local.x()) - 0.03), local.y());
  const double pull = (1 - smoothstep(0.01, 0.03, local.z())) * (1 - smoothstep(0.015, 0.03, lateral));
  const Eigen::Vector3d ahead = doorPoint(kHook, std::max(angle - kLead * pull, kOpenStop));
  const Eigen::Vector3d waypoint = ahead + Eigen::Vector3d(0, 0, funnelHeight(lateral, 0.06, 0.015, 0.06));
  return expertMove(waypoint, 25, kGripClose);
}

}  // namespace mb
