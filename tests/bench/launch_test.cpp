// The sweep split into cells: the manifest, `bench run --cell K`, --launcher local and
// `bench status`, and the errors of bad launch options. The records a launcher's cells write equal
// those of the sweep run in one process, byte for byte.

#include "bench/launch/launch_options.h"
#include "bench/launch/launch_plan.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/manifest.h"
#include "bench/pipeline/run_config.h"
#include "tests/process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using mb::bench::LaunchOptions;
using Result = mb::testing::ProcessRun;

std::map<std::string, std::string> readRecords(const fs::path& run) {
  std::map<std::string, std::string> out;
  if (!fs::exists(run / "records")) return out;
  for (const auto& e : fs::recursive_directory_iterator(run / "records"))
    if (e.is_regular_file()) {
      std::ifstream f(e.path(), std::ios::binary);
      std::stringstream ss;
      ss << f.rdbuf();
      out[fs::relative(e.path(), run).string()] = ss.str();
    }
  return out;
}

class Launch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_launch_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Two cells (state and a random ResNet-18 at 32 px on drawer-close), two runs each.
  std::string args(const std::string& out, const std::string& extra = "") const {
    return "run --tasks metaworld/drawer-close --encoder state,resnet18:random --demos 2 --seeds 2 "
           "--set train_steps=300 --set eval_episodes=2 --set eval_envs=2 --set image_size=32 "
           "--set encoder_input_size=32 --set sim_threads=1 --set encoder_threads=1 --cache '" +
           (dir_ / "cache").string() + "' --out '" + (dir_ / out).string() + "' " + extra;
  }
  fs::path dir_;
};

TEST(LaunchOptions, BadOptionsAreRefusedNamingTheFlag) {
  LaunchOptions o;
  o.launcher = "pbs";
  EXPECT_THROW(o.check(false), std::invalid_argument);
  o.launcher = "local";
  o.jobs = 0;
  EXPECT_THROW(o.check(true), std::invalid_argument);
  o.jobs = 3;
  EXPECT_NO_THROW(o.check(true));
  o.launcher = "";
  EXPECT_THROW(o.check(true), std::invalid_argument) << "--jobs without --launcher local";
  o.slurm.partition = "gpu";
  EXPECT_THROW(o.check(false), std::invalid_argument) << "--partition without --launcher slurm";
  o.launcher = "slurm";
  EXPECT_NO_THROW(o.check(false));
  o.slurm.max_parallel = -1;
  EXPECT_THROW(o.check(false), std::invalid_argument);
}

TEST(LaunchOptions, ArgumentsLaunchTheSameWayAgain) {
  LaunchOptions o;
  o.launcher = "slurm";
  o.slurm.partition = "cpu";
  o.slurm.time = "1:00:00";
  o.slurm.cpus_per_task = 4;
  o.slurm.max_parallel = 8;
  o.slurm.sbatch_args = {"--account=lab"};
  EXPECT_EQ(o.arguments(), (std::vector<std::string>{"--launcher", "slurm", "--partition", "cpu", "--time", "1:00:00",
                                                      "--cpus-per-task", "4", "--max-parallel", "8",
                                                      "--sbatch-arg=--account=lab"}));
  EXPECT_EQ(LaunchOptions{}.arguments(), std::vector<std::string>{});
}

TEST(LaunchPlan, IndexListJoinsRanges) {
  EXPECT_EQ(mb::bench::indexList({0, 1, 2, 3, 5, 7, 8}), "0-3,5,7-8");
  EXPECT_EQ(mb::bench::indexList({4}), "4");
  EXPECT_EQ(mb::bench::indexList({}), "");
}

TEST_F(Launch, ManifestNumbersCellsTaskMajorAndRefusesAnotherSweep) {
  const mb::bench::RunConfig c = mb::bench::loadRunConfig(
      "", {{"tasks", "metaworld/drawer-close,metaworld/door-open"}, {"encoders", "[state, resnet18:random]"},
           {"demos", "[2]"}, {"seeds", "2"}});
  const mb::bench::Manifest m = mb::bench::makeManifest(c);
  ASSERT_EQ(m.cells.size(), 4u);
  EXPECT_EQ(m.cells[1].encoder, "resnet18:random");
  EXPECT_EQ(m.cells[1].task, "metaworld/drawer-close");
  EXPECT_EQ(m.cells[2].encoder, "state");
  EXPECT_EQ(m.cells[2].task, "metaworld/door-open");
  EXPECT_EQ(m.cells[3].records.size(), 2u);
  const std::string out = (dir_ / "m").string();
  mb::bench::writeManifest(out, m);
  const mb::bench::Manifest back = mb::bench::readManifest(out);
  EXPECT_EQ(back.settings, m.settings);
  EXPECT_EQ(back.cells, m.cells);
  mb::bench::RunConfig other = c;
  other.lr = 0.5;
  EXPECT_THROW(mb::bench::writeManifest(out, mb::bench::makeManifest(other)), std::runtime_error);
}

