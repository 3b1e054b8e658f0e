// The kitchen's velocity actions and the properties that make micro-open's expert cloneable
// (docs/kitchen.md): short episodes, one close of the gripper, large moves, and a camera in which
// the arm does not hide the microwave.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace mb {
namespace {

/// Velocity limit (rad/s or m/s) and range of each servo of the kitchen's robot, from its URDF.
struct ServoLimits {
  Eigen::VectorXd vmax, lower, upper;
  std::vector<int> links;
};

ServoLimits servoLimits(const Scene& scene, int body) {
  const BodySpec& spec = scene.bodies[body];
  ServoLimits s;
  const int n = static_cast<int>(spec.actuators.size());
  s.vmax.resize(n);
  s.lower.resize(n);
  s.upper.resize(n);
  for (int k = 0; k < n; ++k) {
    const LinkModel& l = spec.model->links[spec.actuators[k].link];
    s.vmax[k] = l.velocity;
    s.lower[k] = l.lower;
    s.upper[k] = l.upper;
    s.links.push_back(spec.actuators[k].link);
  }
  return s;
}

TEST(KitchenActions, AreJointVelocitiesIntegratedFromTheMeasuredPositions) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  task->reset(3);
  const int robot = task->scene().bodyIndex("panda");
  const ServoLimits s = servoLimits(task->scene(), robot);
  ASSERT_EQ(s.vmax.size(), 9);
  EXPECT_DOUBLE_EQ(s.vmax[0], 2.175);  // the URDF's limits: j1-j4 2.175, j5-j7 2.61 rad/s, fingers 0.2 m/s
  EXPECT_DOUBLE_EQ(s.vmax[6], 2.61);
  EXPECT_DOUBLE_EQ(s.vmax[7], 0.2);
  Eigen::VectorXd a(9);
  a << 1, -1, 0.5, -0.5, 0.25, -0.25, 0, -1, 1;
  Eigen::VectorXd q(9);
  for (int k = 0; k < 9; ++k) q[k] = task->world().jointPosition(robot, s.links[k]);
  task->step(a);
  const double dt = task->info().env_step_seconds;
  for (int k = 0; k < 9; ++k) {
    const double expected = std::clamp(q[k] + a[k] * s.vmax[k] * dt, s.lower[k], s.upper[k]);
    EXPECT_NEAR(task->world().actuatorTarget(robot, k), expected, 1e-12) << "servo " << k;
  }
}

TEST(KitchenActions, ZeroActionHoldsTheArm) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  const Eigen::VectorXd start = task->reset(4).proprio;
  Eigen::VectorXd q = start;
  for (int t = 0; t < task->maxPolicySteps(); ++t) q = task->step(Eigen::VectorXd::Zero(9)).observation.proprio;
  EXPECT_LT((q - start).cwiseAbs().maxCoeff(), 0.05) << "the arm sagged over an episode of zero velocities";
}

TEST(KitchenStart, PerturbsEachJointByFivePercentOfItsRangeAtMost) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  const ServoLimits s = servoLimits(task->scene(), task->scene().bodyIndex("panda"));
  std::vector<Eigen::VectorXd> starts;
  for (uint64_t seed = 0; seed < 40; ++seed) starts.push_back(task->reset(seed).proprio);
  for (int k = 0; k < 9; ++k) {
    double lo = 1e9, hi = -1e9;
    for (const auto& q : starts) lo = std::min(lo, q[k]), hi = std::max(hi, q[k]);
    EXPECT_LE(hi - lo, 0.05 * (s.upper[k] - s.lower[k]) + 1e-9) << "joint " << k;
    if (k < 7) EXPECT_GT(hi - lo, 0.03 * (s.upper[k] - s.lower[k])) << "joint " << k << " is hardly perturbed";
  }
}

