// bench run / report / regress end to end through the bench executable: resume after a kill
// redoes nothing finished and gives the same records as an uninterrupted run; same seeds give
// the same results (whatever the thread count stepping the envs); regress fires on a real drop and not on noise; report aggregates by hand.

#include "bench/analysis/stats.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/sweep.h"
#include "tests/process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using Result = mb::testing::ProcessRun;

Result bench(const std::string& args) { return mb::testing::runBench(args); }

std::map<std::string, std::string> readAll(const fs::path& run) {
  std::map<std::string, std::string> out;
  if (!fs::exists(run / "records")) return out;
  for (const auto& e : fs::recursive_directory_iterator(run / "records"))
    if (e.is_regular_file() && e.path().extension() == ".json") {
      std::ifstream f(e.path());
      std::stringstream ss;
      ss << f.rdbuf();
      out[fs::relative(e.path(), run).string()] = ss.str();
    }
  return out;
}

ino_t inode(const fs::path& p) {
  struct stat st {};
  ::stat(p.c_str(), &st);
  return st.st_ino;
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_sweep_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string args(const std::string& out, const std::string& extra = "", const std::string& axes = "--demos 2,3 --seeds 2") const {
    return "run --tasks metaworld/drawer-close --encoder state " + axes + " --set train_steps=800 "
           "--set eval_episodes=4 --set eval_envs=2 --set image_size=32 --cache '" + (dir_ / "cache").string() +
           "' --out '" + (dir_ / out).string() + "' " + extra;
  }
  void writeRecord(const fs::path& run, const std::string& enc, const std::string& task, int demos, int seed, int k,
                   int n) const {
    std::ostringstream j;
    j << "{\"encoder\": \"" << enc << "\", \"task\": \"" << task << "\", \"suite\": \"" << task.substr(0, task.find('/'))
      << "\", \"view\": \"full\", \"ablation\": \"full\", \"settings\": \"x\", \"demos\": " << demos
      << ", \"seed\": " << seed << ", \"episodes\": " << n << ", \"successes\": " << k
      << ", \"success_rate\": " << static_cast<double>(k) / n << "}";
    mb::bench::writeFileAtomic(mb::bench::recordPath(run.string(), enc, task, "full", "full", demos, seed), j.str());
  }
  fs::path dir_;
};

