// The bench executable: bad input gives a clear message and exit status 1; demos are the same
// for any thread count.

#include "bench/demos/demo_file.h"
#include "tests/process.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mb::bench;

namespace {

using mb::testing::ProcessRun;

ProcessRun bench(const std::string& args) { return mb::testing::runBench(args); }

fs::path tempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("mb_bench_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool taskRegistered(const std::string& id) {
  ProcessRun run = bench("tasks --tasks all");
  return run.output.find(id + " ") != std::string::npos || run.output.find(id + "\n") != std::string::npos;
}

const char* kTask = "metaworld/drawer-close";

#define EXPECT_FAILS_WITH(run, text)                                              \
  do {                                                                            \
    EXPECT_EQ((run).status, 1) << (run).output;                                   \
    EXPECT_NE((run).output.find(text), std::string::npos) << (run).output;        \
  } while (0)

}  // namespace

TEST(BenchCli, HelpOfEverySubcommand) {
  for (const char* sub : {"tasks", "render", "video", "demos", "perf", "perf sim"}) {
    ProcessRun run = bench(std::string(sub) + " --help");
    EXPECT_EQ(run.status, 0) << sub << ": " << run.output;
    EXPECT_NE(run.output.find("Usage"), std::string::npos) << sub << ": " << run.output;
  }
}

TEST(BenchCli, UnknownTaskId) {
  fs::path dir = tempDir("unknown");
  EXPECT_FAILS_WITH(bench("demos --task nosuch/task --episodes 1 --out '" + (dir / "d.hdf5").string() + "'"), "nosuch/task");
  EXPECT_FAILS_WITH(bench("render --task nosuch/task --out '" + dir.string() + "'"), "nosuch/task");
  EXPECT_FAILS_WITH(bench("video --task nosuch/task --out '" + (dir / "v.mp4").string() + "'"), "nosuch/task");
  EXPECT_FAILS_WITH(bench("perf sim --tasks nosuch/task --steps 1"), "nosuch/task");
  EXPECT_TRUE(fs::is_empty(dir)) << "an output or temporary file was written";
  fs::remove_all(dir);
}

// +Temp's flag is --temporal; --temp, its former name, still parses (the run then fails on the task id).
TEST(BenchCli, TemporalFlagAndItsFormerName) {
  fs::path dir = tempDir("temporal");
  for (const char* flag : {"--temporal", "--temp"})
    EXPECT_FAILS_WITH(bench(std::string("run ") + flag + " --tasks nosuch/task --encoder state --out '" +
                            (dir / "run").string() + "'"),
                      "unknown task id 'nosuch/task'");
  fs::remove_all(dir);
}

TEST(BenchCli, BadViewName) {
  fs::path dir = tempDir("view");
  EXPECT_FAILS_WITH(bench(std::string("render --task ") + kTask + " --view sideways --out '" + dir.string() + "'"), "sideways");
  EXPECT_FAILS_WITH(bench(std::string("demos --task ") + kTask + " --view sideways --episodes 1 --out '" +
                          (dir / "d.hdf5").string() + "'"),
                    "sideways");
  EXPECT_FAILS_WITH(bench(std::string("video --task ") + kTask + " --view sideways --out '" + (dir / "v.mp4").string() + "'"),
                    "sideways");
  fs::remove_all(dir);
}

TEST(BenchCli, BadSizeAndCounts) {
  fs::path dir = tempDir("size");
  const std::string out = " --out '" + (dir / "d.hdf5").string() + "'";
  EXPECT_FAILS_WITH(bench(std::string("render --task ") + kTask + " --size 0 --out '" + dir.string() + "'"), "size");
  EXPECT_FAILS_WITH(bench(std::string("demos --task ") + kTask + " --size 100000 --episodes 1" + out), "size");
  EXPECT_FAILS_WITH(bench(std::string("demos --task ") + kTask + " --episodes 0" + out), "--episodes");
  EXPECT_FAILS_WITH(bench(std::string("demos --task ") + kTask + " --threads 0 --episodes 1" + out), "--threads");
  EXPECT_FAILS_WITH(bench(std::string("video --task ") + kTask + " --policy random --out '" + (dir / "v.mp4").string() + "'"),
                    "random");
  EXPECT_FAILS_WITH(bench(std::string("video --task ") + kTask + " --out '" + (dir / "v.avi").string() + "'"), ".mp4");
  EXPECT_FAILS_WITH(bench("perf sim --steps 0"), "--steps");
  fs::remove_all(dir);
}

// Values that used to be accepted and then gave a silent wrong result or a late failure.
TEST(BenchCli, SilentlyWrongValuesAreErrorsUpFront) {
  const fs::path dir = tempDir("silent");
  const ProcessRun negative = bench("demos --task " + std::string(kTask) + " --episodes 1 --seed -1 --out '" +
                                  (dir / "d.hdf5").string() + "'");
  EXPECT_NE(negative.status, 0) << negative.output;  // CLI11's validation status
  EXPECT_NE(negative.output.find("--seed"), std::string::npos) << negative.output;
  EXPECT_FAILS_WITH(bench("run --config ci --tasks " + std::string(kTask) + " --set demos=[100] --out '" +
                          (dir / "r1").string() + "'"),
                    "max_demos");
  EXPECT_FAILS_WITH(bench("run --config ci --tasks " + std::string(kTask) + " --encoder state,nosuch:thing --out '" +
                          (dir / "r2").string() + "'"),
                    "nosuch:thing");
  EXPECT_FALSE(fs::exists(dir / "r2" / "records")) << "runs ran before the bad encoder spec was found";
  const fs::path dup = dir / "dup.yaml";
  std::ofstream(dup) << "seeds: 2\nlr: 0.001\nseeds: 3\n";
  EXPECT_FAILS_WITH(bench("run --config '" + dup.string() + "' --encoder state --out '" + (dir / "r3").string() + "'"),
                    "'seeds' appears twice");
  EXPECT_FAILS_WITH(bench("regress --z nan --baseline bench/configs/ci_baseline.json '" + dir.string() + "'"), "--z");
  fs::remove_all(dir);
}

