// The BC policy and the observation composer: +Temp stacking by hand, training that learns,
// determinism, save/load round trip and a damaged file.

#include "policy/bc_policy.h"
#include "policy/observation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mb::policy;

TEST(Observation, TempRepeatsTheFirstFrameAndAppendsState) {
  ObservationSpec spec;
  spec.frames = 3;
  spec.proprio = true;
  const float emb[] = {1, 2, 3, 4};  // 4 steps, embed_dim 1
  const float prop[] = {10, 11, 12, 13};
  const auto rows = composeEpisode(spec, 4, emb, 1, nullptr, 0, prop, 1);
  ASSERT_EQ(spec.inputDim(1, 0, 1), 4);
  const std::vector<float> expected = {1, 1, 1, 10, 1, 1, 2, 11, 1, 2, 3, 12, 2, 3, 4, 13};
  EXPECT_EQ(rows, expected);

  // The rolling history of an evaluation episode gives the same rows.
  FrameHistory h(spec, 1);
  std::vector<float> row(4);
  for (int t = 0; t < 4; ++t) {
    if (t == 0) h.reset(&emb[0]); else h.push(&emb[t]);
    h.compose(nullptr, 0, &prop[t], 1, row.data());
    EXPECT_EQ(row, std::vector<float>(expected.begin() + 4 * t, expected.begin() + 4 * t + 4)) << "step " << t;
  }
}

TEST(Observation, StateOnlyRowsAndEmptySpecRejected) {
  ObservationSpec spec;
  spec.frames = 0;
  spec.object_state = true;
  spec.proprio = true;
  const float st[] = {1, 2, 3, 4}, pr[] = {5, 6};
  EXPECT_EQ(composeEpisode(spec, 2, nullptr, 0, st, 2, pr, 1), (std::vector<float>{1, 2, 5, 3, 4, 6}));
  ObservationSpec empty;
  empty.frames = 0;
  EXPECT_THROW(empty.validate(), std::invalid_argument);
}

namespace {
// Demos of a smooth target a = tanh(W x) for random x.
std::vector<DemoData> makeDemos(int n_demos, int steps, int d, int a, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  std::vector<float> w(static_cast<size_t>(d * a));
  for (auto& v : w) v = normal(rng) * 0.5f;
  std::vector<DemoData> demos(n_demos);
  for (auto& demo : demos) {
    demo.steps = steps;
    for (int t = 0; t < steps; ++t) {
      std::vector<float> x(d);
      for (auto& v : x) v = normal(rng);
      demo.inputs.insert(demo.inputs.end(), x.begin(), x.end());
      for (int j = 0; j < a; ++j) {
        float s = 0;
        for (int i = 0; i < d; ++i) s += w[j * d + i] * x[i];
        demo.actions.push_back(std::tanh(s));
      }
    }
  }
  return demos;
}

PolicyConfig smallConfig(Head head) {
  PolicyConfig c;
  c.head = head;
  c.input_dim = 6;
  c.action_dim = 2;
  c.steps = 300;
  c.batch = 32;
  c.lr = 1e-3;
  c.seed = 7;
  return c;
}
}  // namespace

TEST(BcPolicy, LearnsAndIsDeterministic) {
  const auto demos = makeDemos(4, 50, 6, 2, 1);
  for (Head head : {Head::protocol, Head::r3m}) {
    BcPolicy p1(smallConfig(head)), p2(smallConfig(head));
    const TrainStats s1 = p1.train(demos), s2 = p2.train(demos);
    std::printf("%s head: loss %.6g -> %.6g (ratio %.4f)\n", to_string(head).c_str(), s1.first_loss, s1.final_loss,
                s1.final_loss / s1.first_loss);
    EXPECT_LT(s1.final_loss, 0.6 * s1.first_loss) << to_string(head);
    EXPECT_EQ(s1.final_loss, s2.final_loss) << to_string(head);
    const auto a1 = p1.act(demos[0].inputs.data(), 50), a2 = p2.act(demos[0].inputs.data(), 50);
    EXPECT_EQ(a1, a2);
    for (float v : a1) EXPECT_LE(std::abs(v), 1.0f);
    PolicyConfig other = smallConfig(head);
    other.seed = 8;
    BcPolicy p3(other);
    p3.train(demos);
    EXPECT_NE(p3.act(demos[0].inputs.data(), 50), a1) << "another seed gives other weights";
  }
}

