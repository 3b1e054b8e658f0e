// The kitchen (docs/kitchen.md): its velocity actions and start, the shared scene at the
// original's layout, the original's success rule, and the properties that make each task's expert
// cloneable: short episodes, at most one close of the gripper, large moves, and a camera in which
// the arm does not hide the part the expert works at.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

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
  EXPECT_LT((q - start).cwiseAbs().maxCoeff(), 0.005) << "the arm sagged over an episode of zero velocities (its weight is compensated)";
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
    if (k < 7) {
      EXPECT_GT(hi - lo, 0.03 * (s.upper[k] - s.lower[k])) << "joint " << k << " is hardly perturbed";
    }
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

/// The kitchen's registered tasks.
std::vector<std::string> kitchenTasks() { return selectTasks("kitchen"); }

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

class KitchenExpert : public ::testing::TestWithParam<std::string> {};

TEST_P(KitchenExpert, ClosesAtMostOnceMovesLargeAndFinishesWithSlack) {
  auto task = makeTask(GetParam());
  task->setRenderOptions(RenderOptions{}, false);
  std::vector<int> lengths;
  std::vector<double> arm_max;
  for (uint64_t seed = 1000; seed < 1040; ++seed) {
    const Episode e = expertEpisode(*task, seed);
    EXPECT_LE(e.closes, 1) << "seed " << seed << ": the gripper closes once at most and never reopens to regrasp";
    lengths.push_back(e.steps);
    arm_max.insert(arm_max.end(), e.arm_max.begin(), e.arm_max.end());
  }
  std::sort(lengths.begin(), lengths.end());
  EXPECT_LE(lengths[lengths.size() / 2], 0.7 * task->maxPolicySteps()) << "median episode leaves no slack";
  // Moves saturate while far from the goal: most steps command a good fraction of the range.
  const double large = std::count_if(arm_max.begin(), arm_max.end(), [](double m) { return m > 0.3; });
  EXPECT_GT(large / arm_max.size(), 0.6);
}

INSTANTIATE_TEST_SUITE_P(Tasks, KitchenExpert, ::testing::ValuesIn(kitchenTasks()), testName);

/// The link of the original's interact_site per task: the part the expert works at.
std::pair<std::string, std::string> partOfInterest(const std::string& id) {
  if (id == "kitchen/micro-open") return {"microwave", "micro_handle"};
  if (id == "kitchen/knob1-on") return {"burners", "knob1"};
  if (id == "kitchen/sdoor-open") return {"slide_cabinet", "slide_handle"};
  if (id == "kitchen/light-on") return {"light", "light_switch"};
  return {"hinge_cabinet", "left_handle"};
}

TEST(KitchenScene, PiecesStandWhereTheOriginalHasThem) {
  // The original's sites relative to the robot base (docs/kitchen.md), to 1 cm.
  auto task = makeTask("kitchen/micro-open");
  task->reset(0);
  const World& w = task->world();
  const Scene& s = task->scene();
  auto at = [&](const std::string& body, const std::string& link) -> Eigen::Vector3d {
    const int b = s.bodyIndex(body);
    return w.linkPose(b, s.bodies[b].model->linkIndex(link)).translation();
  };
  // A knob's site: 0.035 in front of the hood's face, on the knob's axis.
  auto knob_site = [&](const std::string& knob) -> Eigen::Vector3d {
    const int b = s.bodyIndex("burners");
    return Eigen::Vector3d(w.linkPose(b, s.bodies[b].model->linkIndex(knob)) * Eigen::Vector3d(0, -0.035, 0));
  };
  EXPECT_LT((knob_site("knob1") - Eigen::Vector3d(-0.133, 0.640, 0.426)).norm(), 0.01);
  EXPECT_LT((knob_site("knob2") - Eigen::Vector3d(-0.256, 0.640, 0.426)).norm(), 0.01);
  EXPECT_LT((knob_site("knob3") - Eigen::Vector3d(-0.133, 0.640, 0.540)).norm(), 0.01);
  EXPECT_LT((knob_site("knob4") - Eigen::Vector3d(-0.256, 0.640, 0.540)).norm(), 0.01);
  // The two wall cabinets stand where the original has them, moved as docs/kitchen.md says: the
  // slide cabinet 0.3 m right and 0.25 m nearer, the hinge cabinet 0.3 m right and 6 mm up.
  const Eigen::Vector3d slide_moved(0.3, -0.25, 0), hinge_moved(0.3, 0, 0.006);
  EXPECT_LT((at("slide_cabinet", "slide_handle") - Eigen::Vector3d(-0.108, 0.607, 0.800) - slide_moved).norm(), 0.01);
  EXPECT_LT((at("hinge_cabinet", "left_handle") - Eigen::Vector3d(-0.682, 0.582, 0.800) - hinge_moved).norm(), 0.01);
  EXPECT_LT((at("hinge_cabinet", "right_handle") - Eigen::Vector3d(-0.526, 0.582, 0.800) - hinge_moved).norm(), 0.01);
  EXPECT_LT((at("microwave", "micro_handle") - Eigen::Vector3d(-0.642, 0.492, -0.008)).norm(), 0.01);
  const int light = s.bodyIndex("light");
  const Eigen::Vector3d tip = w.linkPose(light, 1) * Eigen::Vector3d(0, -0.0815, 0);
  EXPECT_LT((tip - Eigen::Vector3d(-0.368, 0.616, 0.480)).norm(), 0.01);
}

