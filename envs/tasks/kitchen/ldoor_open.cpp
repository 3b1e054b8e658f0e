#include "envs/tasks/kitchen/ldoor_open.h"

#include "envs/tasks/registry.h"

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/ldoor-open", [] { return std::make_unique<LdoorOpenTask>(); });

/// The hook 5 cm below the bar's centre (its lower standoff is 9.5 cm below), pointing 0.3 rad
/// above horizontal and turned 0.7 rad into the door, so that the hand and the wrist stay in front
/// of the right door's handle, 15.6 cm to the right; the tcp comes in on a line 0.6 rad from the
/// door, from 10 cm out, the tcp 3 cm behind the bar's axis; the pull leads the door by 0.3 rad up
/// to -1.15 rad (docs/kitchen.md).
DoorPull pull() {
  DoorPull p;
  p.swing_end = -1.15;
  p.lead = 0.3;
  p.pitch = -0.3;
  p.yaw = 0.7;
  p.hook_up = -0.05;
  p.approach = 0.6;
  p.standoff = 0.10;
  p.behind = 0.03;
  return p;
}

/// One inverse kinematics solution of the hook (rad), the expert's fixed start.
Eigen::VectorXd ikSeed() {
  Eigen::VectorXd q(7);
  q << -0.473, 1.111, 1.828, -1.299, -2.251, 3.048, 0.511;
  return q;
}
}  // namespace

LdoorOpenTask::LdoorOpenTask()
    : DoorPullTask("kitchen/ldoor-open", "left_cap2", "hinge_cabinet", "left_door", "left_handle", -1.25, pull(),
                   ikSeed()) {}

}  // namespace mb
