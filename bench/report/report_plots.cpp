#include "bench/report/report_plots.h"

#include "bench/report/report_text.h"
#include "common/temp_file.h"

#include <cstdio>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;
namespace {

void write(const fs::path& p, const std::string& content) { writeFileAtomic(p.string(), content); }

// gnuplot's list of terminals; empty when gnuplot is missing or fails.
std::string gnuplotTerminals() {
  std::string out;
  if (std::FILE* p = popen("gnuplot -e 'set terminal' 2>&1", "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) return "";
  }
  return out;
}

// Writes out/STEM.png and out/STEM.svg from a figure `body` (drawn twice, once per terminal) through
// data/STEM.gp. gnuplot draws into temporary files of this call (common/temp_file.h), renamed over
// the plots when it succeeds; their names reach the script as the variables png_output and
// svg_output, so the script stays the same run to run and, run by hand, writes the plots themselves.
void plot(const fs::path& out, const fs::path& data, const std::string& stem, bool cairo, size_t width, size_t height,
          const std::function<void(std::ostringstream&)>& body) {
  const std::string png = (out / (stem + ".png")).string(), svg = (out / (stem + ".svg")).string();
  std::ostringstream gp;
  gp << "if (!exists('png_output')) png_output = " << gnuplotQuoted(png) << "\n"
     << "if (!exists('svg_output')) svg_output = " << gnuplotQuoted(svg) << "\n"
     << "set terminal " << (cairo ? "pngcairo" : "png") << " size " << width << "," << height << "\n"
     << "set output png_output\n";
  body(gp);
  gp << "set terminal svg size " << width << "," << height << " dynamic\nset output svg_output\n";
  body(gp);
  gp << "unset output\n";
  const fs::path script = data / (stem + ".gp");
  write(script, gp.str());
  TempFile png_temp(png), svg_temp(svg);
  const std::string outputs =
      "png_output = " + gnuplotQuoted(png_temp.path()) + "; svg_output = " + gnuplotQuoted(svg_temp.path());
  const std::string cmd = "gnuplot -e " + shellQuoted(outputs) + " " + shellQuoted(script.string()) + " 2>&1";
  std::string log;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run gnuplot");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) log += buf;
  if (pclose(p) != 0) throw std::runtime_error("gnuplot failed on " + script.string() + ":\n" + log);
  png_temp.commit();
  svg_temp.commit();
}

// Writes a method's data file for one panel; false when it has no data there.
using PanelRows = std::function<bool(const Method&, const std::string&, const fs::path&)>;

// One figure of the view numbered `view_index`: a panel per group with a line and band per method
// of the view, from the data files `rows` writes (named after `kind`, the view, group and method).
struct Figure {
  const ReportData& data;
  const fs::path& plot_data;
  std::string view;
  size_t view_index;
  std::string xlabel, ylabel, xrange, kind;
  PanelRows rows;

  void operator()(std::ostringstream& s) const {
    s << "set multiplot layout 1," << data.groups.size() << "\n";
    size_t group_index = 0;
    for (const auto& g : data.groups) {
      ++group_index;
      s << "set title " << gnuplotQuoted(g + " (" + view + ")") << " noenhanced\nset xlabel " << gnuplotQuoted(xlabel)
        << "\nset ylabel " << gnuplotQuoted(ylabel) << "\nset xrange " << xrange
        << "\nset yrange [0:100]\nset key below vertical noenhanced\nset grid\n";
      std::vector<std::string> layers;
      int color = 0;
      for (size_t mi = 0; mi < data.methods.size(); ++mi) {
        const Method& m = data.methods[mi];
        if (m.view != view) continue;
        ++color;
        const fs::path file = plot_data / (kind + "_v" + std::to_string(view_index) + "_g" + std::to_string(group_index) +
                                           "_m" + std::to_string(mi) + "_" + specStem(m.label()) + ".dat");
        if (!rows(m, g, file)) continue;
        layers.push_back(gnuplotQuoted(file.string()) + " using 1:3:4 with filledcurves fc lt " + std::to_string(color) +
                         " fs transparent solid 0.2 notitle");
        layers.push_back(gnuplotQuoted(file.string()) + " using 1:2 with " + (kind == "profile" ? "lines" : "linespoints") +
                         " lt " + std::to_string(color) + " lw 2 title " + gnuplotQuoted(m.shortLabel()));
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
  }
};

}  // namespace

PlotSection writePlots(const fs::path& out, const ReportData& data, const ReportStatistics& stats) {
  PlotSection section;
  const std::string terms = gnuplotTerminals();
  if (terms.empty()) {
    section.note = "Plots not made: the gnuplot binary was not found or failed (install gnuplot-nox).";
    std::fprintf(stderr, "bench report: warning: %s\n", section.note.c_str());
    return section;
  }
  const bool cairo = terms.find("pngcairo") != std::string::npos;
  const fs::path plot_data = out / "plot_data";
  fs::create_directories(plot_data);
  // IQM success per number of demonstrations, with its interval.
  const PanelRows demo_rows = [&](const Method& m, const std::string& g, const fs::path& file) {
    std::ostringstream rows;
    int n = 0;
    for (const auto& [key, iv] : stats.iqm_by_demos) {
      const auto& [km, d, kg] = key;
      if (km == m && kg == g) {
        rows << d << " " << 100 * iv.point << " " << 100 * iv.low << " " << 100 * iv.high << "\n";
        ++n;
      }
    }
    if (n) write(file, rows.str());
    return n > 0;
  };
  const PanelRows profile_rows = [&](const Method& m, const std::string& g, const fs::path& file) {
    const auto it = stats.profiles.find({m, g});
    if (it == stats.profiles.end()) return false;
    std::ostringstream rows;
    for (size_t t = 0; t < stats.taus.size(); ++t)
      rows << 100 * stats.taus[t] << " " << 100 * it->second[t].point << " " << 100 * it->second[t].low << " "
           << 100 * it->second[t].high << "\n";
    write(file, rows.str());
    return true;
  };
  size_t view_index = 0;
  for (const auto& view : data.views) {
    ++view_index;
    size_t lines = 0;
    for (const auto& m : data.methods) lines += m.view == view ? 1 : 0;
    const size_t width = 420 * data.groups.size(), height = 340 + 18 * lines;  // the legend sits below each panel
    const std::string stem = "success_vs_demos_" + specStem(view);
    plot(out, plot_data, stem, cairo, width, height,
         Figure{data, plot_data, view, view_index, "demonstrations", "IQM success (%)", "[*:*]", "demos", demo_rows});
    section.demo_images.push_back(stem);
    const std::string pstem = "performance_profile_" + specStem(view);
    plot(out, plot_data, pstem, cairo, width, height,
         Figure{data, plot_data, view, view_index, "success threshold tau (%)", "runs with success > tau (%)", "[0:100]",
                "profile", profile_rows});
    section.profile_images.push_back(pstem);
  }
  return section;
}

}  // namespace mb::bench