TEST_F(Sweep, ResumeAfterKillRedoesNothingAndMatchesAnUninterruptedRun) {
  // Demos first, so that the killed run spends its time in training.
  ASSERT_EQ(bench(args("warm", "--set train_steps=1", "--demos 3 --seeds 1")).status, 0);

  const fs::path run = dir_ / "run";
  const std::string cmd = "exec '" + std::string(MB_BENCH_EXE) + "' " + args("run") + " > '" + (dir_ / "log").string() + "' 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once the first record is there (and before the last).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (readAll(run).empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const auto before = readAll(run);
  ASSERT_GE(before.size(), 1u);
  ASSERT_LT(before.size(), 4u);
  std::map<std::string, ino_t> inodes;
  for (const auto& [p, c] : before) inodes[p] = inode(run / p);
  for (const auto& e : fs::recursive_directory_iterator(run))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "a record is either complete or absent: " << e.path();

  // So are those of the cached demonstration file the run reads, which it holds the lock of.
  fs::path demo;
  for (const auto& e : fs::directory_iterator(dir_ / "cache" / "demos"))
    if (e.path().extension() == ".hdf5" && e.path().string().find("_n3_") != std::string::npos) demo = e.path();
  ASSERT_FALSE(demo.empty());
  const fs::path demo_left = demo.string() + ".tmp.4194304.0";
  const std::vector<fs::path> demo_kept = {demo.string() + ".tmp", dir_ / "cache" / "demos" / "other.hdf5.tmp.4194304.0"};
  std::ofstream(demo_left) << "left by a killed writer";
  for (const fs::path& p : demo_kept) std::ofstream(p) << "not a temporary file of this demonstration file";
  const Result again = bench(args("run"));
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_FALSE(fs::exists(demo_left));
  for (const fs::path& p : demo_kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_NE(again.output.find(std::to_string(4 - before.size()) + " done now, " + std::to_string(before.size()) +
                              " already done"),
            std::string::npos)
      << again.output;
  const auto after = readAll(run);
  ASSERT_EQ(after.size(), 4u);
  for (const auto& [p, c] : before) {
    EXPECT_EQ(after.at(p), c) << p;
    EXPECT_EQ(inode(run / p), inodes[p]) << p << " was rewritten";
  }
  // An uninterrupted run with the same seeds writes the same records, byte for byte.
  const Result clean = bench(args("clean"));
  ASSERT_EQ(clean.status, 0) << clean.output;
  EXPECT_EQ(readAll(dir_ / "clean"), after);
  // Temporary files that killed writers left (a policy's, a record's, config.yaml's) are removed by
  // the next run that owns them; other files stay.
  const fs::path record = run / after.begin()->first;
  const std::vector<fs::path> left = {run / "policies" / "metaworld" / "x.pt.tmp.4194304.0",
                                      fs::path(record.string() + ".tmpAb12Cd"), run / "config.yaml.tmp.4194304.3.yaml"};
  const std::vector<fs::path> kept = {run / "notes.tmp", run / "x.tmp.1", fs::path(record.string() + ".tmp.a.1")};
  for (const fs::path& p : left) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "left by a killed writer";
  }
  for (const fs::path& p : kept) std::ofstream(p) << "not a temporary file of this run";
  // A third call has nothing to do.
  const Result third = bench(args("run"));
  EXPECT_NE(third.output.find("0 done now, 4 already done"), std::string::npos) << third.output;
  for (const fs::path& p : left) EXPECT_FALSE(fs::exists(p)) << p;
  for (const fs::path& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_EQ(readAll(run), after);
  // Other training settings in the same folder are refused, naming the record.
  const Result other = bench(args("run", "--set lr=0.5"));
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.output.find("other settings"), std::string::npos) << other.output;
}

TEST_F(Sweep, VisualPolicyIsDeterministic) {
  const std::string a = "run --tasks metaworld/drawer-close --encoder resnet18:random --demos 2 --seeds 1 "
                        "--set train_steps=100 --set eval_episodes=2 --set eval_envs=2 --set image_size=32 "
                        "--set encoder_input_size=32 --cache '" + (dir_ / "cache").string() + "' --out ";
  ASSERT_EQ(bench(a + "'" + (dir_ / "v1").string() + "'").status, 0);
  ASSERT_EQ(bench(a + "'" + (dir_ / "v2").string() + "' --temporal").status, 0);
  // Evaluation envs stepped by 1 thread instead of 2: the same record, byte for byte.
  ASSERT_EQ(bench(a + "'" + (dir_ / "v3").string() + "' --set sim_threads=1").status, 0);
  const auto v1 = readAll(dir_ / "v1"), v3 = readAll(dir_ / "v3");
  ASSERT_EQ(v1.size(), 1u);
  EXPECT_EQ(v1, v3);
  EXPECT_NE(readAll(dir_ / "v2").begin()->first, v1.begin()->first) << "+Temp is its own ablation";
}

