#include "envs/tasks/robosuite/panda_lift.h"

#include "envs/tasks/expert.h"
#include "envs/tasks/parts.h"
#include "envs/tasks/samplers.h"

#include <cmath>

namespace mb {

PandaLiftTask::PandaLiftTask() : RoboSuiteTask("robosuite/panda-lift", 80) {
  cube_ = addAssetBody(*building_, "cube", "objects/cube.urdf", poseXYZYaw(0, 0, kTableTop + kHalf), false, 1.0);
  info_.cameras = {"agentview"};
  finalizeRoboSuite({roboSuiteAgentView()});
}

void PandaLiftTask::resetTask(std::mt19937_64& rng) {
  resetRobot();
  // robosuite's placement: x, y in [-0.03, 0.03], any rotation about z.
  const Eigen::Vector3d p = sampleUniform(rng, {-0.03, -0.03, 0}, {0.03, 0.03, 0});
  const double yaw = sampleUniform(rng, 0.0, 2 * M_PI);
  world_->setBasePose(cube_, poseXYZYaw(p.x(), p.y(), kTableTop + kHalf, yaw));
}

bool PandaLiftTask::successPredicate() const { return cube().translation().z() - kHalf > kTableTop + 0.04; }

Eigen::VectorXd PandaLiftTask::objectState() const {
  const Eigen::Isometry3d c = cube();
  Eigen::VectorXd s(7);
  s.head<3>() = c.translation();
  s.tail<4>() = Eigen::Quaterniond(c.linear()).coeffs();
  return s;
}

Eigen::VectorXd PandaLiftTask::expertAction() {
  const Eigen::Isometry3d c = cube();
  const Eigen::Isometry3d t = tcp();
  // Gripper pointing down, fingers across the cube faces: the cube's yaw folded into [-pi/4, pi/4].
  const Eigen::Vector3d cx = c.linear().col(0);
  double yaw = std::atan2(cx.y(), cx.x());
  yaw = std::remainder(yaw, M_PI / 2);
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d cp = c.translation();
  const Eigen::Vector3d tp = t.translation();
  const double xy = (tp.head<2>() - cp.head<2>()).norm();
  const double dz = tp.z() - cp.z();
  const double opening = robot_->gripperOpening(*world_);
  if (opening < 2 * kHalf + 0.006 && xy < 0.03 && std::abs(dz) < 0.04) {
    goal.linear() = t.linear();  // holding it: keep the grip's orientation
    goal.translation() = Eigen::Vector3d(cp.x(), cp.y(), kTableTop + 0.2);
    if (opening > 2 * kHalf + 0.0015) goal.translation() = tp;  // still squeezing: wait
    return expertMove(goal, 0.4, kGripClose, 0.6);                // lift
  }
  if (xy < 0.008 && std::abs(dz) < 0.012) {
    goal.translation() = cp;  // around it: close
    return expertMove(goal, 0.4, kGripClose);
  }
  const Eigen::AngleAxisd rot_err(goal.linear() * t.linear().transpose());
  if (xy < 0.008 && rot_err.angle() < 0.1) {
    goal.translation() = cp;  // aligned above it: descend, slowly
    return expertMove(goal, 0.4, kGripOpen, 0.4);
  }
  if (dz < 0.04 && xy > 0.012) {
    goal.translation() = Eigen::Vector3d(tp.x(), tp.y(), cp.z() + 0.08);  // low but off: rise first
    return expertMove(goal, 0.4, kGripOpen);
  }
  goal.translation() = Eigen::Vector3d(cp.x(), cp.y(), std::max(tp.z(), cp.z() + 0.06));  // above it
  return expertMove(goal, 0.4, kGripOpen);
}

}  // namespace mb
