// bench report's rliable statistics, separation table, verdict and bound warnings: the roles of encoder
// specs and the separation rule directly, then the bench executable on folders of hand-written records.

#include "bench/analysis/report_analysis.h"
#include "bench/pipeline/run_record.h"
#include "tests/process.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mb::bench;

namespace {

TEST(ReportAnalysis, EncoderRoles) {
  EXPECT_EQ(encoderRole("state"), EncoderRole::upper_bound);
  EXPECT_EQ(encoderRole("resnet18:random"), EncoderRole::lower_bound);
  EXPECT_EQ(encoderRole("resnet18:random@64"), EncoderRole::lower_bound);
  EXPECT_EQ(encoderRole("resnet50:random:3"), EncoderRole::lower_bound);
  EXPECT_EQ(encoderRole("motion=out/encoders/motion.pt"), EncoderRole::motion);
  EXPECT_EQ(encoderRole("motion:x"), EncoderRole::motion);
  for (const char* b : {"mocov2=a.pt", "vicreg=a.pt", "vip=a.pt", "r3m=a.pt", "imagenet=a.pt"})
    EXPECT_EQ(encoderRole(b), EncoderRole::baseline) << b;
  EXPECT_EQ(encoderRole("action=a.pt"), EncoderRole::other);
  EXPECT_EQ(encoderRole("resnet18:randomized"), EncoderRole::other);
  EXPECT_EQ(specName("vip=/x/vip.pt"), "vip");
  EXPECT_EQ(specName("resnet18:random"), "resnet18:random");
}

TEST(ReportAnalysis, SeparationRule) {
  EXPECT_EQ(separation({0.7, 0.51, 0.8}, 1000, 3), Separation::x_better);
  EXPECT_EQ(separation({0.3, 0.2, 0.49}, 1000, 3), Separation::y_better);
  EXPECT_EQ(separation({0.6, 0.5, 0.7}, 1000, 3), Separation::not_separated);  // 0.5 is inside
  EXPECT_EQ(separation({0.6, 0.45, 0.7}, 1000, 3), Separation::not_separated);
  EXPECT_EQ(separation({1, 1, 1}, 0, 3), Separation::not_judged);  // no bootstrap, no interval
  EXPECT_EQ(separation({1, 1, 1}, 1000, 0), Separation::not_judged);
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_report_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // One record per entry of `successes` (seeds 0, 1, ...), each of 10 episodes.
  void runs(const fs::path& run, const std::string& enc, const std::string& task, int demos,
            const std::vector<int>& successes) const {
    for (size_t s = 0; s < successes.size(); ++s) {
      nlohmann::json j{{"encoder", enc},         {"task", task},
                       {"suite", task.substr(0, task.find('/'))},
                       {"view", "full"},         {"ablation", "full"},
                       {"settings", "x"},        {"demos", demos},
                       {"seed", static_cast<int>(s)}, {"episodes", 10},
                       {"successes", successes[s]}, {"success_rate", successes[s] / 10.0}};
      writeFileAtomic(recordPath(run.string(), enc, task, "full", "full", demos, static_cast<int>(s)), j.dump());
    }
  }
  static std::string read(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  static bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }
  // The line of `text` that contains `what` (empty when none).
  static std::string lineWith(const std::string& text, const std::string& what) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (has(line, what)) return line;
    return "";
  }
  fs::path dir_;
};

