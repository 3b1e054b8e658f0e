#pragma once
// kitchen/micro-open: open the microwave door (goal -1.25 rad, RoboHive v0.0.5's
// kitchen_micro_open-v3), seen from left_cap2. The expert hooks its closed fingers behind the
// handle bar and pulls the door open along its arc (door_pull_task.h, docs/kitchen.md).

#include "envs/tasks/kitchen/door_pull_task.h"

namespace mb {

class MicroOpenTask : public DoorPullTask {
 public:
  MicroOpenTask();
};

}  // namespace mb
