#pragma once
// What every controller offers a task: it owns one robot's slice of the action and turns it into
// that robot's servo targets once per env step. A task with several robots applies their
// controllers to consecutive slices of its action (envs/tasks/task_robots.h).

#include "envs/physics/world.h"

#include <Eigen/Core>

namespace mb {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Number of action entries this controller reads.
  virtual int actionSize() const = 0;
  /// Sets the robot's servo targets for one env step from `action` (actionSize() entries, each in
  /// [-1, 1]; the task checks and clips them).
  virtual void apply(World& world, const Eigen::Ref<const Eigen::VectorXd>& action) const = 0;
};

}  // namespace mb