/// One expert episode: its length in policy steps, whether it succeeded, how often the finger
/// command turned from opening to closing, and the largest arm action magnitude per step.
struct Episode {
  int steps = 0;
  bool success = false;
  int closes = 0;
  std::vector<double> arm_max;
};

Episode expertEpisode(Task& task, uint64_t seed) {
  Episode e;
  task.reset(seed);
  bool closing = false;
  for (int t = 0; t < task.maxPolicySteps(); ++t) {
    const Eigen::VectorXd a = task.expertAction();
    const bool close = a.tail<2>().mean() < -0.5;
    if (close && !closing) ++e.closes;
    if (a.tail<2>().mean() > 0.5) closing = false;
    closing = closing || close;
    e.arm_max.push_back(a.head<7>().cwiseAbs().maxCoeff());
    const StepResult r = task.step(a);
    ++e.steps;
    if (r.terminated || r.truncated) break;
  }
  e.success = task.episodeSuccess();
  return e;
}

TEST(KitchenExpert, MicroOpenClosesOnceMovesLargeAndFinishesWithSlack) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  std::vector<int> lengths;
  std::vector<double> arm_max;
  for (uint64_t seed = 1000; seed < 1040; ++seed) {
    const Episode e = expertEpisode(*task, seed);
    EXPECT_TRUE(e.success) << "seed " << seed;
    EXPECT_EQ(e.closes, 1) << "seed " << seed << ": the gripper must close once and keep holding";
    lengths.push_back(e.steps);
    arm_max.insert(arm_max.end(), e.arm_max.begin(), e.arm_max.end());
  }
  std::sort(lengths.begin(), lengths.end());
  EXPECT_LE(lengths[lengths.size() / 2], 0.7 * task->maxPolicySteps()) << "median episode leaves no slack";
  // Moves saturate while far from the goal: most steps command a good fraction of the range.
  const double large = std::count_if(arm_max.begin(), arm_max.end(), [](double m) { return m > 0.3; });
  EXPECT_GT(large / arm_max.size(), 0.6);
}

/// Pixels of body `body` in a segmentation image, and the width of their bounding box.
std::pair<int, int> bodyPixels(const cv::Mat& seg, int body, int link = -1) {
  int count = 0, x0 = seg.cols, x1 = -1;
  for (int y = 0; y < seg.rows; ++y)
    for (int x = 0; x < seg.cols; ++x) {
      const cv::Vec2i v = seg.at<cv::Vec2i>(y, x);
      if (v[0] != body || (link >= 0 && v[1] != link)) continue;
      ++count;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
  return {count, x1 >= x0 ? x1 - x0 + 1 : 0};
}

TEST(KitchenCamera, ArmDoesNotHideTheMicrowaveAndTheDoorSpans8PixelsAt48) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  const int microwave = task->scene().bodyIndex("microwave");
  const int door = task->scene().bodies[microwave].model->linkIndex("micro_door");
  const Camera& cam = task->camera("left_cap2");
  RenderOptions full, hidden;
  full.width = full.height = hidden.width = hidden.height = 48;
  hidden.view = View::NoRobot;
  int steps = 0, mostly_visible = 0;
  for (uint64_t seed = 1000; seed < 1003; ++seed) {
    task->reset(seed);
    for (int t = 0; t < task->maxPolicySteps(); ++t) {
      const cv::Mat seg = task->renderer().segmentation(task->world(), cam, full);
      const int shown = bodyPixels(seg, microwave).first;
      const int all = bodyPixels(task->renderer().segmentation(task->world(), cam, hidden), microwave).first;
      ++steps;
      mostly_visible += shown >= 0.8 * all;
      EXPECT_GE(bodyPixels(seg, microwave, door).second, 8) << "seed " << seed << " step " << t;
      const StepResult r = task->step(task->expertAction());
      if (r.terminated || r.truncated) break;
    }
  }
  EXPECT_GE(mostly_visible, 0.9 * steps) << "the arm hides the microwave on too many steps";
}

}  // namespace
}  // namespace mb
