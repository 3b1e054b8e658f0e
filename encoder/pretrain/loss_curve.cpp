// Loss curves of pretraining runs: CSV and a gnuplot PNG (no libtorch here).

#include "encoder/pretrain/pretrain.h"

#include "common/temp_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace mb {

void writeLossCsv(const std::vector<float>& losses, const std::string& path) {
  TempFile temp(path);
  const std::string& tmp = temp.path();
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp);
    out << "step,loss\n";
    char line[64];
    for (std::size_t i = 0; i < losses.size(); ++i) {
      std::snprintf(line, sizeof line, "%zu,%.9g\n", i + 1, static_cast<double>(losses[i]));
      out << line;
    }
    out.close();
    if (!out) throw std::runtime_error("write error on " + tmp);
  }
  temp.commit();
}

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

}  // namespace

void writeLossPlot(const std::vector<float>& losses, const std::string& title, const std::string& path) {
  if (losses.empty()) throw std::runtime_error("no losses to plot for " + path);
  bool positive = true;
  for (float l : losses) positive = positive && std::isfinite(l) && l > 0;
  const std::string data = createTempFile(path, ".dat"), tmp = createTempFile(path);
  {
    std::ofstream out(data, std::ios::trunc);
    if (!out) {
      std::remove(data.c_str());
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot create " + data);
    }
    // The curve and a running mean over ~2 % of the run (at least 5 steps).
    const std::size_t window = std::max<std::size_t>(5, losses.size() / 50);
    double sum = 0;
    for (std::size_t i = 0; i < losses.size(); ++i) {
      sum += losses[i];
      if (i >= window) sum -= losses[i - window];
      out << i + 1 << " " << losses[i] << " " << sum / double(std::min(i + 1, window)) << "\n";
    }
  }
  std::string script = "set terminal png size 800,500\nset output " + quoted(tmp) + "\nset title " + quoted(title) +
                       " noenhanced\nset xlabel 'step'\nset ylabel 'loss'\nset grid\n" +
                       (positive ? "set logscale y\n" : "") + "plot " + quoted(data) +
                       " using 1:2 with lines lc rgb '#a0a0ff' title 'loss', '' using 1:3 with lines lw 2 lc rgb "
                       "'#0000c0' title 'running mean'\n";
  FILE* gp = popen("gnuplot 2>&1", "w");
  if (!gp) {
    std::remove(data.c_str());
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot start gnuplot for " + path);
  }
  std::fwrite(script.data(), 1, script.size(), gp);
  const int status = pclose(gp);
  std::remove(data.c_str());
  if (status != 0 || WEXITSTATUS(status) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("gnuplot failed (exit status " + std::to_string(WEXITSTATUS(status)) +
                             "; install gnuplot-nox, tools/setup) writing " + path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace mb
