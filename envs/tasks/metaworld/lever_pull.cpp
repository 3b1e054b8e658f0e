#include "envs/tasks/metaworld/lever_pull.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/lever-pull", [] { return std::make_unique<LeverPullTask>(); });
const Eigen::Vector3d kPivot(0.12, 0, 0.25);  ///< lever axis in the base frame (m), assets/objects/lever.urdf
constexpr double kArm = 0.2;                  ///< pivot to ball centre (m)
constexpr double kBallRadius = 0.03;          ///< m
constexpr double kLead = 0.4;                 ///< the carry aims this far (rad) ahead of the lever
}  // namespace

LeverPullTask::LeverPullTask() : MetaWorldTask("metaworld/lever-pull", 175) {
  lever_ = addAssetBody(*building_, "lever", "objects/lever.urdf", poseXYZYaw(0, 0.7, 0), true, 1.0);
  lever_link_ = building_->bodies[lever_].model->linkIndex("lever");
  hand_init_ = Eigen::Vector3d(0, 0.4, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

double LeverPullTask::raised() const { return -world_->jointPosition(lever_, lever_link_); }

Eigen::Vector3d LeverPullTask::ballAt(double raise) const {
  return world_->linkPose(lever_, 0) * (kPivot + kArm * Eigen::Vector3d(0, -std::cos(raise), std::sin(raise)));
}

void LeverPullTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (-0.1, 0.7) .. (0.1, 0.8) for the lever's base; the lever starts level.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.1, 0.7, 0.0}, {0.1, 0.8, 0.0});
  world_->setBasePose(lever_, poseXYZYaw(p.x(), p.y(), p.z()));
  world_->setJointPosition(lever_, lever_link_, 0.0);
  target_ = ballAt(M_PI / 2);
}

bool LeverPullTask::successPredicate() const { return std::abs(raised() - M_PI / 2) <= M_PI / 24; }

Eigen::VectorXd LeverPullTask::objectState() const {
  Eigen::VectorXd s(7);
  s << ballAt(raised()), world_->jointPosition(lever_, lever_link_), target_;
  return s;
}

Eigen::VectorXd LeverPullTask::expertAction() {
  // Meta-World's policy pushes the ball up from in front (gain 25); a downward gripper cannot push
  // up on it, so this one takes hold of the ball and carries it along its arc: over the ball and
  // down onto it in one move (the hover falls as the hand lines up), the gripper closing gradually
  // over the last 2 cm; once closed on the ball, up the arc kLead ahead of the lever, to vertical.
  const Eigen::Vector3d h = hand();
  const double raise = raised();
  const Eigen::Vector3d b = ballAt(raise);
  const double opening = robot().gripperOpening(*world_);
  if (holding(opening, 2 * kBallRadius, 0.01, (h - b).norm(), 0.03))
    return expertMove(ballAt(std::min(raise + kLead, M_PI / 2)), 25, kGripClose);
  const double lateral = (h.head<2>() - b.head<2>()).norm();
  const double from_grasp = std::max(0.0, h.z() - b.z()) + 2 * std::max(0.0, lateral - 0.01);
  const double grip = 1 - 2 * smoothstep(0.003, 0.02, from_grasp);
  return expertMove(b + Eigen::Vector3d(0, 0, funnelHeight(lateral, 0.08, 0.01, 0.04)), 25, grip);
}

}  // namespace mb