TEST_F(Sweep, OtherEncoderBatchAndThreadsAgreeWithinBinomialNoise) {
  // Features may differ in their last bits with another batch size or thread count (separate
  // caches, so the demonstrations' features are recomputed too); success rates must then agree
  // within the regression check's binomial bound, both ways.
  const std::string a = "run --tasks metaworld/drawer-close --encoder resnet18:random --demos 3 --seeds 1 "
                        "--set train_steps=300 --set eval_episodes=12 --set eval_envs=4 --set image_size=32 "
                        "--set encoder_input_size=32 ";
  ASSERT_EQ(bench(a + "--cache '" + (dir_ / "c1").string() + "' --out '" + (dir_ / "b1").string() + "'").status, 0);
  ASSERT_EQ(bench(a + "--set encoder_batch=3 --set encoder_threads=1 --cache '" + (dir_ / "c2").string() + "' --out '" +
                  (dir_ / "b2").string() + "'")
                .status,
            0);
  const auto r1 = readAll(dir_ / "b1"), r2 = readAll(dir_ / "b2");
  ASSERT_EQ(r1.size(), 1u);
  ASSERT_EQ(r2.size(), 1u);
  const nlohmann::json j1 = nlohmann::json::parse(r1.begin()->second), j2 = nlohmann::json::parse(r2.begin()->second);
  const int k1 = j1["successes"], k2 = j2["successes"], n = j1["episodes"];
  ASSERT_EQ(n, 12);
  std::printf("successes %d and %d of %d\n", k1, k2, n);
  const double diff = std::abs(k1 - k2) / static_cast<double>(n);
  EXPECT_LE(diff, mb::bench::binomialDropBound(k1, n, k2, n, 2.0)) << k1 << " vs " << k2 << " of " << n;
}

TEST_F(Sweep, EvalEveryKeepsTheBestEvaluation) {
  ASSERT_EQ(bench(args("best", "--set eval_every=200", "--demos 2 --seeds 1")).status, 0);
  const auto records = readAll(dir_ / "best");
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json j = nlohmann::json::parse(records.begin()->second);
  EXPECT_EQ(j["selection"], "best-over-training");
  const auto& over = j["successes_over_training"];
  ASSERT_EQ(over.size(), 4u);  // after 200, 400, 600 and 800 of the 800 steps
  int best = -1;
  int64_t best_step = 0;
  for (size_t i = 0; i < over.size(); ++i) {
    EXPECT_EQ(over[i][0].get<int64_t>(), 200 * static_cast<int64_t>(i + 1));
    if (over[i][1].get<int>() > best || (i + 1 == over.size() && over[i][1].get<int>() == best)) {
      best = over[i][1].get<int>();
      best_step = over[i][0].get<int64_t>();
    }
  }
  EXPECT_EQ(j["successes"].get<int>(), best);
  EXPECT_EQ(j["selected_step"].get<int64_t>(), best_step);
  // The final evaluation equals a run without eval_every: evaluating does not change training.
  ASSERT_EQ(bench(args("final", "", "--demos 2 --seeds 1")).status, 0);
  const nlohmann::json f = nlohmann::json::parse(readAll(dir_ / "final").begin()->second);
  EXPECT_EQ(f["selection"], "final");
  EXPECT_EQ(f["successes"].get<int>(), over[3][1].get<int>());
  EXPECT_DOUBLE_EQ(f["train_loss_final"].get<double>(), j["train_loss_final"].get<double>());
}

