#pragma once
// kitchen/ldoor-open: open the hinge cabinet's left door (goal -1.25 rad, RoboHive v0.0.5's
// kitchen_ldoor_open-v3), seen from left_cap2. The expert hooks its closed fingers behind the
// handle bar, low on it, and pulls the door open along its arc (door_pull_task.h, docs/kitchen.md).

#include "envs/tasks/kitchen/door_pull_task.h"

namespace mb {

class LdoorOpenTask : public DoorPullTask {
 public:
  LdoorOpenTask();
};

}  // namespace mb