TEST(KitchenSuccess, EveryOtherArticulationMustStayAtItsStart) {
  auto task = makeTask("kitchen/sdoor-open");
  task->setRenderOptions(RenderOptions{}, false);
  const Scene& s = task->scene();
  const int slide = s.bodyIndex("slide_cabinet"), burners = s.bodyIndex("burners");
  const int door = s.bodies[slide].model->linkIndex("slide_door"), knob2 = s.bodies[burners].model->linkIndex("knob2");
  task->reset(0);
  EXPECT_FALSE(task->step(Eigen::VectorXd::Zero(9)).success) << "the slide door closed";
  task->world().setJointPosition(slide, door, 0.40);  // within 0.066 of 0.44
  EXPECT_TRUE(task->step(Eigen::VectorXd::Zero(9)).success) << "the door open, everything else at its start";
  task->world().setJointPosition(burners, knob2, -0.3);  // more than 15 % of its range from 0
  EXPECT_FALSE(task->step(Eigen::VectorXd::Zero(9)).success) << "knob2 turned too";
  task->world().setJointPosition(burners, knob2, -0.2);  // within 0.2355 of 0
  EXPECT_TRUE(task->step(Eigen::VectorXd::Zero(9)).success);
  const int kettle = s.bodyIndex("kettle");
  Eigen::Isometry3d k = task->world().linkPose(kettle, 0);
  k.translation().x() += 0.5;  // more than 0.45 m from its start
  task->world().setBasePose(kettle, k);
  EXPECT_FALSE(task->step(Eigen::VectorXd::Zero(9)).success) << "the kettle moved";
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

class KitchenCamera : public ::testing::TestWithParam<std::string> {};

TEST_P(KitchenCamera, ArmDoesNotHideThePartOfInterest) {
  auto task = makeTask(GetParam());
  task->setRenderOptions(RenderOptions{}, false);
  const auto [body_name, link_name] = partOfInterest(GetParam());
  const int body = task->scene().bodyIndex(body_name);
  const int link = task->scene().bodies[body].model->linkIndex(link_name);
  const Camera& cam = task->camera(task->info().cameras.at(0));
  RenderOptions full, hidden;
  full.width = full.height = hidden.width = hidden.height = 96;
  hidden.view = View::NoRobot;
  int steps = 0, mostly_visible = 0;
  for (uint64_t seed = 1000; seed < 1003; ++seed) {
    task->reset(seed);
    for (int t = 0; t < task->maxPolicySteps(); ++t) {
      const int shown = bodyPixels(task->renderer().segmentation(task->world(), cam, full), body, link).first;
      const int all = bodyPixels(task->renderer().segmentation(task->world(), cam, hidden), body, link).first;
      ++steps;
      // Counted when the part is in view (the floating gripper of the no-robot view may cover it
      // while it works there) and the arm hides less than a fifth of it.
      mostly_visible += all > 0 && shown >= 0.8 * all;
      const StepResult r = task->step(task->expertAction());
      if (r.terminated || r.truncated) break;
    }
  }
  EXPECT_GE(mostly_visible, 0.8 * steps) << "the arm hides the part on too many steps";
  RecordProperty("mostly_visible_steps", mostly_visible);
  RecordProperty("steps", steps);
  std::printf("%s: part at least 80 %% visible on %d of %d steps\n", GetParam().c_str(), mostly_visible, steps);
}

INSTANTIATE_TEST_SUITE_P(Tasks, KitchenCamera, ::testing::ValuesIn(kitchenTasks()), testName);

TEST(KitchenCamera, MicrowaveDoorSpans8PixelsAt48) {
  auto task = makeTask("kitchen/micro-open");
  task->setRenderOptions(RenderOptions{}, false);
  const int microwave = task->scene().bodyIndex("microwave");
  const int door = task->scene().bodies[microwave].model->linkIndex("micro_door");
  RenderOptions o;
  o.width = o.height = 48;
  task->reset(1000);
  for (int t = 0; t < task->maxPolicySteps(); ++t) {
    const cv::Mat seg = task->renderer().segmentation(task->world(), task->camera("left_cap2"), o);
    EXPECT_GE(bodyPixels(seg, microwave, door).second, 8) << "step " << t;
    const StepResult r = task->step(task->expertAction());
    if (r.terminated || r.truncated) break;
  }
}

}  // namespace
}  // namespace mb
