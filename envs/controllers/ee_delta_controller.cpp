#include "envs/controllers/ee_delta_controller.h"

#include "envs/controllers/ee_target.h"

namespace mb {

EndEffectorDeltaController::EndEffectorDeltaController(const Robot& robot, const Workspace& workspace, double step,
                                                       const Eigen::Matrix3d& orientation)
    : robot_(robot), workspace_(workspace), step_(step), orientation_(orientation) {}

void EndEffectorDeltaController::apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.linear() = orientation_;
  target.translation() = workspace_.clip(commandedGraspPose(robot_, world).translation() + step_ * action.head<3>());
  robot_.commandArm(world, robot_.inverseKinematics(world, target, true));
  robot_.commandGripper(world, action[3]);
}

}  // namespace mb
