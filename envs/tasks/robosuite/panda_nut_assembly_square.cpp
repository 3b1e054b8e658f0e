#include "envs/tasks/robosuite/panda_nut_assembly_square.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>

namespace mb {

namespace {
// Not registered (no TaskRegistration): the expert succeeds on 160 of 200 held-out seeds and on 10
// of 100 with DART noise 0.1, too few for the upper bound's 25 noisy demonstrations
// (docs/robosuite.md). To measure it, register it here as lift.cpp does.

// robosuite's PegsArena: the table's top at z 0.82 (not the other tasks' 0.8), the square peg
// (peg1) a box of half size (0.016, 0.016, 0.1) centred at (0.23, 0.1, 0.85): its top at 0.95.
constexpr double kTop = 0.82;
const Eigen::Vector3d kPeg(0.23, 0.1, 0.85);
constexpr double kPegTop = 0.95;
constexpr double kNutHalf = 0.01;          ///< m, half the nut's thickness
constexpr double kHandleWidth = 0.03175;   ///< m, across the handle
constexpr double kGrasp = 0.06;            ///< m from the nut's centre along the handle to the grasp point
constexpr double kLift = kPegTop + 0.035;  ///< m, the nut's centre while it is carried over the peg

double yawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

// robosuite's Panda at the end of the table, its grasp-frame targets kept 1.1 cm over the table
// (the fingertips reach 1.1 cm below the tcp).
RoboSuiteArm pandaAtPegsTable() {
  RoboSuiteArm a = pandaAtTable();
  a.workspace.low.z() = kTop + 0.011;
  a.workspace.high.z() = kTop + 0.6;
  return a;
}
}  // namespace

PandaNutAssemblySquareTask::PandaNutAssemblySquareTask()
    : RoboSuiteTask("robosuite/panda-nut-assembly-square", 160, RoboSuiteArena::Empty, {pandaAtPegsTable()}) {
  addAssetBody(*building_, "table", "objects/table_robosuite_pegs.urdf", poseXYZYaw(0, 0, kTop), true, 1.0);
  nut_ = addAssetBody(*building_, "square_nut", "objects/square_nut.urdf", poseXYZYaw(-0.11, 0.17, 0.89), false,
                      0.95);
  // robosuite's nut: friction (0.95, 0.3, 0.1) with condim 4, as the can's (docs/robosuite.md).
  building_->bodies[nut_].spinning_friction = 0.3;
  building_->bodies[nut_].rolling_friction = 0.1;
  info_.cameras = {"agentview"};
  finalizeRoboSuite({roboSuiteAgentView()});
  resetRobot();  // reset() restores the initial state first
  home_yaw_ = yawOf(tcp().linear());
}

void PandaNutAssemblySquareTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // robosuite's placement: x in [-0.115, -0.11], y in [0.11, 0.225], any rotation about z, the
  // nut's centre at z 0.89 (z_offset 0.02 over the table, less its bottom site at -0.05): it falls
  // about 6 cm onto the table.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.115, 0.11, 0}, {-0.11, 0.225, 0});
  const double yaw = sampleUniform(rng, 0.0, 2 * M_PI);
  world_->setBasePose(nut_, poseXYZYaw(p.x(), p.y(), 0.89, yaw));
}

bool PandaNutAssemblySquareTask::successPredicate() const {
  // robosuite's on_peg: abs(dx), abs(dy) < 0.03 from the peg, z < table top + 0.05; and released
  // (1 - tanh(10 d) < 0.6 for the grip site's distance d to the nut's centre, i.e. d > 0.0424 m).
  const Eigen::Vector3d n = nut().translation();
  const bool on_peg = std::abs(n.x() - kPeg.x()) < 0.03 && std::abs(n.y() - kPeg.y()) < 0.03 && n.z() < kTop + 0.05;
  return on_peg && (tcp().translation() - n).norm() > 0.0424;
}

Eigen::Vector3d PandaNutAssemblySquareTask::graspPoint() const { return nut() * Eigen::Vector3d(kGrasp, 0, 0); }

double PandaNutAssemblySquareTask::graspYawError() const {
  return std::remainder(yawOf(nut().linear()) - yawOf(tcp().linear()), M_PI);
}

double PandaNutAssemblySquareTask::placeTurn() const {
  // The nut ends at yaw pi/2, pi or 3 pi/2 (the handle pointing along +x, yaw 0, would put the tcp
  // 0.86 m from the arm's base, beyond its reach), the one nearest the gripper's yaw now among those
  // that leave the gripper within 3 pi/4 of its yaw at home (the joint limits). The gripper's yaw
  // relative to the nut stays as grasped, so the goal stays put while the nut turns towards it.
  const double hand = std::remainder(yawOf(tcp().linear()) - home_yaw_, 2 * M_PI);  // from home
  const double relative = yawOf(tcp().linear()) - yawOf(nut().linear());
  double goal = 0, best = 1e9;
  for (const double end : {M_PI / 2, M_PI, 3 * M_PI / 2}) {
    const double g = std::remainder(end + relative - home_yaw_, 2 * M_PI);
    if (std::abs(g) <= 3 * M_PI / 4 + 1e-9 && std::abs(g - hand) < best) {
      best = std::abs(g - hand);
      goal = g;
    }
  }
  return goal - hand;
}

