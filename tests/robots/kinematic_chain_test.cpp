// The kinematic chain of an arm model: its geometric Jacobian against finite differences of
// forward kinematics, and damped-least-squares IK reaching a reachable target.

#include "envs/robots/kinematic_chain.h"
#include "tests/physics/test_bodies.h"

#include <gtest/gtest.h>

namespace mb {
namespace {

TEST(KinematicChain, JacobianMatchesFiniteDifferences) {
  auto model = testing::makeArm(3);
  KinematicChain chain(*model, "l2");
  Eigen::VectorXd q(3);
  q << 0.2, 0.5, -0.4;
  const Eigen::MatrixXd j = chain.jacobian(q);
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd dq = q;
    dq[i] += 1e-6;
    const Eigen::Vector3d fd = (chain.forward(dq).translation() - chain.forward(q).translation()) / 1e-6;
    EXPECT_LT((fd - j.block<3, 1>(0, i)).norm(), 1e-5);
  }
}

TEST(KinematicChain, IkReachesReachableTarget) {
  auto model = testing::makeArm(3);
  KinematicChain chain(*model, "l2", Eigen::Translation3d(0, 0, 0.2) * Eigen::Isometry3d::Identity());
  Eigen::VectorXd q(3);
  q << 0.3, 0.6, -0.5;
  const Eigen::Isometry3d target = chain.forward(q);
  IkOptions o;
  o.iterations = 200;
  const Eigen::VectorXd sol = solveIk(chain, target, Eigen::VectorXd::Zero(3), false, o);
  EXPECT_LT((chain.forward(sol).translation() - target.translation()).norm(), 1e-3);
}

}  // namespace
}  // namespace mb
