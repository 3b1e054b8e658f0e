// The episode runner on a synthetic task (no bodies, no cameras): recording, ordering, threads.

#include "bench/demos/episode.h"
#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>

using namespace mb;
using namespace mb::bench;

namespace {

/// x moves by the action; the predicate holds once x >= goal. The expert's delay varies with the
/// seed so that threads finish out of order.
class CountingTask : public Task {
 public:
  explicit CountingTask(int horizon = 20, double goal = 3.0) : goal_(goal) {
    info_.id = "test/counting";
    info_.suite = "test";
    info_.robot = "none";
    info_.horizon = horizon;
    info_.action_repeat = 2;
    info_.action_dim = 2;
    info_.success_steps = 2;
    info_.env_step_seconds = 0.01;
    finalize(std::make_shared<Scene>(), {});
  }
  Eigen::VectorXd expertAction() override {
    std::this_thread::sleep_for(std::chrono::microseconds((seed_ * 7919) % 2000));
    return Eigen::Vector2d(speed_, -0.5);
  }
  std::vector<Eigen::Vector3d> markerPoints() const override { return {}; }

 protected:
  void resetTask(std::mt19937_64& rng) override {
    x_ = 0;
    speed_ = std::uniform_real_distribution<double>(0.05, 0.3)(rng);
    seed_ = rng() % 1000;
    last_seed_draw_ = seed_;
  }
  void applyAction(const Eigen::VectorXd& a) override { x_ += a[0]; }
  int substepsPerEnvStep() const override { return 1; }
  bool successPredicate() const override { return x_ >= goal_; }
  Eigen::VectorXd proprio() const override { return Eigen::Vector3d(x_, speed_, 1.0); }
  Eigen::VectorXd objectState() const override { return Eigen::Vector2d(goal_ - x_, static_cast<double>(last_seed_draw_)); }

 private:
  double goal_, x_ = 0, speed_ = 0;
  uint64_t seed_ = 0, last_seed_draw_ = 0;
};

std::vector<uint64_t> seedsFrom(uint64_t first, int n) {
  std::vector<uint64_t> s;
  for (int i = 0; i < n; ++i) s.push_back(first + i);
  return s;
}

}  // namespace

TEST(Episode, RecordsOneRowPerPolicyStep) {
  CountingTask task(20, 1e9);  // never succeeds: truncated at the horizon
  task.setRenderOptions(RenderOptions{}, false);
  EpisodeResult r = runExpertEpisode(task, 5);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.policy_steps, task.maxPolicySteps());
  const EpisodeRecord& rec = r.record;
  EXPECT_EQ(rec.seed, 5u);
  EXPECT_EQ(rec.size(), 10);
  EXPECT_EQ(rec.actions.cols(), 2);
  EXPECT_EQ(rec.proprio.cols(), 3);
  EXPECT_EQ(rec.object_state.cols(), 2);
  EXPECT_EQ(rec.states.rows(), 10);
  EXPECT_GE(rec.states.cols(), 1);  // at least the time
  EXPECT_TRUE(rec.images.empty());
  ASSERT_EQ(rec.dones.size(), 10u);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(rec.dones[t], t == 9 ? 1 : 0);
  // Row t is the observation before step t: x starts at 0 and grows by 2 * speed per policy step.
  const float speed = rec.proprio(0, 1);
  EXPECT_FLOAT_EQ(rec.proprio(0, 0), 0.0f);
  for (int t = 1; t < 10; ++t) EXPECT_NEAR(rec.proprio(t, 0), 2 * speed * t, 1e-5);
  // The state's time (first entry of flatten()) is the simulated time before the step.
  EXPECT_DOUBLE_EQ(rec.states(0, 0), 0.0);
  EXPECT_GT(rec.states(1, 0), rec.states(0, 0));
}

TEST(Episode, SuccessTerminates) {
  CountingTask task(200, 1.0);
  task.setRenderOptions(RenderOptions{}, false);
  EpisodeResult r = runExpertEpisode(task, 1);
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.terminated);
  EXPECT_LT(r.policy_steps, task.maxPolicySteps());
  EXPECT_EQ(r.record.dones.back(), 1);
  EXPECT_EQ(r.record.rewards[r.record.size() - 1], 1.0f);
  EXPECT_EQ(r.record.rewards[0], 0.0f);
}

TEST(Episode, SameSeedSameRecord) {
  CountingTask a, b;
  a.setRenderOptions(RenderOptions{}, false);
  b.setRenderOptions(RenderOptions{}, false);
  runExpertEpisode(a, 99);  // a has run another episode before: reset must not depend on it
  EpisodeRecord x = runExpertEpisode(a, 3).record, y = runExpertEpisode(b, 3).record;
  EXPECT_EQ(x.actions, y.actions);
  EXPECT_EQ(x.proprio, y.proprio);
  EXPECT_EQ(x.states, y.states);
}

