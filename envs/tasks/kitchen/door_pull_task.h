#pragma once
// What the kitchen's hinged-door tasks share (micro-open, ldoor-open): a door on a vertical hinge
// that opens towards the robot by turning negatively about +z, with a vertical handle bar on its
// front, and an expert that hooks its closed fingers behind the bar and pulls the door open along
// its arc (docs/kitchen.md).

#include "envs/tasks/kitchen/kitchen_task.h"

#include <optional>

namespace mb {

/// The hook-and-pull expert's shape for one door (m, rad).
struct DoorPull {
  double swing_end = -1.1;  ///< the pull's last target (rad): inside the success band, within reach
  double lead = 0.3;        ///< rad the pull's target leads the door
  double pitch = 0.8;       ///< rad the hook's axis points below horizontal (negative: above)
  /// rad the hook's axis turns from along the door towards its front face: the fingers come in
  /// from the robot's side of the bar, behind it (0: straight along the door).
  double yaw = 0.0;
  /// The line the tcp comes in on towards the hook point (rad): turned this far from along the door
  /// towards its front face, horizontal; none: along the hook's axis.
  std::optional<double> approach;
  double hook_up = 0.05;    ///< m above the bar's centre where the fingers hook it (negative: below)
  /// How far (m) the pull's target reaches past the hook along its axis, so the bar stays on the fingers.
  double deep = 0.015;
  /// From the bar's axis to the tcp (m), between bar and door: bar 0.012 + half a finger 0.01 + 0.003.
  double behind = 0.025;
  /// How far back (m) along the hook's axis the target stays while the tcp is off the line into the hook.
  double standoff = 0.07;
  double gain = 1.0;        ///< gain on the joint step (KitchenTask::expertMove)
};

class DoorPullTask : public KitchenTask {
 public:
  Eigen::VectorXd expertAction() override;

 protected:
  /// Task `id` on the door link `door` of kitchen body `body` (goal `goal` rad, seen from `camera`),
  /// whose handle bar is link `handle`; the expert pulls with `pull`, its inverse kinematics
  /// started from `ik_seed` (7 arm joints, rad: one solution of the hook).
  DoorPullTask(const std::string& id, const std::string& camera, const std::string& body, const std::string& door,
               const std::string& handle, double goal, const DoorPull& pull, const Eigen::VectorXd& ik_seed);

  /// The handle bar's point pull.hook_up above its centre (m, world frame).
  Eigen::Vector3d point() const override;
  /// The hook pose for door angle `angle` (rad), world frame: the tcp pull.behind behind the bar
  /// (between bar and door), pull.hook_up above the bar's centre, pointing along the door towards
  /// the hinge, turned pull.yaw towards the door and pull.pitch below horizontal, the closed fingers stacked across the door's normal.
  Eigen::Isometry3d hook(double angle) const;

 private:
  Eigen::Vector3d handle_in_door_;  ///< the bar's centre in the door link frame (m)
  DoorPull pull_;
  Eigen::VectorXd ik_seed_;
};

}  // namespace mb
