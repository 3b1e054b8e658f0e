#include "envs/controllers/osc_pose_controller.h"

#include "envs/controllers/ee_target.h"

namespace mb {

OscPoseController::OscPoseController(const Robot& robot, const Workspace& workspace, double max_translation,
                                     double max_rotation)
    : robot_(robot), workspace_(workspace), max_translation_(max_translation), max_rotation_(max_rotation) {}

void OscPoseController::apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const {
  const Eigen::Isometry3d base = commandedGraspPose(robot_, world);
  Eigen::Isometry3d target = base;
  target.translation() = workspace_.clip(base.translation() + max_translation_ * action.head<3>());
  const Eigen::Vector3d rot = max_rotation_ * action.segment<3>(3);
  if (rot.norm() > 1e-12) target.linear() = Eigen::AngleAxisd(rot.norm(), rot.normalized()) * base.linear();
  robot_.commandArm(world, robot_.inverseKinematics(world, target, true));
  robot_.commandGripper(world, action[6]);
}

}  // namespace mb
