#include "bench/cli/launch_cli.h"

namespace mb::bench {

void addLaunchOptions(CLI::App& cmd, LaunchOptions& o) {
  cmd.add_option("--launcher", o.launcher,
                 "run the sweep's cells (one encoder on one task each) as separate processes: local (on this "
                 "machine, --jobs at a time) or slurm (one sbatch --array job; returns once submitted)");
  cmd.add_option("--jobs", o.jobs, "--launcher local: cells run at once (default 1)");
  cmd.add_option("--partition", o.slurm.partition, "--launcher slurm: the partition (sbatch --partition)");
  cmd.add_option("--time", o.slurm.time, "--launcher slurm: time limit per cell, e.g. 4:00:00 (sbatch --time)");
  cmd.add_option("--cpus-per-task", o.slurm.cpus_per_task, "--launcher slurm: CPUs per cell (sbatch --cpus-per-task)");
  cmd.add_option("--mem", o.slurm.mem, "--launcher slurm: memory per cell, e.g. 8G (sbatch --mem)");
  cmd.add_option("--max-parallel", o.slurm.max_parallel,
                 "--launcher slurm: cells running at once (sbatch --array=...%K; default: no limit)");
  cmd.add_option("--sbatch-arg", o.slurm.sbatch_args,
                 "--launcher slurm: one more sbatch option, e.g. --sbatch-arg=--account=lab (repeatable)");
}

}  // namespace mb::bench
