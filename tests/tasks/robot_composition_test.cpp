// Robots composed into one task: a scene with two Pandas facing each other (robosuite's two-arm
// "opposed" configuration) takes a 14-D action, 7-D per arm side by side, composes its
// proprioception the same way, draws a marker on each hand and hides both arms in the no-robot
// view. Robot description files themselves: tests/robots/robot_description_test.cpp.

#include "envs/physics/asset_path.h"
#include "envs/tasks/robosuite/robosuite_task.h"

#include <gtest/gtest.h>

namespace mb {
namespace {

/// Two opposed Pandas in robosuite's empty arena, seen by the two-arm tasks' agentview camera.
class TwoPandas : public RoboSuiteTask {
 public:
  TwoPandas() : RoboSuiteTask("test/two-pandas", 80, RoboSuiteArena::Empty, opposedPandas()) {
    info_.cameras = {"agentview"};
    finalizeRoboSuite({roboSuiteTwoArmAgentView()});
  }
  Eigen::VectorXd expertAction() override { return Eigen::VectorXd::Zero(info_.action_dim); }

 protected:
  void resetTask(std::mt19937_64&) override { resetRobot(); }
  bool successPredicate() const override { return false; }
  Eigen::VectorXd objectState() const override { return Eigen::VectorXd(0); }
};

Eigen::Vector3d graspPoint(const Task& t, int arm) {
  return t.robots().robot(arm).graspPose(t.world()).translation();
}

TEST(TwoArms, SceneHasTwoRobotsEachWithItsOwnServosAndController) {
  TwoPandas t;
  ASSERT_EQ(t.robots().size(), 2);
  EXPECT_EQ(t.info().action_dim, 14);
  EXPECT_EQ(t.info().robot, "panda,panda");
  for (int i = 0; i < 2; ++i) {
    const Robot& r = t.robots().robot(i);
    EXPECT_EQ(t.scene().bodies[r.body()].name, "panda" + std::to_string(i));
    EXPECT_EQ(r.armSize(), 7);
    EXPECT_EQ(r.fingerCount(), 2);
    EXPECT_EQ(t.scene().bodies[r.body()].actuators.size(), 9u);
    EXPECT_EQ(t.robots().actionOffset(i), 7 * i);
    EXPECT_EQ(t.robots().controller(i).actionSize(), 7);
  }
  t.setRenderOptions(RenderOptions{}, false);
  t.reset(0);
  // The bases face each other across the origin: robot 0 at y -0.6, robot 1 at y +0.6, each hand
  // in front of its own base, towards the other.
  const Eigen::Vector3d h0 = graspPoint(t, 0), h1 = graspPoint(t, 1);
  EXPECT_LT(h0.y(), -0.05);
  EXPECT_GT(h1.y(), 0.05);
  EXPECT_GT(h0.y(), -0.6);
  EXPECT_LT(h1.y(), 0.6);
  EXPECT_NEAR(h0.x(), -h1.x(), 1e-6);
  EXPECT_NEAR(h0.z(), h1.z(), 1e-6);
  EXPECT_THROW(t.step(Eigen::VectorXd::Zero(7)), std::invalid_argument);
  EXPECT_THROW(t.step(Eigen::VectorXd::Zero(13)), std::invalid_argument);
}

TEST(TwoArms, EachSevenEntrySliceMovesOnlyItsOwnArm) {
  TwoPandas t;
  t.setRenderOptions(RenderOptions{}, false);
  t.reset(0);
  const Eigen::Vector3d a0 = graspPoint(t, 0), a1 = graspPoint(t, 1);
  const double open0 = t.robots().robot(0).gripperOpening(t.world());
  const double open1 = t.robots().robot(1).gripperOpening(t.world());
  // Arm 0 up (+z) at half speed, its gripper kept open; arm 1 holds and closes its gripper.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(14);
  a[2] = 0.5;
  a[6] = -1.0;
  a[13] = 1.0;
  for (int k = 0; k < 8; ++k) t.step(a);
  const Eigen::Vector3d b0 = graspPoint(t, 0), b1 = graspPoint(t, 1);
  // 8 policy steps x 2 env steps x 0.025 m commanded: 0.4 m; the arm lags its target a little.
  EXPECT_GT(b0.z() - a0.z(), 0.2);
  EXPECT_LT((b0 - a0).head<2>().norm(), 0.02);
  EXPECT_LT((b1 - a1).norm(), 0.01);
  EXPECT_NEAR(t.robots().robot(0).gripperOpening(t.world()), open0, 1e-3);
  EXPECT_LT(t.robots().robot(1).gripperOpening(t.world()), open1 - 0.06);
  // Now arm 1 along world +x; arm 0 holds where it is.
  a.setZero();
  a[6] = -1.0;
  a[13] = 1.0;
  a[7] = 0.5;
  for (int k = 0; k < 6; ++k) t.step(a);
  const Eigen::Vector3d c0 = graspPoint(t, 0), c1 = graspPoint(t, 1);
  EXPECT_GT(c1.x() - b1.x(), 0.15);
  EXPECT_LT((c0 - b0).norm(), 0.01);
}

TEST(TwoArms, ProprioceptionIsEachArmsSideBySide) {
  TwoPandas t;
  t.setRenderOptions(RenderOptions{}, false);
  t.reset(3);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(14);
  a[0] = 0.3;
  a[12] = -0.7;  // arm 1 turns about z
  const StepResult r = t.step(a);
  const Eigen::VectorXd& p = r.observation.proprio;
  ASSERT_EQ(p.size(), 20);
  for (int i = 0; i < 2; ++i) {
    const Robot& arm = t.robots().robot(i);
    const Eigen::Isometry3d g = arm.graspPose(t.world());
    EXPECT_EQ(Eigen::Vector3d(p.segment<3>(10 * i)), g.translation()) << "arm " << i;
    EXPECT_EQ(Eigen::Vector3d(p.segment<3>(10 * i + 3)), Eigen::Vector3d(g.linear().col(0))) << "arm " << i;
    EXPECT_EQ(Eigen::Vector3d(p.segment<3>(10 * i + 6)), Eigen::Vector3d(g.linear().col(1))) << "arm " << i;
    EXPECT_EQ(p[10 * i + 9], arm.gripperOpening(t.world())) << "arm " << i;
  }
}

TEST(TwoArms, MarkerIsDrawnOnEachHand) {
  TwoPandas t;
  for (View view : {View::Full, View::NoRobot}) {
    RenderOptions o;
    o.view = view;
    o.marker = true;
    t.setRenderOptions(o);
    const Observation obs = t.reset(1);
    const std::vector<Eigen::Vector3d> points = t.markerPoints();
    ASSERT_EQ(points.size(), 2u);
    const cv::Mat& img = obs.images.at("agentview");
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(points[i], graspPoint(t, i));
      const Eigen::Vector3d px = t.camera("agentview").project(points[i], img.cols, img.rows);
      const int u = static_cast<int>(px.x()), v = static_cast<int>(px.y());
      ASSERT_TRUE(u >= 0 && v >= 0 && u < img.cols && v < img.rows) << "hand " << i << " outside the image";
      EXPECT_EQ(img.at<cv::Vec3b>(v, u), cv::Vec3b(255, 0, 0)) << viewName(view) << " hand " << i;
    }
    // Two disks of radius about 5 px, apart.
    int red = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) red += img.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 0, 0);
    EXPECT_GT(red, 2 * 0.6 * M_PI * 25);
    EXPECT_LT(red, 2 * 2.0 * M_PI * 36);
  }
}

