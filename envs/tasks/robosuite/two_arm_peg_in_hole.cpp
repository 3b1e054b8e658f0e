#include "envs/tasks/robosuite/two_arm_peg_in_hole.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <cmath>

namespace mb {

namespace {
const TaskRegistration kPanda("robosuite/panda-two-arm-peg-in-hole",
                             [] { return std::make_unique<TwoArmPegInHoleTask>(RoboSuiteRobot::Panda); });
const TaskRegistration kJaco("robosuite/jaco-two-arm-peg-in-hole",
                             [] { return std::make_unique<TwoArmPegInHoleTask>(RoboSuiteRobot::Jaco); });

constexpr double kPegRadius = 0.0225;   ///< m, objects/peg.urdf
constexpr double kPegCentre = 0.11;     ///< m from the peg arm's grasp frame along its z to the peg's centre
constexpr double kPegTip = kPegCentre + 0.13;  ///< m from the grasp frame to the peg's far end
constexpr double kPlateCentre = 0.15;   ///< m from the hole arm's grasp frame along its z to the hole's centre
constexpr double kPlateHalf = 0.01;     ///< m, half the plate's thickness
constexpr double kClearance = 0.04;     ///< m the expert keeps the peg's tip above the plate until over the hole
constexpr double kJointNoise = 0.02;    ///< rad, robosuite's initial joint noise (Gaussian)

/// Gripper effort that puts each of the Panda's fingers `half_width` (m) from the middle (its 0.04 m
/// travel per finger).
double pandaGripOn(double half_width) { return 1 - 2 * half_width / 0.04; }

/// Where the expert brings the hole (m, world): level, beside the hole arm's start (the Panda's),
/// or between the two bases (the Jaco's: at y 0.14 the peg arm, hand down, stopped 5 cm short).
Eigen::Vector3d holeGoal(RoboSuiteRobot robot) {
  return robot == RoboSuiteRobot::Panda ? Eigen::Vector3d(0.10, 0.14, 0.90) : Eigen::Vector3d(0.10, 0.0, 0.90);
}
}  // namespace

TwoArmPegInHoleTask::TwoArmPegInHoleTask(RoboSuiteRobot robot)
    : RoboSuiteTask("robosuite/" + roboSuiteRobotName(robot) + "-two-arm-peg-in-hole", 80, RoboSuiteArena::Empty,
                    opposedArms(robot)),
      robot_(robot) {
  // The peg along the grasp frame's z, from 2 cm behind it (between the finger pads) to 0.24 m
  // out; robosuite welds it to the hand flange, spanning 0 .. 0.26 m along the hand's z.
  Eigen::Isometry3d peg = Eigen::Isometry3d::Identity();
  peg.translation() = Eigen::Vector3d(0, 0, kPegCentre);
  const Robot& r0 = robots_.robot(0);
  const Robot& r1 = robots_.robot(1);
  peg_link_ = weldAsset(*building_, r0.body(), r0.graspLink(), "objects/peg.urdf", peg);
  // The plate held by its edge between the finger pads, its normal along the grasp frame's y (the
  // fingers' axis), the hole's centre 0.15 m out along z: robosuite's attachment (plate x to hand
  // -x, plate y to hand z, normal to hand y, hole 0.17 m out from the flange).
  Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
  plate.translation() = Eigen::Vector3d(0, 0, kPlateCentre);
  plate.linear().col(0) = -Eigen::Vector3d::UnitX();
  plate.linear().col(1) = Eigen::Vector3d::UnitZ();
  plate.linear().col(2) = Eigen::Vector3d::UnitY();
  plate_link_ = weldAsset(*building_, r1.body(), r1.graspLink(), "objects/hole_plate.urdf", plate);

  // robosuite's home holds the hand 7.5 degrees off vertical (its sixth joint at pi - 0.2): the
  // peg arm's goal is its home orientation tipped onto the vertical (the peg straight down).
  const Eigen::Matrix3d home0 = (r0.config().base_pose * r0.chain().forward(r0.config().home)).linear();
  peg_arm_rotation_ = Eigen::Quaterniond::FromTwoVectors(home0.col(2), -Eigen::Vector3d::UnitZ()) * home0;
  // The hole arm turns its grasp frame by 90 degrees about world y from its home, tipped so that
  // the plate's normal (grasp y) is vertical: the plate level, the hand pointing along world -x
  // (towards the camera's side, so that agentview does not see it behind the peg arm's hand).
  const Eigen::Matrix3d home1 = (r1.config().base_pose * r1.chain().forward(r1.config().home)).linear();
  // The Jaco turns the other way, its hand pointing along +x on the plate's far side (behind the peg
  // arm's hand in agentview): turned towards -x its hole arm got stuck short of the goal.
  const double turn = robot == RoboSuiteRobot::Panda ? M_PI / 2 : -M_PI / 2;
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()) * home1;
  const Eigen::Vector3d vertical = std::copysign(1.0, turned.col(1).z()) * Eigen::Vector3d::UnitZ();
  hole_arm_goal_.linear() = Eigen::Quaterniond::FromTwoVectors(turned.col(1), vertical) * turned;
  hole_goal_ = holeGoal(robot);
  hole_arm_goal_.translation() = hole_goal_ - kPlateCentre * hole_arm_goal_.linear().col(2);

