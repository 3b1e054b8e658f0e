#include "envs/tasks/metaworld/coffee_pull.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/predicates.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/coffee-pull", [] { return std::make_unique<CoffeePullTask>(); });
constexpr double kMugRadius = 0.028;  ///< m, assets/objects/mug.urdf
/// Grasp point relative to the mug's bottom centre (m): mid-height, 4 mm towards the robot, so
/// that the palm (0.075 m to either side along the fingers) passes 8 mm in front of the spout's tip
/// (0.079 m behind the mug's centre) while the open fingers clear the mug by 8 mm or more.
const Eigen::Vector3d kGrasp(0, -0.004, 0.033);
constexpr double kLift = 0.03;  ///< the mug is carried this far above the table (m)
}  // namespace

CoffeePullTask::CoffeePullTask() : MetaWorldTask("metaworld/coffee-pull", 125, downward(true)) {
  // Fingers along y (Meta-World's direction): they close on the mug's front and back, clear of
  // its handle on the +x side.
  mug_ = addAssetBody(*building_, "mug", "objects/mug.urdf", poseXYZYaw(0, 0.7, 0), false, 1.0);
  machine_ = addAssetBody(*building_, "coffee_machine", "objects/coffee_machine.urdf", poseXYZYaw(0, 0.92, 0), true,
                          1.0);
  hand_init_ = Eigen::Vector3d(0, 0.4, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

Eigen::Vector3d CoffeePullTask::mug() const { return world_->linkPose(mug_, 0).translation(); }

void CoffeePullTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's ranges: the mug in (-0.05, 0.7) .. (0.05, 0.75), the goal in (-0.1, 0.55) ..
  // (0.1, 0.65), both drawn again until they are at least 0.15 m apart; the machine 0.22 m behind the mug.
  Eigen::Vector3d m, g;
  do {
    m = sampleUniform(rng, {-0.05, 0.7, 0.0}, {0.05, 0.75, 0.0});
    g = sampleUniform(rng, {-0.1, 0.55, 0.0}, {0.1, 0.65, 0.0});
  } while ((m.head<2>() - g.head<2>()).norm() < 0.15);
  world_->setBasePose(mug_, poseXYZYaw(m.x(), m.y(), m.z()));
  world_->setBasePose(machine_, poseXYZYaw(m.x(), m.y() + 0.22, 0));
  goal_ = g;
}

bool CoffeePullTask::successPredicate() const { return within(mug(), goal_, 0.07); }

Eigen::VectorXd CoffeePullTask::objectState() const {
  Eigen::VectorXd s(6);
  s << mug(), goal_;
  return s;
}

Eigen::VectorXd CoffeePullTask::expertAction() {
  // Meta-World's policy (gain 10): above the mug, down to it, close (effort 0.7), then to the goal.
  // Here (gain 25): over the grasp point and down onto it in one move (the hover falls as the hand
  // lines up within 2.5 cm to 4 mm), the gripper closing gradually over the last 2 cm; once closed
  // on the mug, it lifts the mug 3 cm and carries it to the goal.
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d m = mug();
  const Eigen::Vector3d g = m + kGrasp;
  const double opening = robot().gripperOpening(*world_);
  if (holding(opening, 2 * kMugRadius, 0.01, (h - g).norm(), 0.03)) {
    // Up first, then across: the sideways move fades in as the mug leaves the table, so that its
    // bottom does not drag and turn it in the fingers (the pads hold a turn about their normal weakly).
    Eigen::Vector3d to_goal = goal_ - m;
    to_goal.head<2>() *= smoothstep(0.005, 0.02, m.z());
    to_goal.z() = kLift - m.z();
    return expertMove(h + to_goal, 25, kGripClose);
  }
  const double lateral = (h.head<2>() - g.head<2>()).norm();
  const double from_grasp = std::max(0.0, h.z() - g.z()) + 2 * std::max(0.0, lateral - 0.01);
  const double grip = 1 - 2 * smoothstep(0.003, 0.02, from_grasp);
  return expertMove(g + Eigen::Vector3d(0, 0, funnelHeight(lateral, 0.07, 0.004, 0.025)), 25, grip);
}

}  // namespace mb
