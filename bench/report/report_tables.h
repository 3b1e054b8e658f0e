#pragma once
// The tables of `bench report`, each written to its files in the report folder (Markdown, CSV) and
// returned with its note for index.html and the summary on stdout.

#include "bench/report/report_data.h"

#include <filesystem>
#include <string>
#include <vector>

namespace mb::bench {

/// One table with a row per method and a column per group, in Markdown, CSV and HTML.
struct MethodTable {
  std::string md, csv, html;
};

/// A table over methods and its explanatory note.
struct TableSection {
  std::string note;
  MethodTable table;
};

/// aggregates.csv: the IQM and its interval per method, number of demonstrations and group.
void writeAggregates(const std::filesystem::path& out, const ReportData& data, const ReportStatistics& stats);

/// table1.md and table1.csv: the IQM per method and group over tasks x demos x runs.
TableSection writeTable1(const std::filesystem::path& out, const ReportData& data, const ReportStatistics& stats,
                         int reps);

/// optimality_gap.md and optimality_gap.csv, strata as in Table 1.
TableSection writeOptimalityGap(const std::filesystem::path& out, const ReportData& data,
                                const ReportStatistics& stats, int reps);

/// profiles.csv: the performance profile of each method and group at every threshold.
void writeProfiles(const std::filesystem::path& out, const ReportStatistics& stats);

/// The probability of improvement and separation of each pair of comparable methods, and the verdict.
struct ComparisonSection {
  bool any_pairs = false;  ///< whether any two methods share a view and ablation
  std::string improvement_note, separation_note;
  std::string improvement_md, improvement_html, separation_md, separation_html;  ///< the tables
  std::vector<std::string> verdict;  ///< one line per (view, ablation) group
};

/// improvement.md/.csv and separation.md/.csv (with the verdict), from `reps` bootstrap replicates
/// from `seed` on `threads` threads.
ComparisonSection writeComparisons(const std::filesystem::path& out, const ReportData& data, int reps, uint64_t seed,
                                   unsigned threads);

/// The check of the bounds per task: its note and one warning per flagged task.
struct BoundsSection {
  std::string note;
  std::vector<std::string> warnings;
};

/// bounds.csv and warnings.md.
BoundsSection writeBounds(const std::filesystem::path& out, const std::vector<RunRecord>& records);

/// per_task.csv; returns the same rates as an HTML table (in percent).
std::string writePerTask(const std::filesystem::path& out, const ReportData& data);

}  // namespace mb::bench
