// The Bullet world built from a Scene: kinematics agree with the model, state round trips,
// determinism, actuators.

#include "envs/physics/world.h"
#include "envs/robots/kinematic_chain.h"
#include "test_bodies.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mb {
namespace {

std::shared_ptr<Scene> armAndCubeScene() {
  auto scene = std::make_shared<Scene>();
  BodySpec floor{"floor", testing::makeFloor()};
  scene->bodies.push_back(floor);
  BodySpec arm{"arm", testing::makeArm(3)};
  arm.pose = Eigen::Translation3d(0.5, 0, 0) * Eigen::Isometry3d::Identity();
  for (int l = 1; l <= 3; ++l) arm.actuators.push_back({l, 50, 0.2, 1.0});
  scene->bodies.push_back(arm);
  BodySpec cube{"cube", testing::makeCube()};
  cube.pose = Eigen::Translation3d(0, 0, 0.2) * Eigen::Isometry3d::Identity();
  scene->bodies.push_back(cube);
  return scene;
}

TEST(World, LinkPosesMatchModelKinematics) {
  auto scene = armAndCubeScene();
  World world(scene);
  const BodySpec& arm = scene->bodies[1];
  KinematicChain chain(*arm.model, "l2");
  Eigen::VectorXd q(3);
  q << 0.4, -0.7, 1.1;
  for (int i = 0; i < 3; ++i) world.setJointPosition(1, i + 1, q[i]);
  const Eigen::Isometry3d expected = arm.pose * chain.forward(q);
  const Eigen::Isometry3d actual = world.linkPose(1, 3);
  EXPECT_LT((expected.translation() - actual.translation()).norm(), 1e-9);
  EXPECT_LT((expected.linear() - actual.linear()).norm(), 1e-9);
}

TEST(World, CubeFallsAndRestsOnFloor) {
  World world(armAndCubeScene());
  world.step(800);  // 2 s
  EXPECT_NEAR(world.linkPose(2, 0).translation().z(), 0.025, 2e-3);
}

TEST(World, ActuatorHoldsTarget) {
  World world(armAndCubeScene());
  world.setActuatorTarget(1, 1, 0.5);
  world.step(400);
  EXPECT_NEAR(world.jointPosition(1, 2), 0.5, 0.01);
}

// Gravity compensation cancels the links' weight exactly: the arm alone, its motors off, posed
// out of the vertical, holds still for 2 s with it and falls without it.
TEST(World, GravityCompensationHoldsAnUnactuatedArm) {
  for (const bool compensated : {true, false}) {
    auto scene = std::make_shared<Scene>();
    BodySpec arm{"arm", testing::makeArm(3)};
    arm.gravity_compensation = compensated;
    scene->bodies.push_back(arm);
    World world(scene);
    const Eigen::Vector3d q(0.4, 0.9, -0.6);
    for (int i = 0; i < 3; ++i) world.setJointPosition(0, i + 1, q[i]);
    world.step(800);  // 2 s
    double drift = 0;
    for (int i = 0; i < 3; ++i) drift = std::max(drift, std::abs(world.jointPosition(0, i + 1) - q[i]));
    if (compensated)
      EXPECT_LT(drift, 1e-6);
    else
      EXPECT_GT(drift, 0.2) << "the uncompensated arm should fall";
  }
}

// A limit's solver rows are made only near the limit (world.cpp's NearJointLimit): a free joint
// sent at 8 rad/s towards a limit 1.5 rad away (+-2.5 rad) must still stop there.
TEST(World, JointSentFastFromFarStopsAtItsLimit) {
  auto scene = std::make_shared<Scene>();  // the arm alone, weightless, its motors off
  scene->bodies.push_back(BodySpec{"arm", testing::makeArm(3)});
  scene->gravity = 0;
  for (const double sign : {1.0, -1.0}) {
    World world(scene);
    world.setJointPosition(0, 2, sign * 1.0, sign * 8.0);
    double extreme = 0;
    for (int s = 0; s < 400; ++s) {
      world.step(1);
      extreme = std::max(extreme, sign * world.jointPosition(0, 2));
    }
    EXPECT_LT(extreme, 2.5 + 0.02) << "towards " << sign * 2.5;
    EXPECT_GT(extreme, 2.5 - 0.02) << "towards " << sign * 2.5 << ": the joint never reached its limit";
  }
}

TEST(World, StateRoundTripAndDeterminism) {
  auto scene = armAndCubeScene();
  World a(scene);
  a.setActuatorTarget(1, 0, 1.0);
  a.step(100);
  const SimState mid = a.state();
  a.step(200);
  const uint64_t after_a = a.state().hash();

  World b(scene);
  b.setState(mid);
  EXPECT_EQ(b.state().hash(), mid.hash());
  b.step(200);
  World c(scene);
  c.setState(mid);
  c.step(200);
  EXPECT_EQ(b.state().hash(), c.state().hash()) << "restored worlds must step identically";
  // The original world kept its contact caches through the save, so it may differ in the last
  // bits from a restored one; it must still be close.
  EXPECT_NEAR(a.state().bodies[2].base_position.z(), b.state().bodies[2].base_position.z(), 1e-3);
  (void)after_a;
}

TEST(World, FlattenUnflattenRoundTrip) {
  World w(armAndCubeScene());
  w.step(50);
  const SimState s = w.state();
  const SimState r = SimState::unflatten(s.flatten(), s);
  EXPECT_EQ(r.hash(), s.hash());
  std::vector<double> shorter = s.flatten();
  shorter.pop_back();
  EXPECT_THROW(SimState::unflatten(shorter, s), std::runtime_error);
}

}  // namespace
}  // namespace mb