// Heads trained together (different seeds, data and standardization) end with the same weights,
// to the last bit, as each trained alone: the batched kernels never mix one head's numbers with
// another's.
TEST(BcPolicy, TrainedTogetherEqualsTrainedAlone) {
  const auto demos = makeDemos(5, 30, 6, 2, 4);
  const std::vector<DemoData> fewer(demos.begin(), demos.begin() + 2);
  for (Head head : {Head::protocol, Head::r3m}) {
    PolicyConfig base = smallConfig(head);
    base.steps = 100;
    std::vector<PolicyConfig> configs(3, base);
    configs[1].seed = 11;
    configs[2].seed = 12;
    configs[2].standardize = true;
    const std::vector<const std::vector<DemoData>*> data = {&demos, &fewer, &demos};
    std::vector<std::unique_ptr<BcPolicy>> alone, together;
    std::vector<TrainJob> jobs;
    std::vector<TrainStats> alone_stats;
    for (size_t h = 0; h < configs.size(); ++h) {
      alone.push_back(std::make_unique<BcPolicy>(configs[h]));
      alone_stats.push_back(alone.back()->train(*data[h]));
      PolicyConfig on_two = configs[h];
      on_two.threads = 2;  // heads spread over two threads: still the numbers of each alone
      together.push_back(std::make_unique<BcPolicy>(on_two));
      jobs.push_back({together.back().get(), data[h]});
    }
    const std::vector<TrainStats> together_stats = trainTogether(jobs);
    ASSERT_EQ(together_stats.size(), 3u);
    for (size_t h = 0; h < configs.size(); ++h) {
      EXPECT_EQ(together_stats[h].first_loss, alone_stats[h].first_loss) << to_string(head) << " head " << h;
      EXPECT_EQ(together_stats[h].final_loss, alone_stats[h].final_loss) << to_string(head) << " head " << h;
      EXPECT_EQ(together[h]->act(demos[3].inputs.data(), 30), alone[h]->act(demos[3].inputs.data(), 30))
          << to_string(head) << " head " << h;
    }
    EXPECT_NE(together[0]->act(demos[3].inputs.data(), 30), together[1]->act(demos[3].inputs.data(), 30));
  }
}

// Training's hand-written backward pass gives autograd's gradients (float rounding apart).
TEST(BcPolicy, BackwardMatchesAutograd) {
  for (Head head : {Head::protocol, Head::r3m}) {
    PolicyConfig c = smallConfig(head);
    c.input_dim = 9;
    c.action_dim = 3;
    EXPECT_LT(backwardCheck(c, 17), 1e-4) << to_string(head);
  }
}

TEST(BcPolicy, TrainTogetherRejectsMismatchedPolicies) {
  const auto demos = makeDemos(2, 10, 6, 2, 1);
  BcPolicy p(smallConfig(Head::protocol));
  PolicyConfig other = smallConfig(Head::protocol);
  other.lr = 1e-4;
  BcPolicy q(other);
  EXPECT_THROW(trainTogether({{&p, &demos}, {&q, &demos}}), std::invalid_argument);
  EXPECT_THROW(trainTogether({{&p, &demos}, {&p, &demos}}), std::invalid_argument);
  EXPECT_THROW(trainTogether({}), std::invalid_argument);
}

TEST(BcPolicy, SaveLoadRoundTripAndDamagedFile) {
  const fs::path dir = fs::temp_directory_path() / ("mb_policy_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PolicyConfig c = smallConfig(Head::protocol);
  c.standardize = true;
  BcPolicy p(c);
  const auto demos = makeDemos(2, 20, 6, 2, 3);
  p.train(demos);
  const std::string path = (dir / "p.pt").string();
  p.save(path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  auto q = BcPolicy::load(path);
  EXPECT_EQ(q->config().input_dim, 6);
  EXPECT_TRUE(q->config().standardize);
  EXPECT_EQ(q->act(demos[1].inputs.data(), 20), p.act(demos[1].inputs.data(), 20));

  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  try {
    BcPolicy::load(path);
    FAIL() << "a truncated file loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(BcPolicy::load((dir / "missing.pt").string()), std::runtime_error);
  // A folder where the policy file is expected is an error naming it (was "no such file").
  const std::string folder = (dir / "folder.pt").string();
  fs::create_directories(folder);
  try {
    BcPolicy::load(folder);
    FAIL() << "a folder loaded as a policy";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("policy " + folder + ": is a folder, not a file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(BcPolicy, BadDataRejected) {
  BcPolicy p(smallConfig(Head::protocol));
  EXPECT_THROW(p.train({}), std::invalid_argument);
  auto demos = makeDemos(1, 5, 6, 2, 1);
  demos[0].actions.pop_back();
  EXPECT_THROW(p.train(demos), std::invalid_argument);
  PolicyConfig bad = smallConfig(Head::protocol);
  bad.steps = 0;
  EXPECT_THROW(BcPolicy{bad}, std::invalid_argument);
  EXPECT_THROW(parseHead("mlp"), std::invalid_argument);
}
