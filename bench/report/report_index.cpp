#include "bench/report/report_index.h"

#include "bench/report/report_text.h"

#include <sstream>

namespace mb::bench {
namespace {

std::string image(const std::string& s) {
  return "<p><img src='" + html(s) + ".svg' alt='" + html(s) + "'><br><a href='" + html(s) + ".png'>" + html(s) +
         ".png</a></p>\n";
}

}  // namespace

void writeIndex(const std::filesystem::path& out, const ReportData& data, const ReportSections& s) {
  const std::vector<std::string>& warnings = s.bounds.warnings;
  const ComparisonSection& c = s.comparisons;
  std::ostringstream idx;
  idx << "<!doctype html>\n<html><head><meta charset='utf-8'><title>motionbench report</title>\n"
      << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
      << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}"
      << ".warnings{border:2px solid #c00;background:#fee;padding:0.5em 1em}.warnings h2{color:#c00}</style></head><body>\n"
      << "<h1>motionbench report</h1>\n<p>" << data.records.size() << " runs from";
  for (const auto& r : data.runs) idx << " <code>" << html(r) << "</code>";
  idx << ". Files: <a href='table1.md'>table1.md</a>, <a href='table1.csv'>table1.csv</a>, "
      << "<a href='aggregates.csv'>aggregates.csv</a>, <a href='per_task.csv'>per_task.csv</a>, "
      << "<a href='optimality_gap.md'>optimality_gap.md</a>, <a href='optimality_gap.csv'>optimality_gap.csv</a>, "
      << "<a href='improvement.md'>improvement.md</a>, <a href='improvement.csv'>improvement.csv</a>, "
      << "<a href='separation.md'>separation.md</a>, <a href='separation.csv'>separation.csv</a>, "
      << "<a href='profiles.csv'>profiles.csv</a>, <a href='warnings.md'>warnings.md</a>, "
      << "<a href='bounds.csv'>bounds.csv</a>.</p>\n"
      << "<div class='warnings' id='warnings'><h2>Warnings (" << warnings.size() << ")</h2>\n<p>" << html(s.bounds.note)
      << "</p>\n";
  if (warnings.empty())
    idx << "<p>None.</p>\n";
  else {
    idx << "<ul>\n";
    for (const auto& w : warnings) idx << "<li><b>WARNING</b> " << html(w) << "</li>\n";
    idx << "</ul>\n";
  }
  idx << "</div>\n<h2>Verdict: motion against the best baseline</h2>\n<ul>\n";
  for (const auto& v : c.verdict) idx << "<li>" << html(v) << "</li>\n";
  const std::string no_pairs = "<p>No pairs of methods of the same view and ablation.</p>\n";
  idx << "</ul>\n<h2>Table 1</h2>\n<p>" << html(s.table1.note) << "</p>\n" << s.table1.table.html
      << "<h2>Optimality gap</h2>\n<p>" << html(s.gaps.note) << "</p>\n" << s.gaps.table.html
      << "<h2>Probability of improvement</h2>\n<p>" << html(c.improvement_note) << "</p>\n"
      << (c.any_pairs ? c.improvement_html : no_pairs) << "<h2>Separation</h2>\n<p>" << html(c.separation_note)
      << "</p>\n" << (c.any_pairs ? c.separation_html : no_pairs)
      << "<h2>Performance profiles</h2>\n<p>Fraction of runs (over tasks x numbers of demonstrations x runs) whose success "
         "rate is above each threshold tau, with the pointwise 95 % stratified-bootstrap band; data in profiles.csv.</p>\n";
  const std::string plot_note = s.plots.note.empty() ? "" : "<p>" + html(s.plots.note) + "</p>\n";
  idx << plot_note;
  for (const auto& i : s.plots.profile_images) idx << image(i);
  idx << "<h2>Success vs demonstrations</h2>\n" << plot_note;
  for (const auto& i : s.plots.demo_images) idx << image(i);
  idx << "<h2>Per-task success rates</h2>\n" << s.per_task_html << "</body></html>\n";
  writeFileAtomic((out / "index.html").string(), idx.str());
}

}  // namespace mb::bench
