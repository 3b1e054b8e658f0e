#include "envs/tasks/robosuite/panda_pick_place_can.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>

namespace mb {

namespace {
const TaskRegistration kRegistration("robosuite/panda-pick-place-can",
                                     [] { return std::make_unique<PandaPickPlaceCanTask>(); });

// robosuite's bins (bins_arena.xml, pick_place.py): bin1 (source) at (0.1, -0.25, 0.8), bin2
// (target) at (0.1, 0.28, 0.8); floors 0.04 thick centred there (tops at 0.82), walls up to 0.9.
const Eigen::Vector3d kSourceBin(0.1, -0.25, 0.8);
const Eigen::Vector3d kTargetBin(0.1, 0.28, 0.8);
constexpr double kFloorTop = 0.82;   ///< m, world z of the bins' floors
constexpr double kWallTop = 0.9;     ///< m, world z of the bins' walls and dividers
// The can's compartment of bin2 (pick_place.py's not_in_bin for the can): bin2 + (0 .. 0.195, 0 .. 0.245).
const Eigen::Vector2d kCompartmentLow(0.1, 0.28);
const Eigen::Vector2d kCompartmentHigh(0.295, 0.525);
const Eigen::Vector3d kCompartmentCentre(0.1975, 0.4025, kFloorTop);
// Where the expert carries the can (tcp, m, world): in the compartment's corner nearest the robot,
// the can 4 cm clear of the x divider and 3.5 cm of the y divider. The compartment's centre lies
// 0.86 m from the base horizontally, beyond what the hand reaches pointing down (about 0.816 m at
// the carry height); this point is 0.812 m from it.
const Eigen::Vector2d kDropPoint(0.175, 0.35);
constexpr double kCarry = 0.98;  ///< m, tcp height while carrying: the can's bottom about 4 cm over the walls
// The gripper's command while it carries the can: an opening target of 4 cm, 1 cm inside the
// 5 cm can, which holds it. The fingers let go where the command passes -0.25 (a 5 cm target),
// so a command halfway between carrying and open (-1) already lets go: a cloned policy that
// hesitates over the compartment releases the can (closed, 1, as before revision 5, it held it).
constexpr double kCarryGrip = 0.0;

// robosuite's "bins" robot offset: base at (-0.5, -0.1), root height 0.912.
RoboSuiteArm pandaAtBins() {
  RoboSuiteArm a = pandaAtTable();
  a.base_pose = poseXYZYaw(-0.5, -0.1, 0.912);
  a.workspace.low = Eigen::Vector3d(-0.3, -0.55, kFloorTop + 0.015);
  a.workspace.high = Eigen::Vector3d(0.35, 0.6, 1.3);
  return a;
}

Camera binsAgentView() {
  // robosuite's bins arena: agentview pos (1.0, 0, 1.75), quat wxyz (0.653, 0.271, 0.271, 0.653),
  // which looks along (-0.708, 0, -0.706) (44.9 degrees down); fovy MuJoCo's 45 degrees.
  return roboSuiteAgentView(Eigen::Vector3d(1.0, 0.0, 1.75), Eigen::Vector3d(-0.708, 0.0, -0.706), 1.0);
}
}  // namespace

PandaPickPlaceCanTask::PandaPickPlaceCanTask()
    : RoboSuiteTask("robosuite/panda-pick-place-can", 150, RoboSuiteArena::Empty, {pandaAtBins()}) {
  addAssetBody(*building_, "bins", "objects/bins_robosuite.urdf", Eigen::Isometry3d::Identity(), true, 1.0);
  can_ = addAssetBody(*building_, "can", "objects/can.urdf",
                      poseXYZYaw(kSourceBin.x(), kSourceBin.y(), kFloorTop + kHalfHeight), false, 0.95);
  // robosuite's can has torsional friction 0.3 and rolling friction 0.1 (condim 4): held between
  // two flat pads it cannot pivot about the line through the contacts, and lying it does not roll.
  building_->bodies[can_].spinning_friction = 0.3;
  building_->bodies[can_].rolling_friction = 0.1;
  info_.cameras = {"agentview"};
  finalizeRoboSuite({binsAgentView()});
  info_.revision = 5;  // 5: carried at a half-closed command (docs/robosuite.md; demos cached before differ)
}

void PandaPickPlaceCanTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // robosuite's placement: x +-0.145, y +-0.195 around bin1, shrunk by the can's radius 0.025 on
  // each side (ensure_object_boundary_in_range), any rotation about z, standing on the floor.
  const Eigen::Vector3d p = kSourceBin + sampleUniform(rng, {-0.12, -0.17, 0}, {0.12, 0.17, 0});
  const double yaw = sampleUniform(rng, 0.0, 2 * M_PI);
  world_->setBasePose(can_, poseXYZYaw(p.x(), p.y(), kFloorTop + kHalfHeight, yaw));
}