Eigen::VectorXd PandaNutAssemblySquareTask::objectState() const {
  const Eigen::Isometry3d n = nut();
  const double yaw = yawOf(n.linear());
  Eigen::VectorXd s(18);
  s.head<3>() = n.translation();
  s.segment<2>(3) = symmetricAngleFeatures(yaw, 1);
  s.segment<3>(5) = graspPoint() - tcp().translation();
  s.segment<2>(8) = symmetricAngleFeatures(graspYawError(), 2);
  s.segment<3>(10) = kPeg - n.translation();
  s.segment<2>(13) = symmetricAngleFeatures(yaw, 4);
  s[15] = placeTurn();
  s.segment<2>(16) = Eigen::Vector2d(std::sin(s[15]), std::cos(s[15]));
  return s;
}

Eigen::VectorXd PandaNutAssemblySquareTask::expertAction() {
  const Eigen::Isometry3d t = tcp();
  const Eigen::Vector3d tp = t.translation();
  const Eigen::Vector3d np = nut().translation();
  const Eigen::Vector3d gp = graspPoint();
  const double opening = robots_.robot(0).gripperOpening(*world_);
  // The approach axis kept straight down throughout.
  const Eigen::Vector3d tilt = t.linear().col(2).cross(Eigen::Vector3d(0, 0, -1));
  const double bottom = np.z() - kNutHalf;
  const double lateral = (kPeg.head<2>() - np.head<2>()).norm();  // the nut's centre off the peg's axis
  if (holding(opening, kHandleWidth, 0.015, (tp - gp).norm(), 0.03)) {
    // Up until the nut's underside clears the peg's top by 2.5 cm; across once it is off the table
    // (within 12 cm of the peg only as it clears the peg's top); turning the nut (once off the
    // table, at most 0.6 rad ahead) onto the peg's sides; over the peg, down as the nut lines up in
    // position (3 .. 6 mm) and yaw (0.03 .. 0.08 rad); the gripper opens as the underside passes
    // 0.2 .. 1.2 cm below the peg's top (the nut around the peg), and the nut falls down it.
    const double lifted = smoothstep(kTop + 0.02, kTop + 0.05, bottom);
    const double clear =
        std::max(smoothstep(kPegTop + 0.002, kPegTop + 0.012, bottom), lifted * smoothstep(0.06, 0.12, lateral));
    const double yaw_error = std::abs(std::remainder(yawOf(nut().linear()), M_PI / 2));
    const double misalignment = std::max(smoothstep(0.003, 0.006, lateral), smoothstep(0.03, 0.08, yaw_error));
    const double nut_z = kPegTop - 0.02 + (kLift - kPegTop + 0.02) * misalignment;
    Eigen::Vector3d goal = tp;
    goal.head<2>() += clear * (kPeg.head<2>() - np.head<2>());
    goal.z() += nut_z - np.z();
    const double release =
        smoothstep(kPegTop - 0.002, kPegTop - 0.012, bottom) * (1 - smoothstep(0.012, 0.02, lateral));
    const double turn = lifted * std::clamp(placeTurn(), -0.6, 0.6);
    return expertMove(goal, tilt + Eigen::Vector3d::UnitZ() * turn, 0.3, 1 - 2 * release, 0.5);
  }
  // Let go of the nut on the peg (or falling down it): open and rise; while the nut is held up on
  // the peg (tilted, caught by friction), press its handle down with the palm (4.5 cm above the tcp).
  if (lateral < 0.02 && bottom < kPegTop - 0.01) {
    const double stuck = smoothstep(kTop + 0.045, kTop + 0.055, np.z());
    const Eigen::Vector3d rise(tp.x(), tp.y(), kPegTop + 0.06);
    const Eigen::Vector3d press(gp.x(), gp.y(), gp.z() - 0.05);
    return expertMove((1 - stuck) * rise + stuck * press, tilt, 0.5, kGripOpen, 0.5);
  }
  // Over the handle and down onto it in one move (the hover height, 6 cm, falls as the fingers line
  // up within 2 cm .. 5 mm and 0.2 .. 0.05 rad), turning at sin(2 d) / 2 onto the handle's sides;
  // the gripper closes gradually over the last 1.2 cm, with the fingertips at the table.
  const double d = graspYawError();
  const double off = (tp.head<2>() - gp.head<2>()).norm();
  const double misalignment = std::max(smoothstep(0.005, 0.02, off), smoothstep(0.05, 0.2, std::abs(d)));
  const double turn = std::sin(2 * d) / 2 * smoothstep(0.0, 0.01, opening - kHandleWidth);
  const double from_grasp = std::max(0.0, tp.z() - gp.z()) + 2 * std::max(0.0, off - 0.01);
  const double grip = 1 - 2 * smoothstep(0.003, 0.012, from_grasp);
  return expertMove({gp.x(), gp.y(), gp.z() - 0.002 + 0.06 * misalignment}, tilt + Eigen::Vector3d::UnitZ() * turn,
                    0.35, grip, 0.3);
}

}  // namespace mb
