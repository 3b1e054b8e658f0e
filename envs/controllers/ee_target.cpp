#include "envs/controllers/ee_target.h"

namespace mb {

Eigen::Isometry3d commandedGraspPose(const Robot& robot, const World& world, double max_lag) {
  Eigen::Isometry3d commanded = robot.config().base_pose * robot.chain().forward(robot.armTargets(world));
  const Eigen::Vector3d measured = robot.graspPose(world).translation();
  const Eigen::Vector3d lag = commanded.translation() - measured;
  if (lag.norm() > max_lag) commanded.translation() = measured + lag * (max_lag / lag.norm());
  return commanded;
}

}  // namespace mb
