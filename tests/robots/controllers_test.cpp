// The task-space and joint-space controllers (envs/controllers/) on a Panda alone in an empty
// scene: a zero action holds the grasp frame, a delta action moves it by the commanded amount in
// the world frame, targets are clipped to the workspace, the OSC turns by the commanded rotation
// and converges to a pose, the gripper entry opens and closes the hand, and joint velocities are
// scaled to each joint's limit and clipped to its range.

#include "envs/controllers/ee_delta_controller.h"
#include "envs/controllers/ee_target.h"
#include "envs/controllers/joint_velocity_controller.h"
#include "envs/controllers/osc_pose_controller.h"
#include "envs/physics/asset_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace mb {
namespace {

// A Panda on the floor-less world origin, arm at robosuite's home pose (grasp frame pointing down,
// about 0.5 m in front of the base), servos holding it. `substeps` of 2.5 ms make one env step.
struct Arm {
  std::shared_ptr<Scene> scene = std::make_shared<Scene>();
  std::unique_ptr<Robot> robot;
  std::unique_ptr<World> world;
  int substeps = 20;  // 50 ms, robosuite's control period

  Arm() {
    scene->timestep = 0.0025;
    RobotConfig rc;
    rc.name = "panda";
    rc.description = assetPath("robots/panda.yaml");
    rc.home.resize(7);
    rc.home << 0, M_PI / 16, 0, -M_PI / 2 - M_PI / 3, 0, M_PI - 0.2, M_PI / 4;
    robot = std::make_unique<Robot>(*scene, rc);
    world = std::make_unique<World>(scene);
    robot->resetArm(*world, rc.home);
  }
  Eigen::Isometry3d grasp() const { return robot->graspPose(*world); }
  // `steps` env steps of `action` through `controller`.
  void run(const Controller& controller, const Eigen::VectorXd& action, int steps) {
    for (int i = 0; i < steps; ++i) {
      controller.apply(*world, action);
      world->step(substeps);
    }
  }
};

// The angle (rad) of the rotation between two orientations.
double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

TEST(EndEffectorDeltaController, ZeroActionHoldsTheGraspFrame) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  const EndEffectorDeltaController c(*arm.robot, Workspace{}, 0.01, start.linear());
  arm.run(c, vec({0, 0, 0, -1}), 40);  // 2 s
  const double drift = (arm.grasp().translation() - start.translation()).norm();
  std::printf("zero action: grasp frame drift %.5f m over 40 steps\n", drift);
  EXPECT_LT(drift, 0.001);
  EXPECT_LT(angleBetween(arm.grasp().linear(), start.linear()), 0.02);
}

TEST(EndEffectorDeltaController, DeltaMovesByStepTimesActionInTheWorldFrame) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  const EndEffectorDeltaController c(*arm.robot, Workspace{}, 0.01, start.linear());
  // 10 steps of (0.5, -1, 0.25): 5 cm along +x, 10 cm along -y, 2.5 cm up, then 10 steps to settle.
  arm.run(c, vec({0.5, -1, 0.25, -1}), 10);
  arm.run(c, vec({0, 0, 0, -1}), 10);
  const Eigen::Vector3d moved = arm.grasp().translation() - start.translation();
  std::printf("delta action: moved (%.4f, %.4f, %.4f) m, commanded (0.05, -0.1, 0.025)\n", moved.x(), moved.y(),
              moved.z());
  EXPECT_LT((moved - Eigen::Vector3d(0.05, -0.1, 0.025)).norm(), 0.002);
  EXPECT_LT(angleBetween(arm.grasp().linear(), start.linear()), 0.02) << "the orientation stays fixed";
}

TEST(EndEffectorDeltaController, TargetsAreClippedToTheWorkspace) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  Workspace ws;
  ws.low = start.translation() - Eigen::Vector3d(0.2, 0.2, 0.03);
  ws.high = start.translation() + Eigen::Vector3d(0.02, 0.2, 0.2);
  const EndEffectorDeltaController c(*arm.robot, ws, 0.01, start.linear());
  EXPECT_EQ(c.workspace().high, ws.high);
  arm.run(c, vec({1, 0, -1, -1}), 15);  // asks for 15 cm along +x and down: 2 cm and 3 cm are allowed
  arm.run(c, vec({0, 0, 0, -1}), 10);
  const Eigen::Vector3d p = arm.grasp().translation();
  std::printf("clipped: x %.4f (bound %.4f), z %.4f (bound %.4f)\n", p.x(), ws.high.x(), p.z(), ws.low.z());
  EXPECT_NEAR(p.x(), ws.high.x(), 0.002);
  EXPECT_NEAR(p.z(), ws.low.z(), 0.002);
  EXPECT_NEAR(p.y(), start.translation().y(), 0.002);
}

