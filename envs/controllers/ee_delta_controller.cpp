#include "envs/controllers/ee_delta_controller.h"

#include "envs/controllers/ee_target.h"

namespace mb {

EndEffectorDeltaController::EndEffectorDeltaController(const Robot& robot, const Workspace& workspace, double step,
                                                       const Eigen::Matrix3d& orientation)
    : robot_(robot), workspace_(workspace), step_(step), orientation_(orientation) {}

void EndEffectorDeltaController::apply(World& world, const Eigen::Vector4d& action) const {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = orientation_;
  target.translation() = workspace_.clip(commandedTcpPose(robot_, world).translation() + step_ * action.head<3>());
  robot_.commandArm(world, robot_.inverseKinematics(world, target, true));
  robot_.commandFingers(world, Robot::kFingerTravel * 0.5 * (1.0 - action[3]));
}

}  // namespace mb