TEST_F(Launch, LocalLauncherWritesTheRecordsOfOneProcessAndStatusSaysDone) {
  const Result one = mb::testing::runBench(args("one"));
  ASSERT_EQ(one.status, 0) << one.output;
  const Result local = mb::testing::runBench(args("local", "--launcher local --jobs 2"));
  ASSERT_EQ(local.status, 0) << local.output;
  EXPECT_NE(local.output.find("2 of 2 cells run, 0 failed"), std::string::npos) << local.output;
  const auto expected = readRecords(dir_ / "one");
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(readRecords(dir_ / "local"), expected);
  for (const auto& e : fs::recursive_directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
  EXPECT_TRUE(fs::exists(dir_ / "local" / "cells.json"));
  EXPECT_TRUE(fs::exists(dir_ / "local" / "logs" / "cell-1.log"));

  const Result status = mb::testing::runBench("status '" + (dir_ / "local").string() + "'");
  ASSERT_EQ(status.status, 0) << status.output;
  EXPECT_NE(status.output.find("2 cells: 2 done, 0 running, 0 pending, 0 failed"), std::string::npos)
      << status.output;

  // Run again: nothing left to do.
  const Result again = mb::testing::runBench(args("local", "--launcher local --jobs 2"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 of 2 cells run"), std::string::npos) << again.output;
}

TEST_F(Launch, CellsRunByHandEqualTheSweepAndAFailedCellIsShown) {
  const Result one = mb::testing::runBench(args("one"));
  ASSERT_EQ(one.status, 0) << one.output;
  for (const char* k : {"1", "0"}) {
    const Result cell = mb::testing::runBench(args("cells", std::string("--cell ") + k));
    ASSERT_EQ(cell.status, 0) << cell.output;
  }
  EXPECT_EQ(readRecords(dir_ / "cells"), readRecords(dir_ / "one"));

  // A cell that fails leaves its note, and status names it.
  const Result manifest = mb::testing::runBench(args("cells", "--launcher local"));
  ASSERT_EQ(manifest.status, 0) << manifest.output;
  const fs::path record = dir_ / "cells" / "records" / "resnet18_random" / "metaworld_drawer-close" / "full_full_d2_s1.json";
  std::string text = readRecords(dir_ / "cells").at(fs::relative(record, dir_ / "cells").string());
  const auto at = text.find("\"settings\": \"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 13, 16, "0123456789abcdef");
  std::ofstream(record) << text;
  const Result failed = mb::testing::runBench(args("cells", "--cell 1"));
  EXPECT_NE(failed.status, 0);
  EXPECT_TRUE(fs::exists(dir_ / "cells" / "logs" / "cell-1.failed"));
  const Result status = mb::testing::runBench("status '" + (dir_ / "cells").string() + "'");
  ASSERT_EQ(status.status, 0) << status.output;
  EXPECT_NE(status.output.find("2 cells: 1 done, 0 running, 0 pending, 1 failed"), std::string::npos)
      << status.output;
  EXPECT_NE(status.output.find("was made with other settings"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find(" run --config "), std::string::npos) << "the command to run what is missing";
  EXPECT_NE(status.output.find("--launcher local --jobs 1"), std::string::npos) << status.output;
}

TEST_F(Launch, BadLaunchInputIsAnErrorNamingIt) {
  Result r = mb::testing::runBench(args("x", "--launcher pbs"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("unknown --launcher 'pbs'"), std::string::npos) << r.output;
  r = mb::testing::runBench(args("x", "--launcher local --jobs 0"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--jobs 0"), std::string::npos) << r.output;
  r = mb::testing::runBench(args("x", "--jobs 2"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--jobs is an option of --launcher local"), std::string::npos) << r.output;
  r = mb::testing::runBench(args("x", "--partition gpu"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("options of --launcher slurm"), std::string::npos) << r.output;
  r = mb::testing::runBench(args("x", "--launcher slurm"), "PATH=/nonexistent ");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("sbatch is not in PATH"), std::string::npos) << r.output;
  r = mb::testing::runBench(args("x", "--cell 2"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--cell 2: the sweep has 2 cells (0..1)"), std::string::npos) << r.output;
  r = mb::testing::runBench("status '" + (dir_ / "nothing").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("cells.json: cannot read"), std::string::npos) << r.output;
}

TEST_F(Launch, ACellRunByAnotherProcessIsRefusedAndShownRunning) {
  const Result local = mb::testing::runBench(args("run", "--launcher local --jobs 1 --set train_steps=1"));
  ASSERT_EQ(local.status, 0) << local.output;
  fs::remove_all(dir_ / "run" / "records" / "state");
  const mb::bench::FileLock held((dir_ / "run" / "locks" / "cell-0.lock").string(), false, "test");
  const Result cell = mb::testing::runBench(args("run", "--cell 0 --set train_steps=1"));
  EXPECT_NE(cell.status, 0);
  EXPECT_NE(cell.output.find("cell 0 of"), std::string::npos) << cell.output;
  EXPECT_NE(cell.output.find("is being run by another process"), std::string::npos) << cell.output;
  const Result status = mb::testing::runBench("status '" + (dir_ / "run").string() + "'");
  ASSERT_EQ(status.status, 0) << status.output;
  EXPECT_NE(status.output.find("2 cells: 1 done, 1 running, 0 pending, 0 failed"), std::string::npos)
      << status.output;
  // A whole sweep on the folder is refused while a cell holds it.
  const mb::bench::FileLock cell_share((dir_ / "run" / ".lock").string(), false, "test",
                                       mb::bench::FileLock::Mode::kShared);
  const Result whole = mb::testing::runBench(args("run", "--set train_steps=1"));
  EXPECT_NE(whole.status, 0);
  EXPECT_NE(whole.output.find("another bench run is writing"), std::string::npos) << whole.output;
}

}  // namespace