// One sweep per run folder: while another process holds RUN_DIR/.lock, bench run refuses to start
// and writes nothing there.
TEST_F(Sweep, SecondRunOnALockedFolderIsRefused) {
  fs::create_directories(dir_ / "a");
  {
    const mb::bench::FileLock held((dir_ / "a" / ".lock").string(), false, "test");
    const Result r = bench(args("a"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("another bench run is writing"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "a" / "config.yaml"));
    EXPECT_FALSE(fs::exists(dir_ / "a" / "records"));
  }
  EXPECT_NO_THROW(mb::bench::FileLock((dir_ / "a" / ".lock").string(), false, "test")) << "released";
}

TEST_F(Sweep, BadConfigIsRejectedNamingTheKey) {
  const fs::path cfg = dir_ / "bad.yaml";
  std::ofstream(cfg) << "seeds: 2\neval_episode: 3\n";
  Result r = bench("run --config '" + cfg.string() + "' --out '" + (dir_ / "x").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown key 'eval_episode'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(cfg.string()), std::string::npos) << r.output;
  r = bench("run --config ci --set lr=-1 --out '" + (dir_ / "x").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("key 'lr'"), std::string::npos) << r.output;
  r = bench("run --config act --out '" + (dir_ / "x").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no encoders"), std::string::npos) << r.output;
}

TEST_F(Sweep, RegressFiresOnADropNotOnNoise) {
  const fs::path base = dir_ / "base", noisy = dir_ / "noisy", worse = dir_ / "worse";
  for (int s = 0; s < 2; ++s) {
    writeRecord(base, "state", "metaworld/drawer-close", 5, s, 18, 20);
    writeRecord(noisy, "state", "metaworld/drawer-close", 5, s, s == 0 ? 16 : 19, 20);
    writeRecord(worse, "state", "metaworld/drawer-close", 5, s, s == 0 ? 8 : 18, 20);
  }
  const std::string file = (dir_ / "baseline.json").string();
  ASSERT_EQ(bench("regress '" + base.string() + "' --write-baseline '" + file + "'").status, 0);
  // An existing baseline is replaced only with --force.
  const Result again = bench("regress '" + worse.string() + "' --write-baseline '" + file + "'");
  EXPECT_EQ(again.status, 1) << again.output;
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
  ASSERT_EQ(bench("regress '" + base.string() + "' --write-baseline '" + file + "' --force").status, 0);
  const Result same = bench("regress --baseline '" + file + "' '" + base.string() + "'");
  EXPECT_EQ(same.status, 0) << same.output;
  const Result noise = bench("regress --baseline '" + file + "' '" + noisy.string() + "'");
  EXPECT_EQ(noise.status, 0) << noise.output;
  const Result drop = bench("regress --baseline '" + file + "' '" + worse.string() + "'");
  EXPECT_EQ(drop.status, 1) << drop.output;
  EXPECT_NE(drop.output.find("| state metaworld/drawer-close full full d5 s0 | 18/20 | 8/20 | 50.0 % |"), std::string::npos)
      << drop.output;
  EXPECT_NE(drop.output.find("DROP"), std::string::npos);
  // A baseline run missing from the run folder fails too.
  fs::remove(mb::bench::recordPath(noisy.string(), "state", "metaworld/drawer-close", "full", "full", 5, 1));
  EXPECT_EQ(bench("regress --baseline '" + file + "' '" + noisy.string() + "'").status, 1);
}

TEST_F(Sweep, ReportAggregatesByHand) {
  const fs::path run = dir_ / "r";
  // metaworld: two tasks x two seeds {0.2, 0.4} and {0.6, 1.0}; IQM of {0.2, 0.4, 0.6, 1.0} = 0.5.
  writeRecord(run, "enc", "metaworld/a", 5, 0, 2, 10);
  writeRecord(run, "enc", "metaworld/a", 5, 1, 4, 10);
  writeRecord(run, "enc", "metaworld/b", 5, 0, 6, 10);
  writeRecord(run, "enc", "metaworld/b", 5, 1, 10, 10);
  writeRecord(run, "enc", "kitchen/c", 5, 0, 3, 10);
  const fs::path out = dir_ / "report";
  const Result r = bench("report '" + run.string() + "' --bootstrap 200 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream f(out / "aggregates.csv");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("enc,full,full,5,metaworld,0.5,"), std::string::npos) << ss.str();
  // All: {0.2, 0.3, 0.4, 0.6, 1.0}: one cut at each end -> (0.3 + 0.4 + 0.6) / 3.
  EXPECT_NE(ss.str().find("enc,full,full,5,All,0.433333,"), std::string::npos) << ss.str();
  for (const char* file : {"index.html", "table1.md", "table1.csv", "per_task.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  if (std::system("gnuplot -e 'set terminal' > /dev/null 2>&1") == 0) {
    EXPECT_GT(fs::file_size(out / "success_vs_demos_full.png"), 1000u);
    EXPECT_GT(fs::file_size(out / "success_vs_demos_full.svg"), 1000u);
  }
  // A damaged record is an error naming it.
  std::ofstream(run / "records" / "enc" / "kitchen_c" / "full_full_d5_s1.json") << "{\"encoder\": ";
  const Result bad = bench("report '" + run.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("full_full_d5_s1.json"), std::string::npos) << bad.output;
}

}  // namespace
