#include "envs/tasks/robosuite/lift.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/registry.h"
#include "envs/tasks/samplers.h"

#include <cmath>

namespace mb {

namespace {
const TaskRegistration kPanda("robosuite/panda-lift", [] { return std::make_unique<LiftTask>(RoboSuiteRobot::Panda); });
const TaskRegistration kJaco("robosuite/jaco-lift", [] { return std::make_unique<LiftTask>(RoboSuiteRobot::Jaco); });
}  // namespace

LiftTask::LiftTask(RoboSuiteRobot robot)
    : RoboSuiteTask("robosuite/" + roboSuiteRobotName(robot) + "-lift", 80, RoboSuiteArena::Table, {armAtTable(robot)}) {
  cube_ = addAssetBody(*building_, "cube", "objects/cube.urdf", poseXYZYaw(0, 0, kTableTop + kHalf), false, 1.0);
  info_.cameras = {"agentview"};
  finalizeRoboSuite({roboSuiteAgentView()});
}

void LiftTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // robosuite's placement: x, y in [-0.03, 0.03], any rotation about z.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.03, -0.03, 0}, {0.03, 0.03, 0});
  const double yaw = sampleUniform(rng, 0.0, 2 * M_PI);
  world_->setBasePose(cube_, poseXYZYaw(p.x(), p.y(), kTableTop + kHalf, yaw));
}

bool LiftTask::successPredicate() const { return cube().translation().z() - kHalf > kTableTop + 0.04; }

double LiftTask::yawOf(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

double LiftTask::graspYawError() const {
  return std::remainder(yawOf(cube().linear()) - yawOf(tcp().linear()), M_PI / 2);
}

Eigen::VectorXd LiftTask::objectState() const {
  const Eigen::Isometry3d c = cube();
  const double yaw = yawOf(c.linear());
  Eigen::VectorXd s(10);
  s.head<3>() = c.translation();
  s.segment<2>(3) = symmetricAngleFeatures(yaw, 4);
  s.segment<3>(5) = c.translation() - tcp().translation();
  s.segment<2>(8) = symmetricAngleFeatures(yaw - yawOf(tcp().linear()), 4);
  return s;
}

Eigen::VectorXd LiftTask::expertAction() {
  const Eigen::Isometry3d t = tcp();
  const Eigen::Vector3d tp = t.translation();
  const Eigen::Vector3d cp = cube().translation();
  const double opening = gripperGap();
  // Orientation: the approach axis back to straight down, and the fingers turned onto the nearest
  // pair of cube faces at a rate sin(4 d) / 4 of the yaw difference d: equal to d near alignment,
  // smooth everywhere (the cube's four-fold symmetry used continuously).
  const Eigen::Vector3d tilt = t.linear().col(2).cross(Eigen::Vector3d(0, 0, -1));
  const double d = graspYawError();
  const double lateral = (tp.head<2>() - cp.head<2>()).norm();
  // Closed on the cube (the opening at most 2 cm wider than the cube, which may turn in the
  // fingers): lift, turning no more (the cube turns with the fingers).
  const double to_cube = (tp - cp).norm();
  if (holding(opening, 2 * kHalf, 0.02, to_cube, 0.03))
    return expertMove({tp.x(), tp.y(), kTableTop + 0.3}, tilt, 0.5, kGripClose, 0.35);
  // Over the cube and down onto it in one move: the hover height falls as the fingers line up,
  // and the gripper closes gradually over the last 2 cm (open above, closed at the grasp point),
  // so that the command is a smooth function of the state rather than a switch on a 1 cm band.
  const double misalignment = std::max(smoothstep(0.006, 0.04, lateral), smoothstep(0.05, 0.2, std::abs(d)));
  // The yaw turn fades out as the fingers close onto the cube.
  const double turn = std::sin(4 * d) / 4 * smoothstep(0.0, 0.01, opening - 2 * kHalf);
  const Eigen::Vector3d rotation = tilt + Eigen::Vector3d::UnitZ() * turn;
  const double from_grasp = std::max(0.0, tp.z() - cp.z()) + 2 * std::max(0.0, lateral - 0.012);
  const double grip = 1 - 2 * smoothstep(0.002, 0.02, from_grasp);
  return expertMove({cp.x(), cp.y(), cp.z() + 0.08 * misalignment}, rotation, 0.35, grip, 0.3);
}

}  // namespace mb
