// robosuite/panda-two-arm-peg-in-hole: the peg and the plate are welded into the two hands (they
// keep their place in the grasp frames through an expert episode) and the success test is
// robosuite's: false at the start, true once the expert has pushed the peg through the hole.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

namespace mb {
namespace {

/// Grasp frame of arm `arm` from the RoboSuite proprioception (10 entries per arm: position, x and
/// y axes, opening).
Eigen::Isometry3d graspFrame(const Eigen::VectorXd& proprio, int arm) {
  const Eigen::VectorXd p = proprio.segment(10 * arm, 10);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p.head<3>();
  t.linear().col(0) = p.segment<3>(3);
  t.linear().col(1) = p.segment<3>(6);
  t.linear().col(2) = t.linear().col(0).cross(t.linear().col(1));
  return t;
}

void expectWelded(const Observation& o) {
  const Eigen::Isometry3d g0 = graspFrame(o.proprio, 0), g1 = graspFrame(o.proprio, 1);
  const Eigen::VectorXd& s = o.object_state;
  // The peg's centre 0.11 m out along the peg hand's z, its axis that z.
  EXPECT_LT((s.head<3>() - g0 * Eigen::Vector3d(0, 0, 0.11)).norm(), 1e-6);
  EXPECT_LT((s.segment<3>(3) - g0.linear().col(2)).norm(), 1e-6);
  // robosuite's hole centre 0.15 m out along the hole hand's z and 0.01 m along its x; the hole's
  // axis the fingers' axis (grasp y).
  EXPECT_LT((s.segment<3>(6) - g1 * Eigen::Vector3d(0.01, 0, 0.15)).norm(), 1e-6);
  EXPECT_LT((s.segment<3>(9) - g1.linear().col(1)).norm(), 1e-6);
}

TEST(TwoArmPegInHole, PegAndPlateStayWeldedInTheHandsAndTheExpertInsertsThePeg) {
  auto task = makeTask("robosuite/panda-two-arm-peg-in-hole");
  task->setRenderOptions(RenderOptions{}, false);
  ASSERT_EQ(task->info().action_dim, 14);
  Observation o = task->reset(3);
  ASSERT_EQ(o.object_state.size(), 18);
  expectWelded(o);
  // At the start the peg hangs down and the hole's axis is horizontal: cos near 0, no success.
  EXPECT_LT(o.object_state[17], 0.3);
  for (int t = 0; t < task->maxPolicySteps() && !task->episodeSuccess(); ++t) {
    o = task->step(task->expertAction()).observation;
    expectWelded(o);
  }
  EXPECT_TRUE(task->episodeSuccess());
  // Through the hole: the peg's centre near the hole's centre along the axis (t), the hole's
  // centre on the peg's axis (d), the axes aligned.
  EXPECT_LT(std::abs(o.object_state[15]), 0.05);
  EXPECT_LT(o.object_state[16], 0.03);
  EXPECT_GT(o.object_state[17], 0.95);
}

}  // namespace
}  // namespace mb
