// The views on real tasks: `no-robot` leaves no robot-body pixels (by segmentation) while the
// end effector stays; `marker` puts red pixels where the end effector projects; rendering never
// changes the physics.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

namespace mb {
namespace {

class Views : public ::testing::TestWithParam<std::string> {};

/// Pixels per role in a segmentation image.
std::map<LinkRole, int> countRoles(const Scene& scene, const cv::Mat& seg) {
  std::map<LinkRole, int> counts;
  for (int y = 0; y < seg.rows; ++y)
    for (int x = 0; x < seg.cols; ++x) {
      const cv::Vec2i v = seg.at<cv::Vec2i>(y, x);
      if (v[0] < 0) continue;
      ++counts[scene.bodies[v[0]].role(v[1])];
    }
  return counts;
}

TEST_P(Views, NoRobotHidesTheArmAndKeepsTheEndEffector) {
  auto task = makeTask(GetParam());
  task->setRenderOptions(RenderOptions{}, false);
  task->reset(5);
  for (int i = 0; i < 3; ++i) task->step(task->expertAction());
  const uint64_t before = task->world().state().hash();
  for (const std::string& cam : task->info().cameras) {
    RenderOptions full, hidden;
    hidden.view = View::NoRobot;
    const auto f = countRoles(task->scene(), task->renderer().segmentation(task->world(), task->camera(cam), full));
    const auto h = countRoles(task->scene(), task->renderer().segmentation(task->world(), task->camera(cam), hidden));
    EXPECT_GT(f.count(LinkRole::Robot) ? f.at(LinkRole::Robot) : 0, 100) << cam << ": the arm should be visible in full";
    EXPECT_EQ(h.count(LinkRole::Robot), 0u) << cam << ": robot-body pixels in no-robot";
    ASSERT_TRUE(h.count(LinkRole::EndEffector)) << cam << ": the end effector must stay";
    EXPECT_GT(h.at(LinkRole::EndEffector), 20);
    // The end effector may only gain pixels where the arm used to hide it.
    EXPECT_GE(h.at(LinkRole::EndEffector), f.count(LinkRole::EndEffector) ? f.at(LinkRole::EndEffector) : 0);
  }
  EXPECT_EQ(task->world().state().hash(), before) << "rendering changed the physics";
}

TEST_P(Views, MarkerIsRedAtTheProjectedEndEffector) {
  auto task = makeTask(GetParam());
  for (View view : {View::Full, View::NoRobot}) {
    for (int size : {224, 112}) {
      RenderOptions o;
      o.view = view;
      o.marker = true;
      o.width = o.height = size;
      task->setRenderOptions(o);
      const Observation obs = task->reset(2);
      const std::string cam = task->info().cameras.front();
      const Eigen::Vector3d p = task->camera(cam).project(task->markerPoints().front(), size, size);
      const int px = static_cast<int>(p.x()), py = static_cast<int>(p.y());
      ASSERT_TRUE(px >= 0 && py >= 0 && px < size && py < size) << "end effector outside the image";
      const cv::Mat& img = obs.images.at(cam);
      const cv::Vec3b c = img.at<cv::Vec3b>(py, px);
      EXPECT_EQ(c, cv::Vec3b(255, 0, 0)) << viewName(view) << " " << size;
      // The disk scales with resolution: its radius is about 5 px at 224.
      int red = 0;
      for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) red += img.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 0, 0);
      const double r = 5.0 * size / 224.0;
      EXPECT_GT(red, 0.6 * M_PI * r * r);
      EXPECT_LT(red, 2.0 * M_PI * (r + 1) * (r + 1));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, Views, ::testing::ValuesIn(taskIds()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

}  // namespace
}  // namespace mb