  info_.cameras = {"agentview"};
  info_.revision = 1;
  finalizeRoboSuite({roboSuiteTwoArmAgentView()});
}

void TwoArmPegInHoleTask::resetTask(std::mt19937_64& rng) {
  // robosuite's start: each arm at its home with Gaussian noise of 0.02 rad on every joint; the
  // fingers on the welded peg and plate.
  for (int i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_.robot(i);
    Eigen::VectorXd q = r.config().home;
    for (Eigen::Index k = 0; k < q.size(); ++k) q[k] += kJointNoise * sampleNormal(rng);
    r.resetArm(*world_, q);
    const double half = i == 0 ? kPegRadius : kPlateHalf;
    if (robot_ == RoboSuiteRobot::Panda) {
      r.resetFingers(*world_, Eigen::VectorXd::Constant(r.fingerCount(), half));
    } else {
      const double e = gripOn(i, 2 * half);
      r.resetFingers(*world_, r.fingersClosed() + (r.fingersOpen() - r.fingersClosed()) * 0.5 * (1 - e));
    }
  }
}

double TwoArmPegInHoleTask::gripOn(int arm, double width) const {
  if (robot_ == RoboSuiteRobot::Panda) return pandaGripOn(width / 2);
  return robots_.robot(arm).effortForGap(width);
}

TwoArmPegInHoleTask::Alignment TwoArmPegInHoleTask::alignment() const {
  const Eigen::Isometry3d p = peg();
  const Eigen::Vector3d v = p.linear().col(2);
  const Eigen::Vector3d rel = holeCentre() - p.translation();
  return {rel.dot(v), v.cross(rel).norm(), std::abs(plate().linear().col(2).dot(v))};
}

bool TwoArmPegInHoleTask::successPredicate() const {
  const Alignment a = alignment();
  return a.d < 0.06 && a.t >= -0.12 && a.t <= 0.14 && a.cos > 0.95;
}

Eigen::VectorXd TwoArmPegInHoleTask::objectState() const {
  const Eigen::Isometry3d p = peg(), h = plate();
  const Eigen::Vector3d c = holeCentre();
  const Alignment a = alignment();
  Eigen::VectorXd s(18);
  s.head<3>() = p.translation();
  s.segment<3>(3) = p.linear().col(2);
  s.segment<3>(6) = c;
  s.segment<3>(9) = h.linear().col(2);
  s.segment<3>(12) = c - p.translation();
  s[15] = a.t;
  s[16] = a.d;
  s[17] = a.cos;
  return s;
}

Eigen::VectorXd TwoArmPegInHoleTask::expertAction() {
  // The hole arm: to its goal, the plate turning level. Gains above 0.4 set the arm with the plate
  // oscillating (the servos lag a step behind their targets).
  const Eigen::Isometry3d t1 = tcp(1);
  const Eigen::AngleAxisd e1(hole_arm_goal_.linear() * t1.linear().transpose());
  Eigen::VectorXd a(14);
  a.tail<7>() = expertMove(hole_arm_goal_.translation(), e1.angle() * e1.axis(), 0.4, gripOn(1, 2 * kPlateHalf), 0.6, 1);

  // The peg arm: keep the peg pointing down; wait at the height it will pass over the plate
  // until the hole is level and in place, then over the hole (once the tip clears the plate) and
  // down through it (the descent funnels in as the peg lines up).
  const Eigen::Isometry3d t0 = tcp(0);
  const Eigen::Vector3d p0 = t0.translation();
  const Eigen::AngleAxisd e0(peg_arm_rotation_ * t0.linear().transpose());
  const Eigen::Isometry3d h = plate();
  const double level = smoothstep(0.85, 0.97, std::abs(h.linear().col(2).z()));
  const double placed = 1 - smoothstep(0.02, 0.06, (h.translation() - hole_goal_).norm());
  const double ready = level * placed;
  // Above: the tip kClearance over the plate; inserted: the peg's centre at the hole's centre.
  const double standoff = kPegTip - kPegCentre + kPlateHalf + kClearance;
  const double lateral = (p0 - h.translation()).head<2>().norm();
  const double wait_z = hole_goal_.z() + kPegCentre + standoff;
  const double over_z = h.translation().z() + kPegCentre + standoff * funnelHeight(lateral, 1.0, 0.005, 0.03);
  const double tip_clear = smoothstep(0.005, 0.025, p0.z() - kPegTip - h.translation().z() - kPlateHalf);
  const double in_column = 1 - smoothstep(0.01, 0.03, lateral);
  const double across = ready * std::max(tip_clear, in_column);
  Eigen::Vector3d target;
  target.head<2>() = p0.head<2>() + across * (h.translation().head<2>() - p0.head<2>());
  target.z() = wait_z + ready * (over_z - wait_z);
  a.head<7>() = expertMove(target, e0.angle() * e0.axis(), 0.4, gripOn(0, 2 * kPegRadius), 0.6, 0);
  return a;
}

}  // namespace mb