TEST(Episode, ActionNoisePerturbsTheStatesAndRecordsTheExpertsActions) {
  auto task = mb::makeTask("robosuite/panda-lift");
  task->setRenderOptions(RenderOptions{}, false);
  RecordOptions noisy;
  noisy.action_noise = 0.1;
  const EpisodeRecord plain = runExpertEpisode(*task, 7).record;
  const EpisodeRecord a = runExpertEpisode(*task, 7, noisy).record, b = runExpertEpisode(*task, 7, noisy).record;
  EXPECT_EQ(a.actions, b.actions);  // the noise comes from the episode seed
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.actions.row(0), plain.actions.row(0));  // same start, the expert's action recorded
  ASSERT_GT(a.size(), 1);
  EXPECT_NE(a.proprio.row(1), plain.proprio.row(1));  // the executed action was perturbed
  // Each recorded action is the expert's in the state it was taken in.
  const SimState shape = task->world().state();
  for (Eigen::Index t = 0; t < a.actions.rows(); ++t) {
    const double* row = a.states.row(t).data();
    task->world().setState(SimState::unflatten(std::vector<double>(row, row + a.states.cols()), shape));
    EXPECT_EQ(task->expertAction().cast<float>().transpose(), a.actions.row(t)) << "step " << t;
  }
}

TEST(Episode, ParallelResultsInIndexOrderForAnyThreadCount) {
  const auto seeds = seedsFrom(100, 17);
  auto run = [&](int threads, int max_pending) {
    ParallelOptions opts;
    opts.threads = threads;
    opts.render_enabled = false;
    opts.max_pending = max_pending;
    std::vector<EpisodeResult> out;
    std::vector<size_t> order;
    runExpertEpisodes([] { return std::make_unique<CountingTask>(); }, seeds, opts,
                      [&](size_t i, EpisodeResult&& r) {
                        order.push_back(i);
                        out.push_back(std::move(r));
                      });
    for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
    return out;
  };
  std::vector<EpisodeResult> one = run(1, 0);
  ASSERT_EQ(one.size(), seeds.size());
  for (auto [threads, pending] : std::vector<std::pair<int, int>>{{2, 0}, {4, 0}, {3, 1}, {32, 0}}) {
    std::vector<EpisodeResult> many = run(threads, pending);
    ASSERT_EQ(many.size(), one.size()) << threads;
    for (size_t i = 0; i < one.size(); ++i) {
      EXPECT_EQ(many[i].record.seed, seeds[i]);
      EXPECT_EQ(many[i].success, one[i].success);
      EXPECT_EQ(many[i].record.actions, one[i].record.actions) << threads << " threads, episode " << i;
      EXPECT_EQ(many[i].record.proprio, one[i].record.proprio);
      EXPECT_EQ(many[i].record.object_state, one[i].record.object_state);
      EXPECT_EQ(many[i].record.states, one[i].record.states);
    }
  }
}

TEST(Episode, ParallelRethrowsWorkerAndSinkErrors) {
  ParallelOptions opts;
  opts.threads = 3;
  opts.render_enabled = false;
  std::atomic<int> built{0};
  auto factory = [&]() -> std::unique_ptr<Task> {
    if (built++ == 1) throw std::runtime_error("factory failed on purpose");
    return std::make_unique<CountingTask>();
  };
  EXPECT_THROW(runExpertEpisodes(factory, seedsFrom(0, 12), opts, [](size_t, EpisodeResult&&) {}), std::runtime_error);

  size_t calls = 0;
  try {
    runExpertEpisodes([] { return std::make_unique<CountingTask>(); }, seedsFrom(0, 12), opts,
                      [&](size_t i, EpisodeResult&&) {
                        ++calls;
                        if (i == 4) throw std::invalid_argument("sink failed on purpose");
                      });
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sink failed on purpose");
  }
  EXPECT_EQ(calls, 5u);

  opts.threads = 0;
  EXPECT_THROW(runExpertEpisodes([] { return std::make_unique<CountingTask>(); }, seedsFrom(0, 2), opts,
                                 [](size_t, EpisodeResult&&) {}),
               std::invalid_argument);
}

TEST(Episode, EnvArgsJson) {
  CountingTask task;
  RenderOptions r;
  r.view = View::NoRobot;
  r.marker = true;
  r.width = r.height = 64;
  DemoFileInfo info = demoFileInfo(task.info(), r);
  EXPECT_EQ(info.env, "test/counting");
  EXPECT_EQ(info.view, "no-robot");
  EXPECT_TRUE(info.marker);
  EXPECT_NE(info.env_args.find("\"env_name\":\"test/counting\""), std::string::npos) << info.env_args;
  EXPECT_NE(info.env_args.find("\"image_width\":64"), std::string::npos) << info.env_args;
  EXPECT_NE(info.env_args.find("\"view\":\"no-robot\""), std::string::npos) << info.env_args;
}
