#pragma once
// robosuite/panda-pick-place-can: robosuite's PickPlaceCan (PickPlace with the can alone): carry the
// can from the source bin into its compartment of the target bin and let go. Success: the can's
// centre inside that compartment (x in (0.1, 0.295), y in (0.28, 0.525), z in (0.8, 0.9), m,
// world) with the tcp more than 0.0424 m from it. Object state: can position (m, world), its axis
// (world, unit), the vector from the tcp to the can (m, world), the compartment's centre (m, world).

#include "envs/tasks/robosuite/robosuite_task.h"

namespace mb {

class PandaPickPlaceCanTask : public RoboSuiteTask {
 public:
  PandaPickPlaceCanTask();
  Eigen::VectorXd expertAction() override;

 protected:
  void resetTask(std::mt19937_64& rng) override;
  bool successPredicate() const override;
  Eigen::VectorXd objectState() const override;

 private:
  Eigen::Isometry3d can() const { return world_->linkPose(can_, 0); }
  /// Whether a point (m, world) lies horizontally inside the can's compartment, shrunk by `margin` (m).
  static bool inCompartment(const Eigen::Vector3d& p, double margin);
  int can_ = -1;
  static constexpr double kRadius = 0.025;      ///< can radius (m)
  static constexpr double kHalfHeight = 0.04;   ///< half the can's height (m)
};

}  // namespace mb