TEST(EndEffectorDeltaController, GripperEntryClosesAndOpensTheHand) {
  Arm arm;
  const EndEffectorDeltaController c(*arm.robot, Workspace{}, 0.01, arm.grasp().linear());
  arm.run(c, vec({0, 0, 0, 1}), 20);
  const double closed = arm.robot->gripperOpening(*arm.world);
  arm.run(c, vec({0, 0, 0, -1}), 20);
  const double open = arm.robot->gripperOpening(*arm.world);
  std::printf("gripper: opening %.4f m closed, %.4f m open\n", closed, open);
  EXPECT_LT(closed, 0.005);
  EXPECT_GT(open, 0.075);
}

TEST(CommandedGraspPose, FollowsTheTargetsAndIsPulledToTheMeasuredPoseWithinTheLag) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  EXPECT_LT((commandedGraspPose(*arm.robot, *arm.world).translation() - start.translation()).norm(), 1e-6);
  // Targets 10 cm away from where the arm is (not yet stepped): the pose is 2 cm from the measured one.
  Eigen::Isometry3d far = start;
  far.translation() += Eigen::Vector3d(0, 0.1, 0);
  arm.robot->commandArm(*arm.world, arm.robot->inverseKinematics(*arm.world, far, true));
  const Eigen::Vector3d lag = commandedGraspPose(*arm.robot, *arm.world).translation() - start.translation();
  EXPECT_NEAR(lag.norm(), 0.02, 1e-9);
  EXPECT_GT(lag.normalized().y(), 0.999);
  EXPECT_NEAR((commandedGraspPose(*arm.robot, *arm.world, 0.5).translation() - far.translation()).norm(), 0, 1e-3);
}

TEST(OscPoseController, TranslatesAndTurnsByTheCommandedAmountsInTheWorldFrame) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  const OscPoseController c(*arm.robot, Workspace{}, 0.05, 0.5);
  EXPECT_EQ(c.actionSize(), 7);
  // 4 steps of 0.5 x 5 cm along -x and 4 of 0.2 x 0.5 rad about world z: 10 cm and 0.4 rad.
  arm.run(c, vec({-0.5, 0, 0, 0, 0, 0.2, -1}), 4);
  arm.run(c, vec({0, 0, 0, 0, 0, 0, -1}), 10);
  const Eigen::Isometry3d end = arm.grasp();
  const Eigen::Vector3d moved = end.translation() - start.translation();
  const Eigen::AngleAxisd turn(end.linear() * start.linear().transpose());  // world frame
  std::printf("osc: moved (%.4f, %.4f, %.4f) m, turned %.4f rad about (%.3f, %.3f, %.3f)\n", moved.x(), moved.y(),
              moved.z(), turn.angle(), turn.axis().x(), turn.axis().y(), turn.axis().z());
  EXPECT_LT((moved - Eigen::Vector3d(-0.1, 0, 0)).norm(), 0.002);
  EXPECT_NEAR(turn.angle(), 0.4, 0.01);
  EXPECT_GT(turn.axis().z(), 0.99);
}

TEST(OscPoseController, ConvergesToATargetPoseAndHoldsIt) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  Eigen::Isometry3d goal = start;
  goal.translation() += Eigen::Vector3d(0.08, 0.12, -0.1);
  goal.linear() = Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) *
                  start.linear();
  const OscPoseController c(*arm.robot, Workspace{}, 0.05, 0.5);
  // A proportional expert: the remaining error, scaled to the action's units and saturated.
  for (int i = 0; i < 30; ++i) {
    const Eigen::Isometry3d now = arm.grasp();
    const Eigen::AngleAxisd err(goal.linear() * now.linear().transpose());
    Eigen::VectorXd a(7);
    a.head<3>() = (goal.translation() - now.translation()) / 0.05;
    a.segment<3>(3) = err.angle() * err.axis() / 0.5;
    a[6] = -1;
    arm.run(c, a.cwiseMax(-1).cwiseMin(1), 1);
  }
  const double dp = (arm.grasp().translation() - goal.translation()).norm();
  const double da = angleBetween(arm.grasp().linear(), goal.linear());
  std::printf("osc convergence: %.5f m and %.5f rad from the goal after 30 steps\n", dp, da);
  EXPECT_LT(dp, 0.001);
  EXPECT_LT(da, 0.005);
}