TEST(TwoArms, NoRobotHidesBothArmsAndKeepsBothHands) {
  TwoPandas t;
  t.setRenderOptions(RenderOptions{}, false);
  t.reset(2);
  RenderOptions full, hidden;
  hidden.view = View::NoRobot;
  const cv::Mat f = t.renderer().segmentation(t.world(), t.camera("agentview"), full);
  const cv::Mat h = t.renderer().segmentation(t.world(), t.camera("agentview"), hidden);
  for (int i = 0; i < 2; ++i) {
    const int body = t.robots().robot(i).body();
    int arm_full = 0, arm_hidden = 0, hand_hidden = 0;
    for (int y = 0; y < f.rows; ++y)
      for (int x = 0; x < f.cols; ++x) {
        const cv::Vec2i a = f.at<cv::Vec2i>(y, x), b = h.at<cv::Vec2i>(y, x);
        arm_full += a[0] == body && t.scene().bodies[body].role(a[1]) == LinkRole::Robot;
        arm_hidden += b[0] == body && t.scene().bodies[body].role(b[1]) == LinkRole::Robot;
        hand_hidden += b[0] == body && t.scene().bodies[body].role(b[1]) == LinkRole::EndEffector;
      }
    EXPECT_GT(arm_full, 100) << "arm " << i << " should be visible in full";
    EXPECT_EQ(arm_hidden, 0) << "arm " << i << " drawn in no-robot";
    EXPECT_GT(hand_hidden, 20) << "hand " << i << " must stay in no-robot";
  }
}

}  // namespace
}  // namespace mb