TEST_F(Report, SeparationVerdictWarningsProfilesAndGap) {
  const fs::path run = dir_ / "r";
  const std::string odd = "vicreg=/x/it's<b>.pt";  // record text that must be escaped in HTML and gnuplot
  for (const std::string task : {"metaworld/a", "metaworld/b", "kitchen/c", "kitchen/e", "robosuite/d"}) {
    runs(run, "motion=m.pt", task, 5, {8, 9, 8, 9});
    runs(run, "vip=v.pt", task, 5, {3, 4, 3, 4});
    runs(run, "mocov2=c.pt", task, 5, {4, 3, 4, 3});
    runs(run, odd, task, 5, {3, 4, 3, 4});
  }
  runs(run, "motion=m.pt", "kitchen/c", 25, {8, 9, 8, 9});
  runs(run, "vip=v.pt", "kitchen/c", 25, {3, 4, 3, 4});
  runs(run, "mocov2=c.pt", "kitchen/c", 25, {4, 3, 4, 3});
  runs(run, odd, "kitchen/c", 25, {3, 4, 3, 4});
  // Upper bound: fine on a and e, 70 % on b, 50 % at 5 demos but 90 % (not below) at 25 on c, not run on d.
  runs(run, "state", "metaworld/a", 5, {10, 10, 10, 10});
  runs(run, "state", "metaworld/b", 5, {7, 7, 7, 7});
  runs(run, "state", "kitchen/c", 5, {5, 5, 5, 5});
  runs(run, "state", "kitchen/c", 25, {9, 9, 9, 9});
  runs(run, "state", "kitchen/e", 5, {10, 10, 10, 10});
  // Lower bound: exactly 10 points below state on a (within), 20 below on e and on c at 25 demos (30
  // above state's 5-demo rate there, which is not the one compared).
  runs(run, "resnet18:random", "metaworld/a", 5, {9, 9, 9, 9});
  runs(run, "resnet18:random", "metaworld/b", 5, {1, 1, 1, 1});
  runs(run, "resnet18:random", "kitchen/c", 5, {8, 8, 8, 8});
  runs(run, "resnet18:random", "kitchen/c", 25, {7, 7, 7, 7});
  runs(run, "resnet18:random", "kitchen/e", 5, {8, 8, 8, 8});
  runs(run, "resnet18:random", "robosuite/d", 5, {3, 3, 3, 3});

  const fs::path out = dir_ / "report";
  const mb::testing::ProcessRun r = mb::testing::runBench("report '" + run.string() + "' --bootstrap 2000 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string& o = r.output;

  // Separation: motion is above vip on every stratum; vip and mocov2 have the same runs per stratum.
  const std::string sep = read(out / "separation.md");
  const std::string mv = lineWith(sep, "| motion=m.pt | vip=v.pt |");
  EXPECT_EQ(mv, "| motion=m.pt | vip=v.pt | full | full | motion=m.pt better | motion=m.pt better | motion=m.pt better | "
                "motion=m.pt better |") << sep;
  EXPECT_EQ(lineWith(sep, "| mocov2=c.pt | vip=v.pt |"),
            "| mocov2=c.pt | vip=v.pt | full | full | not separated | not separated | not separated | not separated |")
      << sep;
  const std::string sepcsv = read(out / "separation.csv");
  EXPECT_TRUE(has(sepcsv, "motion=m.pt,vip=v.pt,full,full,All,x_better,motion=m.pt\n")) << sepcsv;
  EXPECT_TRUE(has(sepcsv, "mocov2=c.pt,vip=v.pt,full,full,All,not_separated,\n")) << sepcsv;
  const std::string pi = read(out / "improvement.csv");
  EXPECT_TRUE(has(pi, "motion=m.pt,vip=v.pt,full,full,All,1,1,1,6,6,6\n")) << pi;
  EXPECT_TRUE(has(pi, "mocov2=c.pt,vip=v.pt,full,full,All,0.5,")) << pi;
  // state ran 5 strata (not d, plus c at 25) and motion 6: they share 5, on which P(motion > state) is
  // 0 (a), 1 (b, state 0.7), 1 (c at 5 demos, state 0.5), 1/4 (c at 25: 0.8 < 0.9, 0.9 = 0.9), 0 (e).
  const std::string ms = lineWith(pi, "motion=m.pt,state,full,full,All,");
  EXPECT_EQ(ms.find("motion=m.pt,state,full,full,All,0.45,"), 0u) << pi;
  EXPECT_EQ(ms.substr(ms.size() - 6), ",5,6,5") << pi;
  EXPECT_TRUE(has(o, "| motion=m.pt | vip=v.pt | full | full | 1.00 [1.00, 1.00] |")) << o;

  // Verdict: vip, mocov2 and vicreg tie on IQM (35 %): the first in table order, mocov2, is the best.
  EXPECT_TRUE(has(o, "(view full, ablation full) motion=m.pt vs best baseline mocov2=c.pt (IQM over All 85.0 % vs 35.0 %): "
                     "P(motion > mocov2) = 1.00 [1.00, 1.00]: the sweep separates them, motion is better."))
      << o;

  // Warnings, in stdout and in index.html: a (random within 10 points), b (state below 90 %), d (no state).
  const size_t at = o.find("==== WARNINGS (");
  ASSERT_NE(at, std::string::npos) << o;
  const std::string warn = o.substr(at);
  EXPECT_EQ(warn.find("==== WARNINGS (3) ====\n"), 0u) << warn;
  EXPECT_TRUE(has(lineWith(warn, "WARNING metaworld/a "), "the random encoder resnet18:random reaches 90.0 % at 5 demos, "
                                                         "within 10 points of state's 100.0 %: there the suite cannot rank encoders."))
      << warn;
  EXPECT_TRUE(has(lineWith(warn, "WARNING metaworld/b "), "the upper bound state reaches 70.0 % mean success at 5 demos, "
                                                         "below 90 %: there the suite cannot rank encoders."))
      << warn;
  EXPECT_TRUE(has(lineWith(warn, "WARNING robosuite/d "), "the upper bound (state) was not run on this task")) << warn;
  EXPECT_FALSE(has(warn, "kitchen/c")) << warn;
  EXPECT_FALSE(has(warn, "kitchen/e")) << warn;
  EXPECT_FALSE(has(lineWith(warn, "WARNING metaworld/b "), "random")) << warn;  // 1/10 is far below state's 7/10
  const std::string index = read(out / "index.html");
  EXPECT_TRUE(has(index, "<div class='warnings' id='warnings'><h2>Warnings (3)</h2>")) << index;
  EXPECT_TRUE(has(index, "<li><b>WARNING</b> metaworld/b (view full, ablation full): the upper bound state reaches 70.0 %"))
      << index;
  const std::string bounds = read(out / "bounds.csv");
  EXPECT_TRUE(has(bounds, "kitchen/c,full,full,25,0.9,resnet18:random,25,0.7,0.9,\n")) << bounds;

  // Performance profile: motion's runs are 0.8 and 0.9 in equal numbers; optimality gap 1 - 0.85.
  const std::string prof = read(out / "profiles.csv");
  EXPECT_TRUE(has(prof, "motion=m.pt,full,full,All,0.85,0.5,")) << prof.substr(0, 2000);
  EXPECT_TRUE(has(prof, "motion=m.pt,full,full,All,0.79,1,1,1\n"));
  EXPECT_TRUE(has(prof, "motion=m.pt,full,full,All,0.9,0,0,0\n"));
  EXPECT_TRUE(has(prof, "state,full,full,All,0,1,1,1\n"));
  const std::string gap = read(out / "optimality_gap.csv");
  EXPECT_EQ(gap.substr(0, gap.find('\n')),
            "encoder,view,ablation,kitchen_gap,kitchen_low,kitchen_high,metaworld_gap,metaworld_low,metaworld_high,"
            "robosuite_gap,robosuite_low,robosuite_high,All_gap,All_low,All_high");
  std::vector<std::string> f;
  std::stringstream row(lineWith(gap, "motion=m.pt,"));
  for (std::string x; std::getline(row, x, ',');) f.push_back(x);
  ASSERT_EQ(f.size(), 15u) << gap;
  EXPECT_EQ(f[12], "0.15") << gap;  // All: mean of 1 - {0.8, 0.9, ...}
  EXPECT_LT(std::stod(f[13]), 0.15);
  EXPECT_GT(std::stod(f[14]), 0.15);
  EXPECT_EQ(f[9], "0.15");  // robosuite: one stratum of 4 runs
  EXPECT_TRUE(has(o, "Optimality gap")) << o;

  // Record text is escaped in HTML, and the plots were made with it in their legends.
  EXPECT_TRUE(has(index, "vicreg=/x/it&#39;s&lt;b&gt;.pt")) << index;
  EXPECT_FALSE(has(index, "<b>.pt"));
  if (std::system("gnuplot -e 'set terminal' > /dev/null 2>&1") == 0) {
    EXPECT_GT(fs::file_size(out / "performance_profile_full.png"), 1000u);
    EXPECT_GT(fs::file_size(out / "performance_profile_full.svg"), 1000u);
    EXPECT_TRUE(has(read(out / "plot_data" / "performance_profile_full.gp"), "title 'vicreg=it''s<b>.pt'"));
    EXPECT_TRUE(has(index, "<img src='performance_profile_full.svg'"));
  }

  // The same records and seed give the same numbers, on one thread as on all.
  const mb::testing::ProcessRun again = mb::testing::runBench("report '" + run.string() + "' --bootstrap 2000 --threads 1 --out '" +
                                                            (dir_ / "again").string() + "'");
  ASSERT_EQ(again.status, 0) << again.output;
  for (const char* f : {"improvement.csv", "separation.csv", "optimality_gap.csv", "profiles.csv", "table1.csv",
                        "aggregates.csv", "bounds.csv"})
    EXPECT_EQ(read(out / f), read(dir_ / "again" / f)) << f;
}

// Text from records and flags never reaches gnuplot, a shell or HTML unquoted: an encoder named to
// break out of a gnuplot string and an --out with a quote in it make plots, not commands.
TEST_F(Report, HostileNamesAreQuotedEverywhere) {
  const fs::path pwned = dir_ / "PWNED";
  const std::string hostile = "x' . system('touch " + pwned.string() + "') . '<script>alert(1)</script>";
  const fs::path run = dir_ / "hostile";
  for (const std::string task : {"metaworld/a", "kitchen/c"}) {
    runs(run, hostile, task, 5, {5, 6});
    runs(run, "state", task, 5, {10, 9});
  }
  auto shellQuoted = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
    return q + "'";
  };
  const fs::path out = dir_ / "out'q";
  const mb::testing::ProcessRun r =
      mb::testing::runBench("report " + shellQuoted(run.string()) + " --bootstrap 200 --out " + shellQuoted(out.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(pwned)) << "a record's encoder name ran a command";
  const std::string index = read(out / "index.html");
  EXPECT_FALSE(has(index, "<script>")) << "a record's text reached index.html unescaped";
  EXPECT_TRUE(has(index, "&lt;script&gt;"));
}

// gnuplot draws into temporary files of the report's own (common/temp_file.h), never into a fixed
// PATH.tmp: a link planted at the old name is not written through, and the script is the same each time.
TEST_F(Report, PlotsAreDrawnIntoTemporaryFilesOfTheirOwn) {
  if (std::system("gnuplot -e 'set terminal' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path run = dir_ / "r";
  for (const std::string task : {"metaworld/a", "kitchen/c"}) {
    runs(run, "motion=m.pt", task, 5, {5, 6});
    runs(run, "state", task, 5, {10, 9});
  }
  const fs::path out = dir_ / "out", victim = dir_ / "victim";
  std::ofstream(victim) << "not a plot";
  fs::create_directories(out);
  fs::create_symlink(victim, out / "performance_profile_full.png.tmp");
  fs::create_symlink(victim, out / "performance_profile_full.svg.tmp");
  const std::string cmd = "report '" + run.string() + "' --bootstrap 200 --out '" + out.string() + "'";
  const mb::testing::ProcessRun r = mb::testing::runBench(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read(victim), "not a plot") << "gnuplot wrote through a planted link";
  for (const char* plot : {"performance_profile_full.png", "performance_profile_full.svg", "success_vs_demos_full.png"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / plot))) << plot;
    EXPECT_GT(fs::file_size(out / plot), 1000u) << plot;
  }
  const std::string script = read(out / "plot_data" / "performance_profile_full.gp");
  const mb::testing::ProcessRun again = mb::testing::runBench(cmd);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(read(out / "plot_data" / "performance_profile_full.gp"), script);
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name.find(".tmp.") == std::string::npos) << "a temporary file stayed: " << e.path();
  }
}

