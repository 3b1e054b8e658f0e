#pragma once
// --launcher local: a sweep's cells as separate `bench run --cell K` processes on this machine,
// up to --jobs of them at once, for a workstation with more cores than one process uses.

#include "bench/launch/launch_options.h"
#include "bench/pipeline/run_config.h"

#include <string>

namespace mb::bench {

/// What a local launch did.
struct LocalLaunchSummary {
  int cells = 0;     ///< cells in the sweep
  int launched = 0;  ///< cells with runs to do, each started once
  int failed = 0;    ///< of those, cells whose process ended with a non-zero status
  int runs = 0, skipped = 0;  ///< runs in the sweep, and runs already done before it
};

/// Writes the run folder's config.yaml and manifest, then runs every cell with a run to do (and
/// no process holding its lock) as a child process, `options.jobs` at a time, each one's output in
/// cellLogPath; prints a line as each cell ends. Holds out_dir/.lock shared while it runs, so no
/// whole sweep starts in the folder meanwhile. A cell whose process is killed gets a failure note.
LocalLaunchSummary launchLocal(const RunConfig& config, const std::string& out_dir, const LaunchOptions& options);

}  // namespace mb::bench
