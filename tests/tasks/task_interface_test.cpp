// The Gymnasium-like interface: determinism of resets and steps, images, bad actions, registry.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mb {
namespace {

class EveryTask : public ::testing::TestWithParam<std::string> {};

/// Hashes of the simulation state after each expert step of one episode, and the last image.
std::vector<uint64_t> rollout(Task& task, uint64_t seed, int steps, cv::Mat* last_image) {
  std::vector<uint64_t> hashes;
  Observation o = task.reset(seed);
  hashes.push_back(task.world().state().hash());
  for (int t = 0; t < steps; ++t) {
    StepResult r = task.step(task.expertAction());
    hashes.push_back(task.world().state().hash());
    o = r.observation;
  }
  if (last_image) *last_image = o.images.begin()->second.clone();
  return hashes;
}

TEST_P(EveryTask, SameSeedGivesBitIdenticalStatesAndImages) {
  auto a = makeTask(GetParam());
  auto b = makeTask(GetParam());
  RenderOptions opts;
  opts.width = opts.height = 64;
  a->setRenderOptions(opts);
  b->setRenderOptions(opts);
  cv::Mat ia, ib, ia2;
  const auto ha = rollout(*a, 7, 12, &ia);
  const auto hb = rollout(*b, 7, 12, &ib);
  EXPECT_EQ(ha, hb);
  ASSERT_EQ(ia.size(), ib.size());
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0);
  // A used task resets exactly like a fresh one.
  rollout(*a, 3, 5, nullptr);
  const auto ha2 = rollout(*a, 7, 12, &ia2);
  EXPECT_EQ(ha, ha2);
  EXPECT_EQ(cv::norm(ia, ia2, cv::NORM_INF), 0.0);
}

TEST_P(EveryTask, DifferentSeedsGiveDifferentStarts) {
  auto t = makeTask(GetParam());
  t->setRenderOptions(RenderOptions{}, false);
  t->reset(1);
  const uint64_t h1 = t->world().state().hash();
  t->reset(2);
  EXPECT_NE(h1, t->world().state().hash());
}

TEST_P(EveryTask, ObservationHasEveryCameraAt224) {
  auto t = makeTask(GetParam());
  const Observation o = t->reset(0);
  ASSERT_EQ(o.images.size(), t->info().cameras.size());
  for (const auto& [name, image] : o.images) {
    EXPECT_EQ(image.cols, 224);
    EXPECT_EQ(image.rows, 224);
    EXPECT_EQ(image.type(), CV_8UC3);
  }
  EXPECT_GT(o.proprio.size(), 0);
  EXPECT_GT(o.object_state.size(), 0);
}

TEST_P(EveryTask, InvalidActionsAreErrors) {
  auto t = makeTask(GetParam());
  t->setRenderOptions(RenderOptions{}, false);
  t->reset(0);
  const int n = t->info().action_dim;
  EXPECT_THROW(t->step(Eigen::VectorXd::Zero(n + 1)), std::invalid_argument);
  Eigen::VectorXd nan = Eigen::VectorXd::Zero(n);
  nan[0] = std::nan("");
  EXPECT_THROW(t->step(nan), std::invalid_argument);
  EXPECT_NO_THROW(t->step(Eigen::VectorXd::Zero(n)));
}

TEST_P(EveryTask, HorizonTruncatesEpisode) {
  auto t = makeTask(GetParam());
  t->setRenderOptions(RenderOptions{}, false);
  t->reset(0);
  StepResult r;
  int steps = 0;
  while (!r.truncated && !r.terminated && steps < 1000) {
    r = t->step(Eigen::VectorXd::Zero(t->info().action_dim));
    ++steps;
  }
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(steps, t->maxPolicySteps());
}

INSTANTIATE_TEST_SUITE_P(Tasks, EveryTask, ::testing::ValuesIn(taskIds()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

TEST(Registry, UnknownIdNamesIt) {
  try {
    makeTask("metaworld/no-such-task");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("metaworld/no-such-task"), std::string::npos);
  }
}

TEST(Registry, Selections) {
  EXPECT_EQ(selectTasks("all"), taskIds());
  for (const auto& id : selectTasks("metaworld")) EXPECT_EQ(id.rfind("metaworld/", 0), 0u);
  EXPECT_THROW(selectTasks("metaworld/drawer-close,bogus"), std::invalid_argument);
  // Suites and ids mix in one list, each id once, in the order given.
  const std::vector<std::string> mixed = selectTasks("robosuite/panda-lift,metaworld,robosuite/panda-lift");
  ASSERT_EQ(mixed.size(), selectTasks("metaworld").size() + 1);
  EXPECT_EQ(mixed.front(), "robosuite/panda-lift");
  EXPECT_EQ(mixed[1].rfind("metaworld/", 0), 0u);
  EXPECT_THROW(selectTasks(","), std::invalid_argument);
}

}  // namespace
}  // namespace mb
