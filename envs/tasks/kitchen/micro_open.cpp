#include "envs/tasks/kitchen/micro_open.h"

#include "envs/tasks/registry.h"

namespace mb {

namespace {
const TaskRegistration kRegistration("kitchen/micro-open", [] { return std::make_unique<MicroOpenTask>(); });

/// The hook 6 cm above the bar's centre, pointing 0.8 rad below horizontal; the tcp comes in on a
/// horizontal line 0.3 rad from the door, from 7 cm out; the pull leads the door by 0.3 rad up to
/// -1.1 rad (docs/kitchen.md says what else was measured).
DoorPull pull() {
  DoorPull p;
  p.swing_end = -1.1;
  p.lead = 0.3;
  p.pitch = 0.8;
  p.hook_up = 0.06;
  p.approach = 0.3;
  return p;
}

/// One inverse kinematics solution of the hook (rad), the expert's fixed start.
Eigen::VectorXd ikSeed() {
  Eigen::VectorXd q(7);
  q << 0.986, 0.949, 0.111, -1.788, -0.453, 3.500, -0.653;
  return q;
}
}  // namespace

MicroOpenTask::MicroOpenTask()
    : DoorPullTask("kitchen/micro-open", "left_cap2", "microwave", "micro_door", "micro_handle", -1.25, pull(),
                   ikSeed()) {
  info_.revision = 9;  // the kitchen's revision 8 and the hook 1 cm higher than in its revision 7
}

}  // namespace mb
