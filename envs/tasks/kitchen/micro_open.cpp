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
  g.linear().col(1) = -along;             // fingers close across the vertical bar
  g.linear().col(0) = along.cross(out);   // points down: the wrist pose the arm reaches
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
    return expertMove(handleGrasp(std::max(angle - 0.15, kGoal)), 0.0);
  }
  if (to_handle < 0.012) return expertMove(grasp, 0.0);  // close on the handle
  // On the approach line (along `out` through the handle)? Then slide in a few cm at a time.
  const Eigen::Vector3d rel = t.translation() - grasp.translation();
  const double along = rel.dot(out);
  if ((rel - along * out).norm() < 0.02 && along > -0.01) {
    Eigen::Isometry3d in = grasp;
    in.translation() += std::max(0.0, along - 0.03) * out;
    return expertMove(in, Robot::kFingerTravel);
  }
  Eigen::Isometry3d pre = grasp;
  pre.translation() += 0.08 * out;
  return expertMove(pre, Robot::kFingerTravel);
}

}  // namespace mb
