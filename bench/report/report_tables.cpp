#include "bench/report/report_tables.h"

#include "bench/report/report_text.h"

#include <functional>
#include <sstream>

namespace mb::bench {
namespace fs = std::filesystem;
namespace {

void write(const fs::path& p, const std::string& content) { writeFileAtomic(p.string(), content); }

using GroupIntervals = std::map<std::pair<Method, std::string>, Interval>;

// One table with a row per method and a column per group; "-" where `get` has no interval.
MethodTable methodTable(const std::vector<Method>& methods, const std::vector<std::string>& groups, const std::string& stat,
                        const GroupIntervals& intervals) {
  std::ostringstream m, c, h;
  m << "| method | view |";
  c << "encoder,view,ablation";
  h << "<table><tr><th>method</th><th>view</th>";
  std::string sep = "|---|---|";
  for (const auto& g : groups) {
    m << " " << md(g) << " |";
    sep += "---:|";
    c << "," << csv(g + "_" + stat) << "," << csv(g + "_low") << "," << csv(g + "_high");
    h << "<th>" << html(g) << "</th>";
  }
  m << "\n" << sep << "\n";
  c << "\n";
  h << "</tr>\n";
  for (const auto& meth : methods) {
    m << "| " << md(meth.label()) << " | " << md(meth.view) << " |";
    c << csv(meth.encoder) << "," << csv(meth.view) << "," << csv(meth.ablation);
    h << "<tr><td>" << html(meth.label()) << "</td><td>" << html(meth.view) << "</td>";
    for (const auto& g : groups) {
      const auto it = intervals.find({meth, g});
      if (it == intervals.end()) {
        m << " - |";
        c << ",,,";
        h << "<td>-</td>";
        continue;
      }
      const Interval& iv = it->second;
      m << " " << percentCell(iv) << " |";
      c << "," << numberText(iv.point) << "," << numberText(iv.low) << "," << numberText(iv.high);
      h << "<td>" << percentCell(iv) << "</td>";
    }
    m << "\n";
    c << "\n";
    h << "</tr>\n";
  }
  h << "</table>\n";
  return {m.str(), c.str(), h.str()};
}

std::string separationText(const PairComparison& c) {
  switch (c.sep) {
    case Separation::x_better: return c.x.label() + " better";
    case Separation::y_better: return c.y.label() + " better";
    case Separation::not_separated: return "not separated";
    case Separation::not_judged: return c.shared ? "not judged (no bootstrap)" : "no shared strata";
  }
  return "";
}

std::string separationCode(const PairComparison& c) {
  switch (c.sep) {
    case Separation::x_better: return "x_better";
    case Separation::y_better: return "y_better";
    case Separation::not_separated: return "not_separated";
    case Separation::not_judged: return c.shared ? "not_judged" : "no_shared_strata";
  }
  return "";
}

// The improvement and separation tables (Markdown, HTML, CSV) of `pairs`, one row per pair of
// methods in the order of their "All" comparisons, one column per group.
struct ComparisonTables {
  bool any_pairs = false;
  std::string pi_md, pi_html, pi_csv, sep_md, sep_html, sep_csv;
};

ComparisonTables comparisonTables(const std::vector<PairComparison>& pairs, const std::vector<std::string>& groups) {
  std::map<std::tuple<Method, Method, std::string>, const PairComparison*> pair_at;
  std::vector<std::pair<Method, Method>> pair_order;
  for (const auto& c : pairs) {
    if (!pair_at.count({c.x, c.y, "All"}) && c.suite == "All") pair_order.push_back({c.x, c.y});
    pair_at[{c.x, c.y, c.suite}] = &c;
  }
  std::ostringstream pimd, pihtml, picsv, sepmd, sephtml, sepcsv;
  picsv << "x_encoder,y_encoder,view,ablation,suite,p_x_better,low,high,shared_strata,x_strata,y_strata\n";
  sepcsv << "x_encoder,y_encoder,view,ablation,suite,separation,better\n";
  {
    std::string head = "| X | Y | view | ablation |", sep = "|---|---|---|---|", hhead;
    for (const auto& g : groups) {
      head += " " + md(g) + " |";
      sep += "---|";
      hhead += "<th>" + html(g) + "</th>";
    }
    pimd << head << "\n" << sep << "\n";
    sepmd << head << "\n" << sep << "\n";
    pihtml << "<table><tr><th>X</th><th>Y</th><th>view</th><th>ablation</th>" << hhead << "</tr>\n";
    sephtml << "<table><tr><th>X</th><th>Y</th><th>view</th><th>ablation</th>" << hhead << "</tr>\n";
  }
  for (const auto& [x, y] : pair_order) {
    const std::string row = "| " + md(x.label()) + " | " + md(y.label()) + " | " + md(x.view) + " | " + md(x.ablation) + " |";
    const std::string hrow = "<tr><td>" + html(x.label()) + "</td><td>" + html(y.label()) + "</td><td>" + html(x.view) +
                             "</td><td>" + html(x.ablation) + "</td>";
    pimd << row;
    sepmd << row;
    pihtml << hrow;
    sephtml << hrow;
    for (const auto& g : groups) {
      const auto it = pair_at.find({x, y, g});
      if (it == pair_at.end()) {
        pimd << " - |";
        sepmd << " - |";
        pihtml << "<td>-</td>";
        sephtml << "<td>-</td>";
        continue;
      }
      const PairComparison& c = *it->second;
      std::string pc = c.shared ? probabilityCell(c.p) : "no shared strata";
      if (c.shared && (c.shared != c.x_strata || c.shared != c.y_strata))
        pc += " (" + std::to_string(c.shared) + " shared of " + std::to_string(c.x_strata) + "/" +
              std::to_string(c.y_strata) + " strata)";
      pimd << " " << md(pc) << " |";
      pihtml << "<td>" << html(pc) << "</td>";
      sepmd << " " << md(separationText(c)) << " |";
      sephtml << "<td>" << html(separationText(c)) << "</td>";
      picsv << csv(x.encoder) << "," << csv(y.encoder) << "," << csv(x.view) << "," << csv(x.ablation) << "," << csv(g)
            << "," << numberText(c.p.point) << "," << numberText(c.p.low) << "," << numberText(c.p.high) << ","
            << c.shared << "," << c.x_strata << "," << c.y_strata << "\n";
      const std::string better = c.sep == Separation::x_better ? x.encoder : c.sep == Separation::y_better ? y.encoder : "";
      sepcsv << csv(x.encoder) << "," << csv(y.encoder) << "," << csv(x.view) << "," << csv(x.ablation) << "," << csv(g)
             << "," << separationCode(c) << "," << csv(better) << "\n";
    }
    pimd << "\n";
    sepmd << "\n";
    pihtml << "</tr>\n";
    sephtml << "</tr>\n";
  }
  pihtml << "</table>\n";
  sephtml << "</table>\n";
  return {!pair_order.empty(), pimd.str(), pihtml.str(), picsv.str(), sepmd.str(), sephtml.str(), sepcsv.str()};
}

}  // namespace

void writeAggregates(const fs::path& out, const ReportData& data, const ReportStatistics& stats) {
  std::ostringstream aggcsv;
  aggcsv << "encoder,view,ablation,demos,suite,iqm,ci_low,ci_high,tasks,runs\n";
  for (const auto& [key, strata] : data.by_demos) {
    const Interval iv = stats.iqm_by_demos.at(key);
    size_t runs = 0;
    for (const auto& [t, v] : strata) runs += v.size();
    const auto& [m, d, g] = key;
    aggcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << d << "," << csv(g) << ","
           << numberText(iv.point) << "," << numberText(iv.low) << "," << numberText(iv.high) << "," << strata.size()
           << "," << runs << "\n";
  }
  write(out / "aggregates.csv", aggcsv.str());
}

TableSection writeTable1(const fs::path& out, const ReportData& data, const ReportStatistics& stats, int reps) {
  TableSection s;
  s.table = methodTable(data.methods, data.groups, "iqm", stats.iqm);
  s.note = "IQM success rate in % over tasks x numbers of demonstrations x runs, with the 95 % "
           "stratified-bootstrap percentile interval (" + std::to_string(reps) +
           " resamples of runs within each task and number of demonstrations).";
  write(out / "table1.md", "# Table 1\n\n" + s.note + "\n\n" + s.table.md);
  write(out / "table1.csv", s.table.csv);
  return s;
}

TableSection writeOptimalityGap(const fs::path& out, const ReportData& data, const ReportStatistics& stats, int reps) {
  // The mean over runs of max(0, 1 - success rate).
  TableSection s;
  s.table = methodTable(data.methods, data.groups, "gap", stats.gap);
  s.note = "Optimality gap in points of success rate (%): the mean over tasks x numbers of "
           "demonstrations x runs of max(0, 1 - success rate); lower is better, 0 means every run "
           "succeeded in every episode. 95 % stratified-bootstrap percentile interval (" +
           std::to_string(reps) + " resamples, strata as in Table 1).";
  write(out / "optimality_gap.md", "# Optimality gap\n\n" + s.note + "\n\n" + s.table.md);
  write(out / "optimality_gap.csv", s.table.csv);
  return s;
}

void writeProfiles(const fs::path& out, const ReportStatistics& stats) {
  std::ostringstream profcsv;
  profcsv << "encoder,view,ablation,suite,tau,fraction,low,high\n";
  for (const auto& [key, p] : stats.profiles) {
    const auto& [m, g] = key;
    for (size_t t = 0; t < stats.taus.size(); ++t)
      profcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << csv(g) << ","
              << numberText(stats.taus[t]) << "," << numberText(p[t].point) << "," << numberText(p[t].low) << ","
              << numberText(p[t].high) << "\n";
  }
  write(out / "profiles.csv", profcsv.str());
}

ComparisonSection writeComparisons(const fs::path& out, const ReportData& data, int reps, uint64_t seed,
                                   unsigned threads) {
  // Pairs only within each (view, ablation) group.
  const std::vector<PairComparison> pairs = comparePairs(data.methods, data.groups, data.by_method, reps, seed, threads);
  const ComparisonTables t = comparisonTables(pairs, data.groups);
  ComparisonSection s;
  s.any_pairs = t.any_pairs;
  s.improvement_md = t.pi_md;
  s.improvement_html = t.pi_html;
  s.separation_md = t.sep_md;
  s.separation_html = t.sep_html;
  s.improvement_note =
      "P(X > Y): the probability that a run of X succeeds more often than a run of Y on the same task and number of "
      "demonstrations (ties count 1/2), averaged over those (task, demos) strata; P(Y > X) = 1 - P(X > Y). Only methods "
      "of the same view and ablation are paired. 95 % stratified-bootstrap percentile interval (" +
      std::to_string(reps) + " resamples; X's and Y's runs resampled independently within each stratum).";
  s.separation_note = "A pair is separated where the 95 % interval of P(X > Y) excludes 0.5: above 0.5 X is "
                      "better, below 0.5 Y is better; otherwise the sweep does not tell them apart.";
  s.verdict = verdicts(data.methods, data.by_method, pairs, reps);
  std::string verdict_md;
  for (const auto& v : s.verdict) verdict_md += "- " + v + "\n";
  const std::string no_pairs = "No pairs of methods of the same view and ablation.\n";
  write(out / "improvement.md",
        "# Probability of improvement\n\n" + s.improvement_note + "\n\n" + (s.any_pairs ? t.pi_md : no_pairs));
  write(out / "improvement.csv", t.pi_csv);
  write(out / "separation.md", "# Separation\n\n" + s.separation_note + "\n\n" + (s.any_pairs ? t.sep_md : no_pairs) +
                                   "\n## Verdict: motion against the best baseline\n\n" + verdict_md);
  write(out / "separation.csv", t.sep_csv);
  return s;
}

BoundsSection writeBounds(const fs::path& out, const std::vector<RunRecord>& records) {
  BoundsSection s;
  std::ostringstream bcsv;
  bcsv << "task,view,ablation,state_demos,state_mean,random_encoder,random_demos,random_mean,state_mean_at_random_demos,"
          "warning\n";
  for (const auto& b : checkBounds(records)) {
    if (!b.warning.empty()) s.warnings.push_back(b.warning);
    const std::string head = csv(b.task) + "," + csv(b.view) + "," + csv(b.ablation) + "," +
                             (b.state_run ? std::to_string(b.state_demos) + "," + numberText(b.state_mean) : std::string(","));
    const std::string tail = "," + csv(b.warning) + "\n";
    if (b.randoms.empty()) bcsv << head << ",,,," << tail;
    for (const auto& r : b.randoms)
      bcsv << head << "," << csv(r.encoder) << ","
           << (r.demos ? std::to_string(r.demos) + "," + numberText(r.mean) + "," + numberText(r.state_mean)
                       : std::string(",,"))
           << tail;
  }
  write(out / "bounds.csv", bcsv.str());
  s.note =
      "Per task (and view, ablation): the upper bound is the state policy's mean success at the largest number of "
      "demonstrations it ran on that task; a task is flagged when it is below 90 %, or when a random encoder (spec "
      "ending in :random) comes within 10 points of the state policy (or above it) at the largest number of "
      "demonstrations both ran, or when the state policy was not run.";
  std::string warn_md;
  for (const auto& w : s.warnings) warn_md += "- WARNING " + w + "\n";
  if (s.warnings.empty())
    warn_md = "None: every task's upper bound reached 90 % and no random encoder came within 10 points of it.\n";
  write(out / "warnings.md", "# Warnings\n\n" + s.note + "\n\n" + warn_md);
  return s;
}

std::string writePerTask(const fs::path& out, const ReportData& data) {
  std::ostringstream ptcsv, pthtml;
  ptcsv << "encoder,view,ablation,task,demos,mean_success,runs\n";
  pthtml << "<table><tr><th>method</th><th>view</th><th>task</th><th>demos</th><th>mean success %</th><th>runs</th></tr>\n";
  for (const auto& [key, v] : data.per_task) {
    const auto& [m, task, d] = key;
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    ptcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << csv(task) << "," << d << ","
          << numberText(mean) << "," << v.size() << "\n";
    pthtml << "<tr><td>" << html(m.label()) << "</td><td>" << html(m.view) << "</td><td>" << html(task) << "</td><td>"
           << d << "</td><td>" << percentText(mean) << "</td><td>" << v.size() << "</td></tr>\n";
  }
  pthtml << "</table>\n";
  write(out / "per_task.csv", ptcsv.str());
  return pthtml.str();
}

}  // namespace mb::bench
