// `bench report`: IQM with stratified-bootstrap intervals per suite and All, Table 1, per-task rates,
// rliable's probability of improvement, optimality gap and performance profiles, a separation table, a
// verdict on motion against the best baseline, a check of the bounds per task, plots (gnuplot) and an
// index.html, from one or more run folders.

#include "bench/command.h"
#include "bench/analysis/parallel.h"
#include "bench/analysis/report_analysis.h"
#include "bench/analysis/rliable.h"
#include "bench/analysis/stats.h"
#include "bench/pipeline/run_record.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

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

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", 100.0 * v);
  return b;
}
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string fixed2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}
std::string cell(const Interval& i) { return pct(i.point) + " [" + pct(i.low) + ", " + pct(i.high) + "]"; }
std::string probCell(const Interval& i) { return fixed2(i.point) + " [" + fixed2(i.low) + ", " + fixed2(i.high) + "]"; }
std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}
/// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}
/// A Markdown table cell: '|' escaped, line breaks as spaces.
std::string md(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return o;
}
/// A gnuplot single-quoted string: a quote is written twice; line breaks (which would end the
/// command) become spaces.
std::string gpq(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : (c == '\n' || c == '\r') ? std::string(" ") : std::string(1, c);
  return o + "'";
}
/// A POSIX shell single-quoted word.
std::string shq(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::vector<std::vector<double>> values(const Strata& s) {
  std::vector<std::vector<double>> v;
  for (const auto& [k, x] : s) v.push_back(x);
  return v;
}

std::string gnuplotTerminals() {
  std::string out;
  if (std::FILE* p = popen("gnuplot -e 'set terminal' 2>&1", "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) return "";
  }
  return out;
}

void write(const fs::path& p, const std::string& content) { writeFileAtomic(p.string(), content); }

// Writes out/STEM.png and out/STEM.svg from a figure `body` (drawn twice, once per terminal) through
// data/STEM.gp.
void plot(const fs::path& out, const fs::path& data, const std::string& stem, bool cairo, size_t width, size_t height,
          const std::function<void(std::ostringstream&)>& body) {
  std::ostringstream gp;
  gp << "set terminal " << (cairo ? "pngcairo" : "png") << " size " << width << "," << height << "\n"
     << "set output " << gpq((out / (stem + ".png")).string() + ".tmp") << "\n";
  body(gp);
  gp << "set terminal svg size " << width << "," << height << " dynamic\nset output "
     << gpq((out / (stem + ".svg")).string() + ".tmp") << "\n";
  body(gp);
  gp << "unset output\n";
  const fs::path script = data / (stem + ".gp");
  write(script, gp.str());
  const std::string cmd = "gnuplot " + shq(script.string()) + " 2>&1";
  std::string log;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run gnuplot");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) log += buf;
  if (pclose(p) != 0) throw std::runtime_error("gnuplot failed on " + script.string() + ":\n" + log);
  for (const char* ext : {".png", ".svg"}) {
    const fs::path f = out / (stem + ext);
    fs::rename(f.string() + ".tmp", f);
  }
}

// One table with a row per method and a column per suite / All, in Markdown, CSV and HTML.
struct MethodTable {
  std::string md, csv, html;
};
MethodTable methodTable(const std::vector<Method>& methods, const std::vector<std::string>& groups, const std::string& stat,
                        const std::function<const Interval*(const Method&, const std::string&)>& get) {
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
      const Interval* iv = get(meth, g);
      if (!iv) {
        m << " - |";
        c << ",,,";
        h << "<td>-</td>";
        continue;
      }
      m << " " << cell(*iv) << " |";
      c << "," << num(iv->point) << "," << num(iv->low) << "," << num(iv->high);
      h << "<td>" << cell(*iv) << "</td>";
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

void run(const ReportArgs& a) {
  if (a.bootstrap < 0) throw std::invalid_argument("--bootstrap must be >= 0");
  std::vector<RunRecord> records;
  for (const auto& r : a.runs) {
    auto v = readRecords(r);
    records.insert(records.end(), v.begin(), v.end());
  }
  // Duplicates across run folders would count a run twice.
  std::set<std::tuple<std::string, std::string, std::string, std::string, int, int>> seen;
  for (const auto& r : records)
    if (!seen.insert({r.encoder, r.task, r.view, r.ablation, r.demos, r.seed}).second)
      throw std::runtime_error("record " + r.path + " repeats a run already read (" + r.encoder + ", " + r.task +
                               ", demos " + std::to_string(r.demos) + ", seed " + std::to_string(r.seed) + ")");
  const fs::path out(a.out);
  fs::create_directories(out);

  std::set<std::string> suites;
  std::set<Method> method_set;
  std::set<std::string> views;
  for (const auto& r : records) {
    suites.insert(r.suite);
    method_set.insert({r.encoder, r.view, r.ablation});
    views.insert(r.view);
  }
  const std::vector<Method> methods(method_set.begin(), method_set.end());
  std::vector<std::string> groups(suites.begin(), suites.end());
  groups.push_back("All");

  // Per (method, demos, group): strata by task.
  std::map<std::tuple<Method, int, std::string>, Strata> by_demos;
  MethodStrata by_method;  // strata by (task, demos), for Table 1 and the rliable statistics
  std::map<std::tuple<Method, std::string, int>, std::vector<double>> per_task;
  for (const auto& r : records) {
    const Method m{r.encoder, r.view, r.ablation};
    for (const std::string& g : {r.suite, std::string("All")}) {
      by_demos[{m, r.demos, g}][r.task].push_back(r.success_rate);
      by_method[{m, g}][r.task + "#" + std::to_string(r.demos)].push_back(r.success_rate);
    }
    per_task[{m, r.task, r.demos}].push_back(r.success_rate);
  }

  // Every bootstrap cell is independent (each from a.seed) and fills its own slot: they run on
  // a.threads threads with the same results for any count. "All" cells, the largest, go first.
  std::map<std::tuple<Method, int, std::string>, Interval> agg;
  std::map<std::pair<Method, std::string>, Interval> t1, gap;
  std::map<std::pair<Method, std::string>, std::vector<Interval>> profiles;
  const std::vector<double> taus = profileThresholds(101);
  {
    std::vector<std::pair<bool, std::function<void()>>> jobs;
    for (const auto& [key, strata] : by_demos) {
      Interval* slot = &agg[key];
      const Strata* st = &strata;
      jobs.push_back({std::get<2>(key) == "All", [&, slot, st] { *slot = stratifiedBootstrapIqm(values(*st), a.bootstrap, a.seed); }});
    }
    for (const auto& [key, strata] : by_method) {
      const Strata* st = &strata;
      const bool all = key.second == "All";
      Interval* t = &t1[key];
      Interval* g = &gap[key];
      std::vector<Interval>* p = &profiles[key];
      jobs.push_back({all, [&, t, st] { *t = stratifiedBootstrapIqm(values(*st), a.bootstrap, a.seed); }});
      jobs.push_back({all, [&, g, st] { *g = stratifiedBootstrapOptimalityGap(values(*st), a.bootstrap, a.seed); }});
      jobs.push_back({all, [&, p, st] { *p = stratifiedBootstrapProfile(values(*st), taus, a.bootstrap, a.seed); }});
    }
    std::stable_partition(jobs.begin(), jobs.end(), [](const auto& j) { return j.first; });
    parallelFor(jobs.size(), a.threads, [&](size_t i) { jobs[i].second(); });
  }

  // aggregates.csv
  std::ostringstream aggcsv;
  aggcsv << "encoder,view,ablation,demos,suite,iqm,ci_low,ci_high,tasks,runs\n";
  for (const auto& [key, strata] : by_demos) {
    const Interval iv = agg.at(key);
    size_t runs = 0;
    for (const auto& [t, v] : strata) runs += v.size();
    const auto& [m, d, g] = key;
    aggcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << d << "," << csv(g) << ","
           << num(iv.point) << "," << num(iv.low) << "," << num(iv.high) << "," << strata.size() << "," << runs << "\n";
  }
  write(out / "aggregates.csv", aggcsv.str());

  // Table 1: per method, IQM over tasks x demos x runs per suite and All.
  auto lookup = [](const std::map<std::pair<Method, std::string>, Interval>& m) {
    return [&m](const Method& meth, const std::string& g) -> const Interval* {
      const auto it = m.find({meth, g});
      return it == m.end() ? nullptr : &it->second;
    };
  };
  const MethodTable table1 = methodTable(methods, groups, "iqm", lookup(t1));
  const std::string t1note = "IQM success rate in % over tasks x numbers of demonstrations x runs, with the 95 % "
                             "stratified-bootstrap percentile interval (" + std::to_string(a.bootstrap) +
                             " resamples of runs within each task and number of demonstrations).";
  write(out / "table1.md", "# Table 1\n\n" + t1note + "\n\n" + table1.md);
  write(out / "table1.csv", table1.csv);

  // Optimality gap: mean over runs of max(0, 1 - success rate), same strata and bootstrap as Table 1.
  const MethodTable gaps = methodTable(methods, groups, "gap", lookup(gap));
  const std::string gapnote = "Optimality gap in points of success rate (%): the mean over tasks x numbers of "
                              "demonstrations x runs of max(0, 1 - success rate); lower is better, 0 means every run "
                              "succeeded in every episode. 95 % stratified-bootstrap percentile interval (" +
                              std::to_string(a.bootstrap) + " resamples, strata as in Table 1).";
  write(out / "optimality_gap.md", "# Optimality gap\n\n" + gapnote + "\n\n" + gaps.md);
  write(out / "optimality_gap.csv", gaps.csv);

  // Performance profiles: fraction of runs with success rate above each threshold.
  std::ostringstream profcsv;
  profcsv << "encoder,view,ablation,suite,tau,fraction,low,high\n";
  for (const auto& [key, p] : profiles) {
    const auto& [m, g] = key;
    for (size_t t = 0; t < taus.size(); ++t)
      profcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << csv(g) << "," << num(taus[t])
              << "," << num(p[t].point) << "," << num(p[t].low) << "," << num(p[t].high) << "\n";
  }
  write(out / "profiles.csv", profcsv.str());

  // Probability of improvement and separation, within each (view, ablation) group.
  const std::vector<PairComparison> pairs = comparePairs(methods, groups, by_method, a.bootstrap, a.seed, a.threads);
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
      std::string pc = c.shared ? probCell(c.p) : "no shared strata";
      if (c.shared && (c.shared != c.x_strata || c.shared != c.y_strata))
        pc += " (" + std::to_string(c.shared) + " shared of " + std::to_string(c.x_strata) + "/" +
              std::to_string(c.y_strata) + " strata)";
      pimd << " " << md(pc) << " |";
      pihtml << "<td>" << html(pc) << "</td>";
      sepmd << " " << md(separationText(c)) << " |";
      sephtml << "<td>" << html(separationText(c)) << "</td>";
      picsv << csv(x.encoder) << "," << csv(y.encoder) << "," << csv(x.view) << "," << csv(x.ablation) << "," << csv(g)
            << "," << num(c.p.point) << "," << num(c.p.low) << "," << num(c.p.high) << "," << c.shared << ","
            << c.x_strata << "," << c.y_strata << "\n";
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
  const std::string pinote =
      "P(X > Y): the probability that a run of X succeeds more often than a run of Y on the same task and number of "
      "demonstrations (ties count 1/2), averaged over those (task, demos) strata; P(Y > X) = 1 - P(X > Y). Only methods "
      "of the same view and ablation are paired. 95 % stratified-bootstrap percentile interval (" +
      std::to_string(a.bootstrap) + " resamples; X's and Y's runs resampled independently within each stratum).";
  const std::string sepnote = "A pair is separated where the 95 % interval of P(X > Y) excludes 0.5: above 0.5 X is "
                              "better, below 0.5 Y is better; otherwise the sweep does not tell them apart.";
  const std::vector<std::string> verdict = verdicts(methods, by_method, pairs, a.bootstrap);
  std::string verdict_md;
  for (const auto& v : verdict) verdict_md += "- " + v + "\n";
  write(out / "improvement.md", "# Probability of improvement\n\n" + pinote + "\n\n" + (pair_order.empty() ? "No pairs of methods of the same view and ablation.\n" : pimd.str()));
  write(out / "improvement.csv", picsv.str());
  write(out / "separation.md", "# Separation\n\n" + sepnote + "\n\n" +
                                   (pair_order.empty() ? "No pairs of methods of the same view and ablation.\n" : sepmd.str()) +
                                   "\n## Verdict: motion against the best baseline\n\n" + verdict_md);
  write(out / "separation.csv", sepcsv.str());

  // Bounds per task.
  const std::vector<BoundCheck> bounds = checkBounds(records);
  std::vector<std::string> warnings;
  std::ostringstream bcsv;
  bcsv << "task,view,ablation,state_demos,state_mean,random_encoder,random_demos,random_mean,state_mean_at_random_demos,"
          "warning\n";
  for (const auto& b : bounds) {
    if (!b.warning.empty()) warnings.push_back(b.warning);
    const std::string head = csv(b.task) + "," + csv(b.view) + "," + csv(b.ablation) + "," +
                             (b.state_run ? std::to_string(b.state_demos) + "," + num(b.state_mean) : std::string(","));
    const std::string tail = "," + csv(b.warning) + "\n";
    if (b.randoms.empty()) bcsv << head << ",,,," << tail;
    for (const auto& r : b.randoms)
      bcsv << head << "," << csv(r.encoder) << ","
           << (r.demos ? std::to_string(r.demos) + "," + num(r.mean) + "," + num(r.state_mean) : std::string(",,")) << tail;
  }
  write(out / "bounds.csv", bcsv.str());
  const std::string warnnote =
      "Per task (and view, ablation): the upper bound is the state policy's mean success at the largest number of "
      "demonstrations it ran on that task; a task is flagged when it is below 90 %, or when a random encoder (spec "
      "ending in :random) comes within 10 points of the state policy (or above it) at the largest number of "
      "demonstrations both ran, or when the state policy was not run.";
  std::string warn_md;
  for (const auto& w : warnings) warn_md += "- WARNING " + w + "\n";
  if (warnings.empty()) warn_md = "None: every task's upper bound reached 90 % and no random encoder came within 10 points of it.\n";
  write(out / "warnings.md", "# Warnings\n\n" + warnnote + "\n\n" + warn_md);

  // Per-task rates.
  std::ostringstream ptcsv, pthtml;
  ptcsv << "encoder,view,ablation,task,demos,mean_success,runs\n";
  pthtml << "<table><tr><th>method</th><th>view</th><th>task</th><th>demos</th><th>mean success %</th><th>runs</th></tr>\n";
  for (const auto& [key, v] : per_task) {
    const auto& [m, task, d] = key;
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    ptcsv << csv(m.encoder) << "," << csv(m.view) << "," << csv(m.ablation) << "," << csv(task) << "," << d << ","
          << num(mean) << "," << v.size() << "\n";
    pthtml << "<tr><td>" << html(m.label()) << "</td><td>" << html(m.view) << "</td><td>" << html(task) << "</td><td>"
           << d << "</td><td>" << pct(mean) << "</td><td>" << v.size() << "</td></tr>\n";
  }
  pthtml << "</table>\n";
  write(out / "per_task.csv", ptcsv.str());

  // Plots: per view, one panel per suite (and All), one line per method with its band: success vs
  // demonstrations, and the performance profile. Record text reaches the scripts only as quoted strings.
  std::vector<std::string> images, profile_images;
  std::string plot_note;
  const std::string terms = gnuplotTerminals();
  if (terms.empty()) {
    plot_note = "Plots not made: the gnuplot binary was not found or failed (install gnuplot-nox).";
    std::fprintf(stderr, "bench report: warning: %s\n", plot_note.c_str());
  } else {
    const bool cairo = terms.find("pngcairo") != std::string::npos;
    const fs::path data = out / "plot_data";
    fs::create_directories(data);
    size_t view_index = 0;
    for (const auto& view : views) {
      ++view_index;
      const size_t panels = groups.size();
      size_t lines = 0;
      for (const auto& m : methods) lines += m.view == view ? 1 : 0;
      const size_t height = 340 + 18 * lines;  // the legend sits below each panel
      // `rows(m, g, file)` writes a method's data file; false when it has none in this panel.
      auto figure = [&](const std::string& xlabel, const std::string& ylabel, const std::string& xrange,
                        const std::string& kind, const std::function<bool(const Method&, const std::string&, const fs::path&)>& rows) {
        return [&, xlabel, ylabel, xrange, kind, rows](std::ostringstream& s) {
          s << "set multiplot layout 1," << panels << "\n";
          size_t group_index = 0;
          for (const auto& g : groups) {
            ++group_index;
            s << "set title " << gpq(g + " (" + view + ")") << " noenhanced\nset xlabel " << gpq(xlabel)
              << "\nset ylabel " << gpq(ylabel) << "\nset xrange " << xrange
              << "\nset yrange [0:100]\nset key below vertical noenhanced\nset grid\n";
            std::vector<std::string> layers;
            int color = 0;
            for (size_t mi = 0; mi < methods.size(); ++mi) {
              const Method& m = methods[mi];
              if (m.view != view) continue;
              ++color;
              const fs::path file = data / (kind + "_v" + std::to_string(view_index) + "_g" + std::to_string(group_index) +
                                            "_m" + std::to_string(mi) + "_" + specStem(m.label()) + ".dat");
              if (!rows(m, g, file)) continue;
              layers.push_back(gpq(file.string()) + " using 1:3:4 with filledcurves fc lt " + std::to_string(color) +
                               " fs transparent solid 0.2 notitle");
              layers.push_back(gpq(file.string()) + " using 1:2 with " + (kind == "profile" ? "lines" : "linespoints") +
                               " lt " + std::to_string(color) + " lw 2 title " + gpq(m.shortLabel()));
            }
            if (layers.empty()) {
              s << "set label 1 'no runs' at graph 0.4, graph 0.5\nplot [0:1] -1 notitle\nunset label 1\n";
              continue;
            }
            s << "plot ";
            for (size_t i = 0; i < layers.size(); ++i) s << (i ? ", \\\n     " : "") << layers[i];
            s << "\n";
          }
          s << "unset multiplot\n";
        };
      };
      auto demo_rows = [&](const Method& m, const std::string& g, const fs::path& file) {
        std::ostringstream rows;
        int n = 0;
        for (const auto& [key, iv] : agg) {
          const auto& [km, d, kg] = key;
          if (km == m && kg == g) {
            rows << d << " " << 100 * iv.point << " " << 100 * iv.low << " " << 100 * iv.high << "\n";
            ++n;
          }
        }
        if (n) write(file, rows.str());
        return n > 0;
      };
      auto profile_rows = [&](const Method& m, const std::string& g, const fs::path& file) {
        const auto it = profiles.find({m, g});
        if (it == profiles.end()) return false;
        std::ostringstream rows;
        for (size_t t = 0; t < taus.size(); ++t)
          rows << 100 * taus[t] << " " << 100 * it->second[t].point << " " << 100 * it->second[t].low << " "
               << 100 * it->second[t].high << "\n";
        write(file, rows.str());
        return true;
      };
      const std::string stem = "success_vs_demos_" + specStem(view);
      plot(out, data, stem, cairo, 420 * panels, height,
           figure("demonstrations", "IQM success (%)", "[*:*]", "demos", demo_rows));
      images.push_back(stem);
      const std::string pstem = "performance_profile_" + specStem(view);
      plot(out, data, pstem, cairo, 420 * panels, height,
           figure("success threshold tau (%)", "runs with success > tau (%)", "[0:100]", "profile", profile_rows));
      profile_images.push_back(pstem);
    }
  }

  auto img = [](const std::string& s) {
    return "<p><img src='" + html(s) + ".svg' alt='" + html(s) + "'><br><a href='" + html(s) + ".png'>" + html(s) +
           ".png</a></p>\n";
  };
  std::ostringstream idx;
  idx << "<!doctype html>\n<html><head><meta charset='utf-8'><title>motionbench report</title>\n"
      << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
      << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}"
      << ".warnings{border:2px solid #c00;background:#fee;padding:0.5em 1em}.warnings h2{color:#c00}</style></head><body>\n"
      << "<h1>motionbench report</h1>\n<p>" << records.size() << " runs from";
  for (const auto& r : a.runs) idx << " <code>" << html(r) << "</code>";
  idx << ". Files: <a href='table1.md'>table1.md</a>, <a href='table1.csv'>table1.csv</a>, "
      << "<a href='aggregates.csv'>aggregates.csv</a>, <a href='per_task.csv'>per_task.csv</a>, "
      << "<a href='optimality_gap.md'>optimality_gap.md</a>, <a href='optimality_gap.csv'>optimality_gap.csv</a>, "
      << "<a href='improvement.md'>improvement.md</a>, <a href='improvement.csv'>improvement.csv</a>, "
      << "<a href='separation.md'>separation.md</a>, <a href='separation.csv'>separation.csv</a>, "
      << "<a href='profiles.csv'>profiles.csv</a>, <a href='warnings.md'>warnings.md</a>, "
      << "<a href='bounds.csv'>bounds.csv</a>.</p>\n"
      << "<div class='warnings' id='warnings'><h2>Warnings (" << warnings.size() << ")</h2>\n<p>" << html(warnnote) << "</p>\n";
  if (warnings.empty())
    idx << "<p>None.</p>\n";
  else {
    idx << "<ul>\n";
    for (const auto& w : warnings) idx << "<li><b>WARNING</b> " << html(w) << "</li>\n";
    idx << "</ul>\n";
  }
  idx << "</div>\n<h2>Verdict: motion against the best baseline</h2>\n<ul>\n";
  for (const auto& v : verdict) idx << "<li>" << html(v) << "</li>\n";
  idx << "</ul>\n<h2>Table 1</h2>\n<p>" << html(t1note) << "</p>\n" << table1.html
      << "<h2>Optimality gap</h2>\n<p>" << html(gapnote) << "</p>\n" << gaps.html
      << "<h2>Probability of improvement</h2>\n<p>" << html(pinote) << "</p>\n"
      << (pair_order.empty() ? "<p>No pairs of methods of the same view and ablation.</p>\n" : pihtml.str())
      << "<h2>Separation</h2>\n<p>" << html(sepnote) << "</p>\n"
      << (pair_order.empty() ? "<p>No pairs of methods of the same view and ablation.</p>\n" : sephtml.str())
      << "<h2>Performance profiles</h2>\n<p>Fraction of runs (over tasks x numbers of demonstrations x runs) whose success "
         "rate is above each threshold tau, with the pointwise 95 % stratified-bootstrap band; data in profiles.csv.</p>\n";
  if (!plot_note.empty()) idx << "<p>" << html(plot_note) << "</p>\n";
  for (const auto& s : profile_images) idx << img(s);
  idx << "<h2>Success vs demonstrations</h2>\n";
  if (!plot_note.empty()) idx << "<p>" << html(plot_note) << "</p>\n";
  for (const auto& s : images) idx << img(s);
  idx << "<h2>Per-task success rates</h2>\n" << pthtml.str() << "</body></html>\n";
  write(out / "index.html", idx.str());

  std::printf("bench report: %zu runs, %zu methods, %zu suites -> %s (index.html, table1, optimality_gap, improvement, "
              "separation, warnings .md/.csv, aggregates.csv, per_task.csv, profiles.csv, bounds.csv%s)\n",
              records.size(), methods.size(), suites.size(), a.out.c_str(), images.empty() ? "" : ", plots");
  std::printf("\nTable 1 (IQM success %%, 95 %% interval)\n\n%s", table1.md.c_str());
  std::printf("\nOptimality gap (%%, lower is better)\n\n%s", gaps.md.c_str());
  if (pair_order.empty()) {
    std::printf("\nProbability of improvement: no pairs of methods of the same view and ablation.\n");
  } else {
    std::printf("\nProbability of improvement P(X > Y) [95 %% interval]\n\n%s", pimd.str().c_str());
    std::printf("\nSeparation (95 %% interval of P(X > Y) excludes 0.5)\n\n%s", sepmd.str().c_str());
  }
  std::printf("\nVerdict: motion against the best baseline\n");
  for (const auto& v : verdict) std::printf("  %s\n", v.c_str());
  std::printf("\n==== WARNINGS (%zu) ====\n", warnings.size());
  if (warnings.empty()) std::printf("  none: every task's upper bound reached 90 %% and no random encoder came within 10 points of it\n");
  for (const auto& w : warnings) std::printf("  WARNING %s\n", w.c_str());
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