TEST(OscPoseController, PositionTargetsAreClippedToTheWorkspace) {
  Arm arm;
  const Eigen::Isometry3d start = arm.grasp();
  Workspace ws;
  ws.low = start.translation() - Eigen::Vector3d(0.2, 0.03, 0.2);
  ws.high = start.translation() + Eigen::Vector3d(0.2, 0.2, 0.2);
  const OscPoseController c(*arm.robot, ws, 0.05, 0.5);
  arm.run(c, vec({0, -1, 0, 0, 0, 0, -1}), 6);  // asks for 30 cm along -y: 3 cm are allowed
  arm.run(c, vec({0, 0, 0, 0, 0, 0, -1}), 10);
  const double y = arm.grasp().translation().y();
  std::printf("osc clipped: y %.4f (bound %.4f)\n", y, ws.low.y());
  EXPECT_NEAR(y, ws.low.y(), 0.002);
}

TEST(JointVelocityController, ScalesToEachJointsLimitAndClipsToItsRange) {
  Arm arm;
  const double dt = 0.08;
  const JointVelocityController c(*arm.scene, arm.robot->body(), dt);
  const BodySpec& spec = arm.scene->bodies.at(arm.robot->body());
  ASSERT_EQ(c.actionSize(), 9);  // 7 arm joints, 2 fingers
  const auto limit = [&](int k) -> const LinkModel& { return spec.model->links[spec.actuators[k].link]; };
  Eigen::VectorXd q(9), a(9);
  for (int k = 0; k < 9; ++k) q[k] = arm.world->jointPosition(arm.robot->body(), spec.actuators[k].link);
  a << 0.5, -0.25, 1, 0, -1, 0.1, 0.7, 1, -1;
  c.apply(*arm.world, a);
  for (int k = 0; k < 9; ++k) {
    const LinkModel& l = limit(k);
    const double expected = std::clamp(q[k] + dt * a[k] * l.velocity, l.lower, l.upper);
    EXPECT_NEAR(arm.world->actuatorTarget(arm.robot->body(), k), expected, 1e-12) << "servo " << k;
  }
  // Joint 4 (index 3) put 0.01 rad inside each of its limits: a full-speed step towards it stops there.
  const LinkModel& j4 = limit(3);
  ASSERT_GT(dt * j4.velocity, 0.01);
  for (const double side : {-1.0, 1.0}) {
    Eigen::VectorXd arm_q = q.head(7);
    arm_q[3] = side < 0 ? j4.lower + 0.01 : j4.upper - 0.01;
    arm.robot->resetArm(*arm.world, arm_q);
    a.setZero();
    a[3] = side;
    c.apply(*arm.world, a);
    EXPECT_EQ(arm.world->actuatorTarget(arm.robot->body(), 3), side < 0 ? j4.lower : j4.upper);
  }
  arm.robot->resetArm(*arm.world, q.head(7));
  // stepTowards inverts apply: its action (within [-1, 1]) puts the targets at the goal.
  Eigen::VectorXd goal = q.head(7);
  goal[0] += 0.05;
  goal[6] -= 0.1;
  const Eigen::VectorXd step = c.stepTowards(q.head(7), goal);
  ASSERT_EQ(step.size(), 7);
  EXPECT_LE(step.cwiseAbs().maxCoeff(), 1.0);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(9);
  full.head(7) = step;
  c.apply(*arm.world, full);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(arm.world->actuatorTarget(arm.robot->body(), k), goal[k], 1e-12) << k;
  // Through the physics: a joint velocity held for 5 env steps turns the joint by 5 * a * vmax * dt.
  Arm moving;
  const JointVelocityController mc(*moving.scene, moving.robot->body(), dt);
  moving.substeps = 32;  // 80 ms
  const double q0 = moving.world->jointPosition(moving.robot->body(), spec.actuators[0].link);
  Eigen::VectorXd turn = Eigen::VectorXd::Zero(9);
  turn[0] = 0.2;
  moving.run(mc, turn, 5);
  moving.run(mc, Eigen::VectorXd::Zero(9), 5);
  const double turned = moving.world->jointPosition(moving.robot->body(), spec.actuators[0].link) - q0;
  std::printf("joint velocity: joint 1 turned %.4f rad, commanded %.4f\n", turned, 5 * 0.2 * limit(0).velocity * dt);
  EXPECT_NEAR(turned, 5 * 0.2 * limit(0).velocity * dt, 0.03 * 5 * 0.2 * limit(0).velocity * dt);
}

}  // namespace
}  // namespace mb
