// The privileged-state upper bound (bench/configs/upper-bound.yaml) on every registered task, at a
// size that fits CI: one seed, 25 demonstrations, 20 evaluation episodes, the config's training
// length at lr 1e-3. The full check (2 seeds, 50 episodes, lr 1e-3 and 1e-4) is in
// docs/validity.md; this one guards against an expert change that makes a task hard to clone.
// The bound is 70 % (14 of 20): the full check measured 90-100 % per run, and training differs in
// the last bits between CPUs, so the margin is left for that and for binomial noise (at a true
// 90 %, 13 or fewer of 20 has probability 0.2 %).

#include "bench/pipeline/sweep.h"
#include "envs/tasks/registry.h"
#include "tests/process.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// One test per task, so that each stays well inside ctest's time limit.
class UpperBound : public ::testing::TestWithParam<std::string> {};

TEST_P(UpperBound, StatePolicyClonesTheExpert) {
  const std::string task = GetParam();
  std::string stem = task;
  for (char& c : stem)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  const fs::path dir = fs::temp_directory_path() / ("mb_upper_bound_" + stem + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const mb::testing::ProcessRun run = mb::testing::runBench(
      "run --config upper-bound --tasks " + task + " --seeds 1 --set eval_episodes=20 --cache '" +
      (dir / "cache").string() + "' --out '" + (dir / "run").string() + "'");
  ASSERT_EQ(run.status, 0) << run.output;
  const std::vector<mb::bench::RunRecord> records = mb::bench::readRecords((dir / "run").string());
  ASSERT_EQ(records.size(), 1u);
  const mb::bench::RunRecord& r = records[0];
  EXPECT_EQ(r.task, task);
  EXPECT_EQ(r.demos, 25);
  EXPECT_EQ(r.episodes, 20);
  EXPECT_GE(r.successes, 14) << task << ": the state policy succeeded in " << r.successes << " of " << r.episodes
                             << " episodes; its expert is hard to clone (docs/validity.md)";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Tasks, UpperBound, ::testing::ValuesIn(mb::taskIds()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

}  // namespace
