// `bench report`: IQM with stratified-bootstrap intervals per suite and All, Table 1, per-task rates,
// success-vs-demos plots (gnuplot) and an index.html, from one or more run folders.

#include "bench/command.h"
#include "bench/support/stats.h"
#include "bench/support/sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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
std::string cell(const Interval& i) { return pct(i.point) + " [" + pct(i.low) + ", " + pct(i.high) + "]"; }
std::string html(std::string s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// (encoder, view, ablation) identifies a method line; `label` is what tables and legends show.
struct Method {
  std::string encoder, view, ablation;
  bool operator<(const Method& o) const { return std::tie(encoder, view, ablation) < std::tie(o.encoder, o.view, o.ablation); }
  std::string label() const { return withAblation(encoder); }
  /// Legend text: `label` with a checkpoint path cut to its file name (prefix=file.pt).
  std::string shortLabel() const {
    const auto eq = encoder.find('=');
    if (eq == std::string::npos) return label();
    return withAblation(encoder.substr(0, eq + 1) + fs::path(encoder.substr(eq + 1)).filename().string());
  }
  std::string withAblation(const std::string& name) const { return ablation == "full" ? name : name + " +" + ablation; }
};

// Strata (one per task, or per task and demos) of success rates over runs.
using Strata = std::map<std::string, std::vector<double>>;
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
  std::set<Method> methods;
  std::set<std::string> views;
  for (const auto& r : records) {
    suites.insert(r.suite);
    methods.insert({r.encoder, r.view, r.ablation});
    views.insert(r.view);
  }
  std::vector<std::string> groups(suites.begin(), suites.end());
  groups.push_back("All");

  // Per (method, demos, group): strata by task.
  std::map<std::tuple<Method, int, std::string>, Strata> by_demos;
  std::map<std::pair<Method, std::string>, Strata> by_method;  // strata by (task, demos), for Table 1
  std::map<std::tuple<Method, std::string, int>, std::vector<double>> per_task;
  for (const auto& r : records) {
    const Method m{r.encoder, r.view, r.ablation};
    for (const std::string& g : {r.suite, std::string("All")}) {
      by_demos[{m, r.demos, g}][r.task].push_back(r.success_rate);
      by_method[{m, g}][r.task + "#" + std::to_string(r.demos)].push_back(r.success_rate);
    }
    per_task[{m, r.task, r.demos}].push_back(r.success_rate);
  }

  // aggregates.csv
  std::map<std::tuple<Method, int, std::string>, Interval> agg;
  std::ostringstream csv;
  csv << "encoder,view,ablation,demos,suite,iqm,ci_low,ci_high,tasks,runs\n";
  for (const auto& [key, strata] : by_demos) {
    const Interval iv = stratifiedBootstrapIqm(values(strata), a.bootstrap, a.seed);
    agg[key] = iv;
    size_t runs = 0;
    for (const auto& [t, v] : strata) runs += v.size();
    const auto& [m, d, g] = key;
    csv << m.encoder << "," << m.view << "," << m.ablation << "," << d << "," << g << "," << num(iv.point) << ","
        << num(iv.low) << "," << num(iv.high) << "," << strata.size() << "," << runs << "\n";
  }
  write(out / "aggregates.csv", csv.str());

  // Table 1: per method (view full first), IQM over tasks x demos x runs per suite and All.
  std::ostringstream t1md, t1csv, t1html;
  t1md << "| method | view |";
  t1csv << "encoder,view,ablation";
  t1html << "<table><tr><th>method</th><th>view</th>";
  for (const auto& g : groups) {
    t1md << " " << g << " |";
    t1csv << "," << g << "_iqm," << g << "_low," << g << "_high";
    t1html << "<th>" << html(g) << "</th>";
  }
  t1md << "\n|---|---|" << std::string(groups.size() * 5, ' ') << "\n";
  {
    std::string sep = "|---|---|";
    for (size_t i = 0; i < groups.size(); ++i) sep += "---:|";
    t1md.str("");
    t1md << "| method | view |";
    for (const auto& g : groups) t1md << " " << g << " |";
    t1md << "\n" << sep << "\n";
  }
  t1csv << "\n";
  t1html << "</tr>\n";
  for (const auto& m : methods) {
    t1md << "| " << m.label() << " | " << m.view << " |";
    t1csv << m.encoder << "," << m.view << "," << m.ablation;
    t1html << "<tr><td>" << html(m.label()) << "</td><td>" << m.view << "</td>";
    for (const auto& g : groups) {
      auto it = by_method.find({m, g});
      if (it == by_method.end()) {
        t1md << " - |";
        t1csv << ",,,";
        t1html << "<td>-</td>";
        continue;
      }
      const Interval iv = stratifiedBootstrapIqm(values(it->second), a.bootstrap, a.seed);
      t1md << " " << cell(iv) << " |";
      t1csv << "," << num(iv.point) << "," << num(iv.low) << "," << num(iv.high);
      t1html << "<td>" << cell(iv) << "</td>";
    }
    t1md << "\n";
    t1csv << "\n";
    t1html << "</tr>\n";
  }
  t1html << "</table>\n";
  const std::string t1note = "IQM success rate in % over tasks x numbers of demonstrations x runs, with the 95 % "
                             "stratified-bootstrap percentile interval (" + std::to_string(a.bootstrap) +
                             " resamples of runs within each task and number of demonstrations).";
  write(out / "table1.md", "# Table 1\n\n" + t1note + "\n\n" + t1md.str());
  write(out / "table1.csv", t1csv.str());

  // Per-task rates.
  std::ostringstream ptcsv, pthtml;
  ptcsv << "encoder,view,ablation,task,demos,mean_success,runs\n";
  pthtml << "<table><tr><th>method</th><th>view</th><th>task</th><th>demos</th><th>mean success %</th><th>runs</th></tr>\n";
  for (const auto& [key, v] : per_task) {
    const auto& [m, task, d] = key;
    double mean = 0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    ptcsv << m.encoder << "," << m.view << "," << m.ablation << "," << task << "," << d << "," << num(mean) << ","
          << v.size() << "\n";
    pthtml << "<tr><td>" << html(m.label()) << "</td><td>" << m.view << "</td><td>" << task << "</td><td>" << d
           << "</td><td>" << pct(mean) << "</td><td>" << v.size() << "</td></tr>\n";
  }
  pthtml << "</table>\n";
  write(out / "per_task.csv", ptcsv.str());

  // Plots: one figure per view, one panel per suite (and All), one line per method with its band.
  std::vector<std::string> images;
  std::string plot_note;
  const std::string terms = gnuplotTerminals();
  if (terms.empty()) {
    plot_note = "Plots not made: the gnuplot binary was not found or failed (install gnuplot-nox).";
    std::fprintf(stderr, "bench report: warning: %s\n", plot_note.c_str());
  } else {
    const bool cairo = terms.find("pngcairo") != std::string::npos;
    const fs::path data = out / "plot_data";
    fs::create_directories(data);
    for (const auto& view : views) {
      std::ostringstream gp;
      const size_t panels = groups.size();
      auto body = [&](std::ostringstream& s) {
        s << "set multiplot layout 1," << panels << "\n";
        for (const auto& g : groups) {
          s << "set title '" << g << " (" << view << ")'\nset xlabel 'demonstrations'\nset ylabel 'IQM success (%)'\n"
            << "set yrange [0:100]\nset key below vertical noenhanced\nset grid\n";
          std::vector<std::string> layers;
          int color = 0;
          for (const auto& m : methods) {
            if (m.view != view) continue;
            std::ostringstream rows;
            int n = 0;
            for (const auto& [key, iv] : agg) {
              const auto& [km, d, kg] = key;
              if (km.encoder == m.encoder && km.view == m.view && km.ablation == m.ablation && kg == g) {
                rows << d << " " << 100 * iv.point << " " << 100 * iv.low << " " << 100 * iv.high << "\n";
                ++n;
              }
            }
            ++color;
            if (n == 0) continue;
            const std::string file = (data / (specStem(m.label()) + "_" + view + "_" + g + ".dat")).string();
            write(file, rows.str());
            layers.push_back("'" + file + "' using 1:3:4 with filledcurves fc lt " + std::to_string(color) +
                             " fs transparent solid 0.2 notitle");
            layers.push_back("'" + file + "' using 1:2 with linespoints lt " + std::to_string(color) + " lw 2 title '" +
                             m.shortLabel() + "'");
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
      const std::string stem = "success_vs_demos_" + view;
      size_t lines = 0;
      for (const auto& m : methods) lines += m.view == view ? 1 : 0;
      const size_t height = 340 + 18 * lines;  // the legend sits below each panel
      gp << "set terminal " << (cairo ? "pngcairo" : "png") << " size " << 420 * panels << "," << height << "\n"
         << "set output '" << (out / (stem + ".png")).string() << ".tmp'\n";
      body(gp);
      gp << "set terminal svg size " << 420 * panels << "," << height << " dynamic\nset output '" << (out / (stem + ".svg")).string()
         << ".tmp'\n";
      body(gp);
      gp << "unset output\n";
      const fs::path script = data / (stem + ".gp");
      write(script, gp.str());
      const std::string cmd = "gnuplot '" + script.string() + "' 2>&1";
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
      images.push_back(stem);
    }
  }

  std::ostringstream idx;
  idx << "<!doctype html>\n<html><head><meta charset='utf-8'><title>motionbench report</title>\n"
      << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
      << "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}</style></head><body>\n"
      << "<h1>motionbench report</h1>\n<p>" << records.size() << " runs from";
  for (const auto& r : a.runs) idx << " <code>" << html(r) << "</code>";
  idx << ". Files: <a href='table1.md'>table1.md</a>, <a href='table1.csv'>table1.csv</a>, "
      << "<a href='aggregates.csv'>aggregates.csv</a>, <a href='per_task.csv'>per_task.csv</a>.</p>\n"
      << "<h2>Table 1</h2>\n<p>" << html(t1note) << "</p>\n" << t1html.str() << "<h2>Success vs demonstrations</h2>\n";
  if (!plot_note.empty()) idx << "<p>" << html(plot_note) << "</p>\n";
  for (const auto& s : images) idx << "<p><img src='" << s << ".svg' alt='" << s << "'><br><a href='" << s << ".png'>" << s << ".png</a></p>\n";
  idx << "<h2>Per-task success rates</h2>\n" << pthtml.str() << "</body></html>\n";
  write(out / "index.html", idx.str());
  std::printf("bench report: %zu runs, %zu methods, %zu suites -> %s (index.html, table1.md/.csv, aggregates.csv, "
              "per_task.csv%s)\n",
              records.size(), methods.size(), suites.size(), a.out.c_str(), images.empty() ? "" : ", plots");
  std::printf("\n%s", t1md.str().c_str());
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "Aggregate run folders: IQM with bootstrap intervals, Table 1, plots, index.html");
  cmd->add_option("runs", a->runs, "run folders written by bench run")->required();
  cmd->add_option("--out", a->out, "report folder")->required();
  cmd->add_option("--bootstrap", a->bootstrap, "bootstrap resamples (0: no interval)")->capture_default_str();
  cmd->add_option("--bootstrap-seed", a->seed, "seed of the bootstrap's mt19937_64")->capture_default_str();
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