TEST_F(Report, VerdictCannotSeparateAndSaysWhatIsMissing) {
  // motion and vip overlap: 5/6 against 6/5 successes of 10 on every task.
  const fs::path close = dir_ / "close";
  for (const std::string task : {"metaworld/a", "kitchen/c"}) {
    runs(close, "motion=m.pt", task, 5, {5, 6, 5, 6});
    runs(close, "vip=v.pt", task, 5, {6, 5, 6, 5});
    runs(close, "state", task, 5, {10, 10, 9, 10});
    runs(close, "resnet18:random", task, 5, {0, 1, 0, 0});
  }
  const mb::testing::ProcessRun r = mb::testing::runBench("report '" + close.string() + "' --bootstrap 2000 --out '" +
                                                        (dir_ / "out1").string() + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "motion=m.pt vs best baseline vip=v.pt (IQM over All 55.0 % vs 55.0 %): P(motion > vip) = 0.50 ["))
      << r.output;
  EXPECT_TRUE(has(lineWith(r.output, "vs best baseline"), "]: the sweep cannot separate them.")) << r.output;
  EXPECT_TRUE(has(r.output, "==== WARNINGS (0) ====")) << r.output;
  EXPECT_TRUE(has(read(dir_ / "out1" / "index.html"), "<h2>Warnings (0)</h2>"));
  EXPECT_TRUE(has(read(dir_ / "out1" / "separation.md"), "| motion=m.pt | vip=v.pt | full | full | not separated |"));

  // No motion method; no state either: every task says the upper bound was not run.
  const fs::path base = dir_ / "base";
  runs(base, "vip=v.pt", "metaworld/a", 5, {6, 5, 6, 5});
  runs(base, "r3m=r.pt", "metaworld/a", 5, {1, 2, 1, 2});
  const mb::testing::ProcessRun b = mb::testing::runBench("report '" + base.string() + "' --bootstrap 200 --out '" +
                                                        (dir_ / "out2").string() + "'");
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_TRUE(has(b.output, "(view full, ablation full) no motion method (encoder spec starting with \"motion\") among the "
                            "runs: the claim is not tested."))
      << b.output;
  EXPECT_TRUE(has(b.output, "==== WARNINGS (1) ====")) << b.output;
  EXPECT_TRUE(has(b.output, "WARNING metaworld/a (view full, ablation full): the upper bound (state) was not run")) << b.output;
  EXPECT_TRUE(has(read(dir_ / "out2" / "separation.csv"), "r3m=r.pt,vip=v.pt,full,full,All,y_better,vip=v.pt\n"));

  // No baseline.
  const fs::path nob = dir_ / "nobase";
  runs(nob, "motion=m.pt", "metaworld/a", 5, {6, 5});
  runs(nob, "state", "metaworld/a", 5, {10, 10});
  const mb::testing::ProcessRun n = mb::testing::runBench("report '" + nob.string() + "' --bootstrap 200 --out '" +
                                                        (dir_ / "out3").string() + "'");
  ASSERT_EQ(n.status, 0) << n.output;
  EXPECT_TRUE(has(n.output, "no baseline (encoder spec starting with mocov2, vicreg, vip, r3m or imagenet) among the runs"))
      << n.output;
}

}  // namespace
