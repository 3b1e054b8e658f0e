#include "envs/tasks/kitchen/micro_open.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/predicates.h"
#include "envs/tasks/registry.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/micro-open", [] { return std::make_unique<MicroOpenTask>(); });
}  // namespace

MicroOpenTask::MicroOpenTask() : KitchenTask("kitchen/micro-open", 50, {"left_cap2"}) {
  door_ = joint("microwave", "micro_door");
  const int handle = scene_->bodies[door_.body].model->linkIndex("micro_handle");
  handle_in_door_ =
      (world_->linkPose(door_.body, door_.link).inverse() * world_->linkPose(door_.body, handle)).translation();
}

void MicroOpenTask::resetTask(std::mt19937_64& rng) { resetRobot(rng); }

bool MicroOpenTask::successPredicate() const {
  return jointNearGoal(door_.value(*world_), kGoal, door_.lower, door_.upper, 0.15);
}

Eigen::VectorXd MicroOpenTask::objectState() const {
  const Eigen::VectorXd joints = KitchenTask::objectState();
  Eigen::VectorXd s(joints.size() + 3);
  s << joints, handleGrasp(door_.value(*world_)).translation() - tcp().translation();
  return s;
}

Eigen::Isometry3d MicroOpenTask::handleGrasp(double angle) const {
  // The door link frame at `angle`: its parent-frame pose rotated about the hinge axis.
  const BodyModel& m = *scene_->bodies[door_.body].model;
  const LinkModel& l = m.links[door_.link];
  const Eigen::Isometry3d parent = world_->linkPose(door_.body, l.parent);
  const Eigen::Isometry3d door = parent * l.parent_to_joint * Eigen::AngleAxisd(angle, l.axis);
  const Eigen::Vector3d out = door.linear() * Eigen::Vector3d(0, -1, 0);    // away from the door, towards the robot
  const Eigen::Vector3d along = door.linear() * Eigen::Vector3d(1, 0, 0);   // across the door, horizontal
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.linear().col(2) = -std::cos(kPitch) * out - std::sin(kPitch) * Eigen::Vector3d::UnitZ();  // approach
  g.linear().col(1) = -along;                                   // fingers close across the vertical bar
  g.linear().col(0) = -along.cross(g.linear().col(2));
  g.translation() = door * handle_in_door_;
  return g;
}

Eigen::VectorXd MicroOpenTask::ikSeed() {
  Eigen::VectorXd q(7);
  q << 1.00, 0.54, 0.75, -2.13, -1.30, 1.58, 0.29;
  return q;
}

Eigen::VectorXd MicroOpenTask::expertAction() {
  const double angle = door_.value(*world_);
  const Eigen::Isometry3d grasp = handleGrasp(angle);
  const Eigen::Vector3d rel = tcp().translation() - grasp.translation();
  const double opening = robot_->gripperOpening(*world_);
  // Closed on the bar: swing the handle along the door's arc, kLead ahead of the door.
  if (holding(opening, kHandleWidth, 0.015, rel.norm(), 0.05))
    return expertMove(handleGrasp(std::max(angle - kLead, kSwingEnd)), kFingersClose, ikSeed(), kGain);
  // Approach: a point on the approach line through the handle that slides from kStandoff out
  // into the handle as the tcp comes onto the line; close once within kCloseMargin of the handle.
  const Eigen::Vector3d in = grasp.linear().col(2);
  const double lateral = (rel - rel.dot(in) * in).norm();
  Eigen::Isometry3d target = grasp;
  target.translation() -= funnelHeight(lateral, kStandoff, 0.01, 0.04) * in;
  return expertMove(target, rel.norm() < kCloseMargin ? kFingersClose : kFingersOpen, ikSeed(), kGain);
}

}  // namespace mb
