#pragma once
// The end-effector pose a task-space controller builds its next target from.

#include "envs/robots/robot.h"

namespace mb {

/// The grasp-frame pose the arm's servo targets command (forward kinematics of the targets, world
/// frame), with its position pulled to within `max_lag` (m) of the measured grasp-frame position. Building on
/// commanded rather than measured poses keeps a zero action from drifting under gravity sag;
/// the lag bound keeps a blocked arm from winding up.
Eigen::Isometry3d commandedGraspPose(const Robot& robot, const World& world, double max_lag = 0.02);

}  // namespace mb
