#include "bench/launch/launch_plan.h"

#include "bench/launch/process.h"
#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_record.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

LaunchPlan prepareLaunch(const RunConfig& c, const std::string& out_dir, const LaunchOptions& options) {
  if (out_dir.empty()) throw std::invalid_argument("--out RUN_DIR is required");
  if (c.encoders.empty())
    throw std::invalid_argument("no encoders: set `encoders` in the config or pass --encoder SPEC[,SPEC...]");
  LaunchPlan lp;
  lp.out_dir = fs::absolute(out_dir).lexically_normal().string();
  if (lp.out_dir.size() > 1 && lp.out_dir.back() == '/') lp.out_dir.pop_back();
  lp.config_path = (fs::path(lp.out_dir) / "config.yaml").string();
  lp.manifest = makeManifest(c);
  lp.manifest.launch_args = options.arguments();
  const SweepPlan plan = planSweep(c, lp.out_dir);
  fs::create_directories(lp.out_dir);
  writeManifest(lp.out_dir, lp.manifest);
  writeFileAtomic(lp.config_path, c.toYaml());
  for (const PlannedTask& t : plan.tasks)
    for (const Cell& cell : t.cells) lp.unfinished.push_back(cell.index);
  std::sort(lp.unfinished.begin(), lp.unfinished.end());
  lp.total_runs = plan.total;
  lp.done_runs = plan.skipped;
  return lp;
}

std::vector<std::string> cellCommand(const LaunchPlan& lp, const std::string& cell) {
  return {selfExecutable(), "run", "--config", lp.config_path, "--out", lp.out_dir, "--cell", cell};
}

std::string indexList(const std::vector<int>& cells) {
  std::string s;
  for (size_t i = 0; i < cells.size();) {
    size_t j = i;
    while (j + 1 < cells.size() && cells[j + 1] == cells[j] + 1) ++j;
    if (!s.empty()) s += ",";
    s += std::to_string(cells[i]);
    if (j > i) s += "-" + std::to_string(cells[j]);
    i = j + 1;
  }
  return s;
}

}  // namespace mb::bench
