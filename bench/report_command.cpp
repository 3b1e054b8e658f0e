// `bench report`: IQM with stratified-bootstrap intervals per suite and All, Table 1, per-task rates,
// rliable's probability of improvement, optimality gap and performance profiles, a separation table, a
// verdict on motion against the best baseline, a check of the bounds per task, plots (gnuplot) and an
// index.html, from one or more run folders. The parts are in bench/report/: the grouped records and
// their statistics (report_data.h), the tables (report_tables.h), the plots (report_plots.h), the
// HTML page (report_index.h) and the quoting of text (report_text.h).

#include "bench/command.h"
#include "bench/report/report_data.h"
#include "bench/report/report_index.h"
#include "bench/report/report_plots.h"
#include "bench/report/report_tables.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace mb::bench {
namespace {
namespace fs = std::filesystem;

struct ReportArgs {
  std::vector<std::string> runs;
  std::string out;
  int bootstrap = 50000;
  uint64_t seed = 0;
  unsigned threads = 0;
};

// The summary on stdout: what was written, the tables in Markdown, the verdict and the warnings.
void printSummary(const ReportArgs& a, const ReportData& data, const ReportSections& s) {
  std::printf("bench report: %zu runs, %zu methods, %zu suites -> %s (index.html, table1, optimality_gap, improvement, "
              "separation, warnings .md/.csv, aggregates.csv, per_task.csv, profiles.csv, bounds.csv%s)\n",
              data.records.size(), data.methods.size(), data.suites, a.out.c_str(),
              s.plots.demo_images.empty() ? "" : ", plots");
  std::printf("\nTable 1 (IQM success %%, 95 %% interval)\n\n%s", s.table1.table.md.c_str());
  std::printf("\nOptimality gap (%%, lower is better)\n\n%s", s.gaps.table.md.c_str());
  const ComparisonSection& c = s.comparisons;
  if (!c.any_pairs) {
    std::printf("\nProbability of improvement: no pairs of methods of the same view and ablation.\n");
  } else {
    std::printf("\nProbability of improvement P(X > Y) [95 %% interval]\n\n%s", c.improvement_md.c_str());
    std::printf("\nSeparation (95 %% interval of P(X > Y) excludes 0.5)\n\n%s", c.separation_md.c_str());
  }
  std::printf("\nVerdict: motion against the best baseline\n");
  for (const auto& v : c.verdict) std::printf("  %s\n", v.c_str());
  const std::vector<std::string>& warnings = s.bounds.warnings;
  std::printf("\n==== WARNINGS (%zu) ====\n", warnings.size());
  if (warnings.empty()) std::printf("  none: every task's upper bound reached 90 %% and no random encoder came within 10 points of it\n");
  for (const auto& w : warnings) std::printf("  WARNING %s\n", w.c_str());
}

void run(const ReportArgs& a) {
  if (a.bootstrap < 0) throw std::invalid_argument("--bootstrap must be >= 0");
  const ReportData data = readReportData(a.runs);
  const fs::path out(a.out);
  fs::create_directories(out);
  const ReportStatistics stats = bootstrapStatistics(data, a.bootstrap, a.seed, a.threads);
  ReportSections s;
  writeAggregates(out, data, stats);
  s.table1 = writeTable1(out, data, stats, a.bootstrap);
  s.gaps = writeOptimalityGap(out, data, stats, a.bootstrap);
  writeProfiles(out, stats);
  s.comparisons = writeComparisons(out, data, a.bootstrap, a.seed, a.threads);
  s.bounds = writeBounds(out, data.records);
  s.per_task_html = writePerTask(out, data);
  s.plots = writePlots(out, data, stats);
  writeIndex(out, data, s);
  printSummary(a, data, s);
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Aggregate run folders: IQM, Table 1, rliable statistics, warnings, plots, index.html");
  cmd->add_option("runs", a->runs, "run folders written by bench run")->required();
  cmd->add_option("--out", a->out, "report folder")->required();
  cmd->add_option("--bootstrap", a->bootstrap, "bootstrap resamples (0: no interval)")->capture_default_str();
  cmd->add_option("--bootstrap-seed", a->seed, "seed of the bootstrap's mt19937_64")->capture_default_str();
  cmd->add_option("--threads", a->threads, "threads for the bootstrap cells (0: all hardware threads; same results for any count)")
      ->capture_default_str();
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
