#pragma once
// The robots of a task, each with its own controller, in action order (robosuite's "one or more
// robots" merged into one task model; Drake's model instances, each owning its slice of the
// actuation). The task's action is the robots' actions side by side, and so is its proprioception.

#include "envs/controllers/controller.h"
#include "envs/robots/robot.h"

#include <functional>
#include <memory>
#include <vector>

namespace mb {

class TaskRobots {
 public:
  /// Makes the controller of a robot just put into the scene.
  using ControllerFactory = std::function<std::unique_ptr<Controller>(const Robot&)>;

  /// Puts a robot into `scene` as `config` says (Robot's constructor), gives it the controller
  /// `make(robot)` and returns it. Its action slice follows those of the robots added before it.
  const Robot& add(Scene& scene, const RobotConfig& config, const ControllerFactory& make);

  int size() const { return static_cast<int>(robots_.size()); }
  const Robot& robot(int i) const { return *robots_.at(i); }
  const Controller& controller(int i) const { return *controllers_.at(i); }
  /// First action entry of robot `i`'s slice.
  int actionOffset(int i) const { return offsets_.at(i); }
  /// Sum of the controllers' action sizes.
  int actionSize() const { return offsets_.empty() ? 0 : offsets_.back() + controllers_.back()->actionSize(); }

  /// Applies each controller to its slice of `action` (actionSize() entries), in robot order.
  void apply(World& world, const Eigen::VectorXd& action) const;
  /// The vectors part(i) of every robot i, side by side in robot order.
  Eigen::VectorXd compose(const std::function<Eigen::VectorXd(int)>& part) const;
  /// Grasp-frame origins (m, world frame) of every robot, in robot order: where markers are drawn.
  std::vector<Eigen::Vector3d> graspPoints(const World& world) const;

 private:
  std::vector<std::unique_ptr<Robot>> robots_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  std::vector<int> offsets_;
};

}  // namespace mb
