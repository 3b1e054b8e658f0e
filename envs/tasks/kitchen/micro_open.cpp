#include "envs/tasks/kitchen/micro_open.h"

#include "envs/tasks/predicates.h"

#include <algorithm>

namespace mb {

MicroOpenTask::MicroOpenTask() : KitchenTask("kitchen/micro-open", 50, {"left_cap2"}) {
  door_ = joint("microwave", "micro_door");
  handle_link_ = scene_->bodies[door_.body].model->linkIndex("micro_handle");
  handle_in_door_ = (world_->linkPose(door_.body, door_.link).inverse() * world_->linkPose(door_.body, handle_link_))
                        .translation();
}

void MicroOpenTask::resetTask(std::mt19937_64& rng) { resetRobot(rng); }

bool MicroOpenTask::successPredicate() const {
  return jointNearGoal(door_.value(*world_), kGoal, door_.lower, door_.upper, 0.15);
}

Eigen::Isometry3d MicroOpenTask::handleGrasp(double angle) const {
  // The door link frame at `angle`: its parent-frame pose rotated about the hinge axis.
  const BodyModel& m = *scene_->bodies[door_.body].model;
  const LinkModel& l = m.links[door_.link];
  const Eigen::Isometry3d parent = world_->linkPose(door_.body, l.parent);
  const Eigen::Isometry3d door = parent * l.parent_to_joint * Eigen::AngleAxisd(angle, l.axis);
  const Eigen::Vector3d out = door.linear() * Eigen::Vector3d(0, -1, 0);      // away from the door, towards the robot
  const Eigen::Vector3d along = door.linear() * Eigen::Vector3d(1, 0, 0);     // across the door
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.linear().col(2) = -out;               // approach into the door
  g.linear().col(1) = along;              // fingers close across the vertical bar
  g.linear().col(0) = along.cross(-out);
  g.translation() = door * handle_in_door_;
  return g;
}

Eigen::VectorXd MicroOpenTask::expertAction() {
  const double angle = door_.value(*world_);
  const Eigen::Isometry3d grasp = handleGrasp(angle);
  const Eigen::Isometry3d t = tcp();
  const double to_handle = (t.translation() - grasp.translation()).norm();
  const double opening = robot_->gripperOpening(*world_);
  const Eigen::Vector3d out = -grasp.linear().col(2);
  if (to_handle < 0.02 && opening < 0.03) {  // holding the handle: swing the door along its arc
    return expertMove(handleGrasp(std::max(angle - 0.15, kGoal)), 0.0, 0.08);
  }
  if (to_handle < 0.012) return expertMove(grasp, 0.0);  // close on the handle
  Eigen::Isometry3d pre = grasp;
  pre.translation() += 0.08 * out;
  const double to_pre_line = (t.translation() - grasp.translation()).cross(out).norm();
  if (to_pre_line < 0.015 && (t.translation() - grasp.translation()).dot(out) > -0.01)
    return expertMove(grasp, Robot::kFingerTravel, 0.03);  // in along the approach line
  return expertMove(pre, Robot::kFingerTravel);
}

}  // namespace mb
