#include "envs/robots/kinematic_chain.h"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mb {

KinematicChain::KinematicChain(const BodyModel& model, const std::string& tip, const Eigen::Isometry3d& tip_offset)
    : tip_offset_(tip_offset) {
  std::vector<int> path;
  for (int link = model.linkIndex(tip); link > 0; link = model.links[link].parent) path.push_back(link);
  std::reverse(path.begin(), path.end());
  std::vector<double> lo, hi;
  for (int link : path) {
    const LinkModel& l = model.links[link];
    Step s{l.parent_to_joint, l.joint, l.axis, -1};
    if (l.movable()) {
      s.dof = static_cast<int>(joints_.size());
      joints_.push_back(link);
      lo.push_back(l.limited() ? l.lower : -std::numeric_limits<double>::infinity());
      hi.push_back(l.limited() ? l.upper : std::numeric_limits<double>::infinity());
    }
    steps_.push_back(s);
  }
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), lo.size());
  upper_ = Eigen::Map<Eigen::VectorXd>(hi.data(), hi.size());
}

void KinematicChain::frames(const Eigen::VectorXd& q, Eigen::Isometry3d& tip, std::vector<Eigen::Vector3d>* origins,
                            std::vector<Eigen::Vector3d>* axes) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const Step& s : steps_) {
    t = t * s.parent_to_joint;
    if (s.dof >= 0) {
      if (origins) origins->push_back(t.translation());
      if (axes) axes->push_back(t.linear() * s.axis);
      if (s.type == JointType::Revolute)
        t = t * Eigen::AngleAxisd(q[s.dof], s.axis);
      else
        t = t * Eigen::Translation3d(q[s.dof] * s.axis);
    }
  }
  tip = t * tip_offset_;
}

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d tip;
  frames(q, tip, nullptr, nullptr);
  return tip;
}

Eigen::MatrixXd KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d tip;
  std::vector<Eigen::Vector3d> origins, axes;
  frames(q, tip, &origins, &axes);
  Eigen::MatrixXd j(6, size());
  int dof = 0;
  for (const Step& s : steps_) {
    if (s.dof < 0) continue;
    const Eigen::Vector3d& z = axes[dof];
    if (s.type == JointType::Revolute) {
      j.block<3, 1>(0, dof) = z.cross(tip.translation() - origins[dof]);
      j.block<3, 1>(3, dof) = z;
    } else {
      j.block<3, 1>(0, dof) = z;
      j.block<3, 1>(3, dof).setZero();
    }
    ++dof;
  }
  return j;
}

Eigen::VectorXd solveIk(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& q0,
                        bool orientation, const IkOptions& o) {
  Eigen::VectorXd q = q0.cwiseMax(chain.lower()).cwiseMin(chain.upper());
  const int rows = orientation ? 6 : 3;
  for (int it = 0; it < o.iterations; ++it) {
    const Eigen::Isometry3d tip = chain.forward(q);
    Eigen::VectorXd err(rows);
    err.head<3>() = target.translation() - tip.translation();
    if (orientation) {
      const Eigen::AngleAxisd aa(target.linear() * tip.linear().transpose());
      err.tail<3>() = o.orientation_weight * aa.angle() * aa.axis();
    }
    if (err.norm() < o.tolerance) break;
    Eigen::MatrixXd j = chain.jacobian(q).topRows(rows);
    if (orientation) j.bottomRows(3) *= o.orientation_weight;
    const Eigen::MatrixXd jjt = j * j.transpose() + o.damping * o.damping * Eigen::MatrixXd::Identity(rows, rows);
    Eigen::VectorXd dq = j.transpose() * jjt.ldlt().solve(err);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > o.max_step) dq *= o.max_step / largest;
    q = (q + dq).cwiseMax(chain.lower()).cwiseMin(chain.upper());
  }
  return q;
}

}  // namespace mb
