#pragma once
// What every launcher does first: the run folder's config.yaml and manifest written, and the cells
// with runs still to do that nothing is running now.

#include "bench/launch/launch_options.h"
#include "bench/pipeline/manifest.h"
#include "bench/pipeline/run_config.h"

#include <string>
#include <vector>

namespace mb::bench {

/// A sweep ready to launch.
struct LaunchPlan {
  std::string out_dir;      ///< the run folder, absolute
  std::string config_path;  ///< its config.yaml (the resolved config every cell runs with), absolute
  Manifest manifest;
  std::vector<int> unfinished;  ///< cells with a run whose record is missing, in index order
  int total_runs = 0, done_runs = 0;
};

/// Writes `out_dir`/config.yaml and the manifest (with `options`' arguments) and plans the cells.
/// Throws as planSweep and writeManifest do.
LaunchPlan prepareLaunch(const RunConfig& config, const std::string& out_dir, const LaunchOptions& options);

/// `bench run --config CONFIG --out OUT --cell CELL` with this executable; `cell` is the argument
/// as given (a number, or "$SLURM_ARRAY_TASK_ID" in a script).
std::vector<std::string> cellCommand(const LaunchPlan& plan, const std::string& cell);

/// "0-3,5,7-8": the cells as sbatch --array's list of indices and ranges.
std::string indexList(const std::vector<int>& cells);

}  // namespace mb::bench