bool PandaPickPlaceCanTask::inCompartment(const Eigen::Vector3d& p, double margin) {
  return p.x() > kCompartmentLow.x() + margin && p.x() < kCompartmentHigh.x() - margin &&
         p.y() > kCompartmentLow.y() + margin && p.y() < kCompartmentHigh.y() - margin;
}

bool PandaPickPlaceCanTask::successPredicate() const {
  // robosuite: the can strictly inside its compartment, bin2's z < z < bin2's z + 0.1, and released
  // (1 - tanh(10 d) < 0.6 for the grip site's distance d to the can, i.e. d > 0.0424 m).
  const Eigen::Vector3d c = can().translation();
  const bool inside = inCompartment(c, 0) && c.z() > kTargetBin.z() && c.z() < kTargetBin.z() + 0.1;
  return inside && (tcp().translation() - c).norm() > 0.0424;
}

Eigen::VectorXd PandaPickPlaceCanTask::objectState() const {
  const Eigen::Isometry3d c = can();
  Eigen::VectorXd s(12);
  s.head<3>() = c.translation();
  s.segment<3>(3) = c.linear().col(2);
  s.segment<3>(6) = c.translation() - tcp().translation();
  s.segment<3>(9) = kCompartmentCentre;
  return s;
}

Eigen::VectorXd PandaPickPlaceCanTask::expertAction() {
  const Eigen::Isometry3d t = tcp();
  const Eigen::Vector3d tp = t.translation();
  const Eigen::Vector3d cp = can().translation();
  const double opening = robots_.robot(0).gripperOpening(*world_);
  // The approach axis kept straight down; the can is round, so the fingers' yaw is free.
  const Eigen::Vector3d tilt = t.linear().col(2).cross(Eigen::Vector3d(0, 0, -1));
  const double to_can = (tp - cp).norm();
  if (holding(opening, 2 * kRadius, 0.015, to_can, 0.04)) {
    // Up out of the source bin first (the move towards the drop point grows as the can's bottom
    // clears the walls), then over to the drop point at the carry height. The move along y is
    // capped at a 10 cm lead, so x lines up first and every carry ends along +y on the same line.
    // The gripper's command ramps from carrying (kCarryGrip) to open as the can's centre passes
    // y 0.305 .. 0.37 (about two policy steps of the carry), crossing the can's width (-0.25) at
    // y 0.326, 1.1 cm clear of the y divider, with its centre past x 0.115 .. 0.125 (over its
    // compartment), so that an overshoot opens it too.
    const double clear = smoothstep(kWallTop + 0.005, kWallTop + 0.03, cp.z() - kHalfHeight);
    Eigen::Vector2d to_drop = kDropPoint - tp.head<2>();
    to_drop.y() = std::min(to_drop.y(), 0.1);
    const Eigen::Vector2d xy = tp.head<2>() + clear * to_drop;
    const double release = smoothstep(0.305, 0.37, cp.y()) * smoothstep(0.115, 0.125, cp.x());
    return expertMove({xy.x(), xy.y(), kCarry}, tilt, 0.35, kCarryGrip - (kCarryGrip - kGripOpen) * release, 0.5);
  }
  // Let go over the compartment (or the can already in it): open and rise to the carry height.
  if (inCompartment(cp, -0.02)) return expertMove({tp.x(), tp.y(), kCarry}, tilt, 0.5, kGripOpen, 0.5);
  // Over the can and down onto it in one move (the hover height falls as the tcp comes within
  // 4 cm .. 6 mm of the can's axis), aiming 2 cm below its centre so that the last centimetres
  // of the descent stay a large move, the gripper closing gradually from 2.5 cm .. 5 mm above
  // the centre.
  const double lateral = (tp.head<2>() - cp.head<2>()).norm();
  const double misalignment = smoothstep(0.006, 0.04, lateral);
  const double from_grasp = std::max(0.0, tp.z() - cp.z()) + 2 * std::max(0.0, lateral - 0.012);
  const double grip = 1 - 2 * smoothstep(0.005, 0.025, from_grasp);
  return expertMove({cp.x(), cp.y(), cp.z() - 0.02 + 0.08 * misalignment}, tilt, 0.35, grip, 0.3);
}

}  // namespace mb