// A demonstration cache file whose content is not what its name says (here: 48 px images under a
// 64 px name) is an error naming it, not demonstrations of the wrong size.
TEST(BenchCli, DemoCacheOfAnotherImageSizeIsRefused) {
  const fs::path dir = tempDir("cache");
  const std::string common = "run --config ci --tasks " + std::string(kTask) +
                             " --encoder state --set seeds=1 --set eval_episodes=1 --set train_steps=1 --cache '" +
                             (dir / "cache").string() + "'";
  const ProcessRun first = bench(common + " --out '" + (dir / "r48").string() + "'");
  ASSERT_EQ(first.status, 0) << first.output;
  std::vector<fs::path> made;
  for (const auto& e : fs::directory_iterator(dir / "cache" / "demos")) made.push_back(e.path());
  ASSERT_EQ(made.size(), 1u);
  std::string name = made[0].filename().string();
  const size_t at = name.find("_48_");
  ASSERT_NE(at, std::string::npos) << name;
  name.replace(at, 4, "_64_");
  fs::copy_file(made[0], dir / "cache" / "demos" / name);
  EXPECT_FAILS_WITH(bench(common + " --set image_size=64 --set encoder_input_size=64 --out '" + (dir / "r64").string() + "'"),
                    "48 x 48 pixels");
  fs::remove_all(dir);
}

TEST(BenchCli, MissingRequiredOptionIsAnError) {
  ProcessRun run = bench("demos --episodes 1");
  EXPECT_NE(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("--task"), std::string::npos) << run.output;
}

TEST(BenchCli, UnwritableOutput) {
  if (!taskRegistered(kTask)) GTEST_SKIP() << kTask << " is not registered yet";
  fs::path dir = tempDir("unwritable");
  fs::path blocker = dir / "file";
  std::ofstream(blocker) << "x";
  EXPECT_FAILS_WITH(bench(std::string("demos --task ") + kTask + " --episodes 1 --size 32 --out '" +
                          (blocker / "d.hdf5").string() + "'"),
                    (blocker / "d.hdf5").string());
  EXPECT_FAILS_WITH(bench(std::string("render --task ") + kTask + " --size 32 --out '" + (blocker / "png").string() + "'"),
                    (blocker / "png").string());
  EXPECT_FAILS_WITH(bench(std::string("video --task ") + kTask + " --size 32 --out '" + (blocker / "v.mp4").string() + "'"),
                    "cannot create " + (blocker / "v.mp4.tmp.").string());
  fs::remove_all(dir);
}

TEST(BenchCli, DemosIdenticalForAnyThreadCount) {
  if (!taskRegistered(kTask)) GTEST_SKIP() << kTask << " is not registered yet";
  fs::path dir = tempDir("threads");
  const std::string one = (dir / "t1.hdf5").string(), two = (dir / "t2.hdf5").string();
  const std::string common = std::string("demos --task ") + kTask + " --episodes 3 --seed 11 --size 64";
  ProcessRun r1 = bench(common + " --threads 1 --out '" + one + "'");
  ASSERT_EQ(r1.status, 0) << r1.output;
  ProcessRun r2 = bench(common + " --threads 2 --out '" + two + "'");
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_NE(r1.output.find("of 3 expert episodes succeeded"), std::string::npos) << r1.output;

  DemoReader a(one), b(two);
  EXPECT_EQ(a.info().env, kTask);
  EXPECT_EQ(a.info().env, b.info().env);
  EXPECT_EQ(a.info().view, b.info().view);
  EXPECT_EQ(a.info().marker, b.info().marker);
  EXPECT_EQ(a.info().env_args, b.info().env_args);
  EXPECT_EQ(a.info().total, b.info().total);
  ASSERT_EQ(a.numEpisodes(), b.numEpisodes());
  ASSERT_GT(a.numEpisodes(), 0);
  EXPECT_EQ(a.cameras(), b.cameras());
  for (int k = 0; k < a.numEpisodes(); ++k) {
    EpisodeRecord x = a.episode(k), y = b.episode(k);
    EXPECT_EQ(x.seed, y.seed);
    EXPECT_GE(x.seed, 11u);
    EXPECT_LT(x.seed, 14u);
    ASSERT_EQ(x.images.size(), y.images.size());
    for (const auto& [camera, frames] : x.images) {
      ASSERT_EQ(frames.size(), y.images.at(camera).size());
      ASSERT_EQ(frames[0].rows, 64);
      ASSERT_EQ(frames[0].cols, 64);
      for (size_t t = 0; t < frames.size(); ++t)
        ASSERT_EQ(cv::norm(frames[t], y.images.at(camera)[t], cv::NORM_INF), 0) << camera << " frame " << t;
    }
    EXPECT_EQ(x.proprio, y.proprio);
    EXPECT_EQ(x.object_state, y.object_state);
    EXPECT_EQ(x.actions, y.actions);
    EXPECT_EQ(x.rewards, y.rewards);
    EXPECT_EQ(x.dones, y.dones);
    EXPECT_EQ(x.states, y.states);
    EXPECT_EQ(x.dones.back(), 1);
  }
  // The writer stores no modification times, so equal content means equal bytes.
  std::ifstream fa(one, std::ios::binary), fb(two, std::ios::binary);
  std::string ba((std::istreambuf_iterator<char>(fa)), {}), bb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_TRUE(ba == bb) << "the two files differ in bytes";
  fs::remove_all(dir);
}
