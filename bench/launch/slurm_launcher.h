#pragma once
// --launcher slurm: a sweep's cells as one SLURM job array, each array task running its cell with
// `bench run --cell $SLURM_ARRAY_TASK_ID` in the same run folder (which every node must see).

#include "bench/launch/launch_options.h"
#include "bench/launch/launch_plan.h"
#include "bench/pipeline/run_config.h"

#include <string>
#include <vector>

namespace mb::bench {

/// What a SLURM launch did.
struct SlurmLaunchSummary {
  std::string job_id;       ///< the array job submitted, "" when there was nothing to submit
  std::vector<int> cells;   ///< the cells it holds (its array indices)
  std::vector<int> active;  ///< cells left out because an earlier submission still queues or runs them
  int total_cells = 0;
};

/// RUN_DIR/slurm/sweep.sbatch.
std::string sbatchScriptPath(const std::string& out_dir);

/// The batch script of `plan`'s cells: #SBATCH lines for the job name, the output file
/// (cellLogPath with %a), each of `options`' settings and extra arguments, then the cell command.
std::string sbatchScript(const LaunchPlan& plan, const SlurmOptions& options);

/// Writes the run folder's config.yaml, manifest and batch script and submits one
/// `sbatch --array` of the cells with a run to do, leaving out those an earlier submission of the
/// folder still queues or runs (squeue) and those whose lock a process holds; records the job in
/// RUN_DIR/slurm/jobs.tsv. Returns without waiting. Throws std::runtime_error when sbatch is not in
/// PATH or fails (with its output).
SlurmLaunchSummary launchSlurm(const RunConfig& config, const std::string& out_dir, const LaunchOptions& options);

}  // namespace mb::bench
