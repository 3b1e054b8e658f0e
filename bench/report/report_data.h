#pragma once
// The numbers `bench report` writes, before any file: the records of the run folders grouped into
// methods, suites and strata, and the stratified-bootstrap statistics of each group.

#include "bench/analysis/report_analysis.h"
#include "bench/analysis/stats.h"
#include "bench/pipeline/run_record.h"

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace mb::bench {

/// The records of one report, grouped.
struct ReportData {
  std::vector<RunRecord> records;
  std::vector<std::string> runs;     ///< the run folders, as given
  std::vector<Method> methods;       ///< sorted
  std::vector<std::string> groups;   ///< the suites, sorted, then "All"
  std::vector<std::string> views;    ///< sorted
  size_t suites = 0;                 ///< suites among the groups
  /// Per (method, demos, group): success rates by task.
  std::map<std::tuple<Method, int, std::string>, Strata> by_demos;
  /// Per (method, group): success rates by "task#demos", for Table 1 and the rliable statistics.
  MethodStrata by_method;
  /// Per (method, task, demos): the runs' success rates.
  std::map<std::tuple<Method, std::string, int>, std::vector<double>> per_task;
};

/// The records of every run folder of `runs`, grouped. A run (encoder, task, view, ablation, demos,
/// seed) found twice is an error naming the second record, since it would count twice.
ReportData readReportData(const std::vector<std::string>& runs);

/// The bootstrap statistics of every group, each from `seed` with `reps` resamples.
struct ReportStatistics {
  std::map<std::tuple<Method, int, std::string>, Interval> iqm_by_demos;  ///< keys of by_demos
  std::map<std::pair<Method, std::string>, Interval> iqm, gap;            ///< keys of by_method: Table 1, optimality gap
  std::vector<double> taus;                                               ///< the performance profiles' thresholds
  std::map<std::pair<Method, std::string>, std::vector<Interval>> profiles;  ///< per key of by_method, one per tau
};

/// Computes every statistic of `data` on `threads` threads (0: all hardware threads); the results do
/// not depend on the count, since every cell is independent and starts from `seed`.
ReportStatistics bootstrapStatistics(const ReportData& data, int reps, uint64_t seed, unsigned threads);

}  // namespace mb::bench
