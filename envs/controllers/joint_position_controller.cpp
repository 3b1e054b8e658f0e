#include "envs/controllers/joint_position_controller.h"

namespace mb {

JointPositionController::JointPositionController(const Robot& robot) : robot_(robot) {}

void JointPositionController::apply(World& world, const Eigen::Matrix<double, 9, 1>& a) const {
  const Eigen::VectorXd& lo = robot_.chain().lower();
  const Eigen::VectorXd& hi = robot_.chain().upper();
  const Eigen::VectorXd q = lo + (a.head<7>().array() + 1.0).matrix().cwiseProduct(hi - lo) * 0.5;
  robot_.commandArm(world, q);
  for (int f = 0; f < 2; ++f)
    world.setActuatorTarget(robot_.body(), 7 + f, Robot::kFingerTravel * 0.5 * (a[7 + f] + 1.0));
}

Eigen::Matrix<double, 9, 1> JointPositionController::normalize(const Eigen::VectorXd& q, double finger) const {
  const Eigen::VectorXd& lo = robot_.chain().lower();
  const Eigen::VectorXd& hi = robot_.chain().upper();
  Eigen::Matrix<double, 9, 1> a;
  a.head<7>() = (2.0 * (q - lo).array() / (hi - lo).array() - 1.0).matrix();
  a[7] = a[8] = 2.0 * finger / Robot::kFingerTravel - 1.0;
  return a.cwiseMax(-1.0).cwiseMin(1.0);
}

}  // namespace mb
