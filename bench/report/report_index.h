#pragma once
// index.html of `bench report`: the warnings first, the verdict, every table with its note, the
// plots and the per-task rates, all record text escaped.

#include "bench/report/report_data.h"
#include "bench/report/report_plots.h"
#include "bench/report/report_tables.h"

#include <filesystem>
#include <string>

namespace mb::bench {

/// The sections of a report, as written to its other files.
struct ReportSections {
  TableSection table1, gaps;
  ComparisonSection comparisons;
  BoundsSection bounds;
  std::string per_task_html;
  PlotSection plots;
};

/// Writes out/index.html, linking the report's other files.
void writeIndex(const std::filesystem::path& out, const ReportData& data, const ReportSections& s);

}  // namespace mb::bench
