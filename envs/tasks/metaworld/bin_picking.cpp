#include "envs/tasks/metaworld/bin_picking.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/predicates.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>

namespace mb {

namespace {
const TaskRegistration kRegistration("metaworld/bin-picking", [] { return std::make_unique<BinPickingTask>(); });
constexpr double kHalf = 0.02;           ///< cube half size (m), assets/objects/bin_cube.urdf
constexpr double kFloor = 0.01;          ///< bin floor thickness (m), assets/objects/bins.urdf
const Eigen::Vector3d kBins(0, 0.7, 0);  ///< the bins' frame (m, world): bins at x -0.12 and 0.12
constexpr double kCarry = 0.13;          ///< cube height while crossing (m): its bottom 5 cm above the walls (0.06)
constexpr double kPlace = 0.035;         ///< cube height where it is held in the goal bin (m), 5 mm above its floor
/// Gripper effort while approaching: fingers 2.5 cm apart each, 5 mm clear of the cube on either
/// side; fully open, the fingers (1.8 cm thick) would reach the bin's front or back wall.
constexpr double kApproachGrip = -0.25;
}  // namespace

BinPickingTask::BinPickingTask() : MetaWorldTask("metaworld/bin-picking", 175, downward(true)) {
  // Fingers along y: they open towards the bins' front and back walls, which the cube's placement
  // range keeps them clear of (the side walls are nearer the cube).
  bins_ = addAssetBody(*building_, "bins", "objects/bins.urdf", poseXYZYaw(kBins.x(), kBins.y(), kBins.z()), true, 1.0);
  cube_ = addAssetBody(*building_, "bin_cube", "objects/bin_cube.urdf", poseXYZYaw(-0.12, 0.7, kFloor + kHalf), false,
                       1.0);
  hand_init_ = Eigen::Vector3d(0, 0.6, 0.2);  // Meta-World's hand_init for this task
  info_.cameras = {"corner"};
  finalizeMetaWorld({metaWorldCorner("corner")});
}

Eigen::Vector3d BinPickingTask::cube() const { return world_->linkPose(cube_, 0).translation(); }

void BinPickingTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // Meta-World's obj_low/high (-0.21, 0.65) .. (-0.03, 0.75) spans the start bin's inside for the
  // cube's centre; x is narrowed by the cube's half size so that it lies clear of the side walls,
  // y by 5 mm so that the fingers around it stay clear of the front and back walls.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.21 + kHalf, 0.655, 0.0}, {-0.03 - kHalf, 0.745, 0.0});
  world_->setBasePose(cube_, poseXYZYaw(p.x(), p.y(), kFloor + kHalf));
  goal_ = kBins + Eigen::Vector3d(0.12, 0, 0);
}

bool BinPickingTask::successPredicate() const { return within(cube(), goal_, 0.05); }

Eigen::VectorXd BinPickingTask::objectState() const {
  Eigen::VectorXd s(6);
  s << cube(), goal_;
  return s;
}

Eigen::VectorXd BinPickingTask::expertAction() {
  // Meta-World's policy (gain 25): down to the cube, grasp (effort 0.6), up to 0.15, over the goal
  // bin, down into it, holding on. Here (gain 25): over the cube and down onto it in one move (the
  // hover falls as the hand lines up within 2 cm to 3 mm), the gripper, open 5 mm either side of
  // the cube, closing gradually over the last 2 cm; once
  // closed on it: up, the move towards the goal bin fading in as the cube clears the walls, and
  // down into the goal bin as it comes over it.
  const Eigen::Vector3d h = hand();
  const Eigen::Vector3d c = cube();
  const double opening = robot().gripperOpening(*world_);
  if (holding(opening, 2 * kHalf, 0.005, (h - c).norm(), 0.03)) {
    // The hand, not the cube, is steered over the goal: the cube may shift along the fingers (up to
    // 2 cm, the two finger servos push equally hard), and chasing that shift makes it swing. The
    // sideways move starts once the cube clears the walls, or when the hand is over the goal bin.
    const Eigen::Vector2d to_goal = goal_.head<2>() - h.head<2>();
    const double across = std::max(smoothstep(0.07, 0.1, c.z()), 1 - smoothstep(0.03, 0.05, to_goal.norm()));
    const double height = kPlace + funnelHeight(to_goal.norm(), kCarry - kPlace, 0.01, 0.06);
    const Eigen::Vector3d move(across * to_goal.x(), across * to_goal.y(), height - c.z());
    return expertMove(h + move, 25, kGripClose);
  }
  const double lateral = (h.head<2>() - c.head<2>()).norm();
  const double from_grasp = std::max(0.0, h.z() - c.z()) + 2 * std::max(0.0, lateral - 0.01);
  const double grip = 1 - (1 - kApproachGrip) * smoothstep(0.003, 0.02, from_grasp);
  return expertMove(c + Eigen::Vector3d(0, 0, funnelHeight(lateral, 0.07, 0.003, 0.02)), 25, grip);
}

}  // namespace mb
