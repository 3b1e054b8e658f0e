#pragma once
// Forward kinematics and Jacobians of a serial chain of a BodyModel, computed from the model
// alone (no World), so that inverse kinematics can iterate without touching the simulation.

#include "envs/physics/body_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace mb {

class KinematicChain {
 public:
  /// The chain from the model's base link to link `tip` (a BodyModel link name), with `tip_offset`
  /// a fixed frame in the tip link frame. Throws std::runtime_error if the tip is unknown.
  KinematicChain(const BodyModel& model, const std::string& tip,
                 const Eigen::Isometry3d& tip_offset = Eigen::Isometry3d::Identity());

  /// Number of movable joints on the chain (base to tip order).
  int size() const { return static_cast<int>(joints_.size()); }
  /// BodyModel link index of each movable joint on the chain.
  const std::vector<int>& jointLinks() const { return joints_; }
  /// Joint limits (rad or m); unlimited joints get +-infinity.
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Tip frame in the base link frame for joint positions `q` (size()).
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  /// Geometric Jacobian (6 x size(); rows: linear m/unit, then angular rad/unit) of the tip frame
  /// origin, expressed in the base link frame.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;

 private:
  struct Step {
    Eigen::Isometry3d parent_to_joint;
    JointType type;
    Eigen::Vector3d axis;
    int dof;  ///< index into q, or -1 for fixed joints
  };
  std::vector<Step> steps_;
  std::vector<int> joints_;
  Eigen::Isometry3d tip_offset_;
  Eigen::VectorXd lower_, upper_;
  /// Frames after each step (base frame) and the joint axes (base frame) of each dof.
  void frames(const Eigen::VectorXd& q, Eigen::Isometry3d& tip, std::vector<Eigen::Vector3d>* origins,
              std::vector<Eigen::Vector3d>* axes) const;
};

/// Settings of damped-least-squares inverse kinematics.
struct IkOptions {
  int iterations = 20;
  double damping = 0.05;          ///< lambda of (J J^T + lambda^2 I)
  double orientation_weight = 0.5;  ///< weight of the rotation error (m per rad)
  double tolerance = 1e-4;        ///< stop once the weighted error is below this (m)
  double max_step = 0.2;          ///< largest joint change per iteration (rad or m)
};

/// Joint positions near `q0` that bring the chain's tip to `target` (base link frame).
/// With `orientation` false only the position is matched. Result respects the joint limits.
Eigen::VectorXd solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& q0,
                        bool orientation, const IkOptions& options = {});

}  // namespace mb
