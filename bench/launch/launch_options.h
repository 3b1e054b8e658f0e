#pragma once
// How `bench run` runs a sweep's cells: in its own process (no launcher), as separate processes on
// this machine (--launcher local), or as a SLURM job array (--launcher slurm).

#include <string>
#include <vector>

namespace mb::bench {

/// The sbatch settings of --launcher slurm; empty or 0 leaves SLURM's default.
struct SlurmOptions {
  std::string partition;                ///< --partition
  std::string time;                     ///< --time, SLURM's format (e.g. 2:00:00) per array task
  int cpus_per_task = 0;                ///< --cpus-per-task
  std::string mem;                      ///< --mem per array task (e.g. 8G)
  int max_parallel = 0;                 ///< array tasks running at once (the %K of --array), 0 = no limit
  std::vector<std::string> sbatch_args; ///< further sbatch options, one per entry (e.g. --account=x)
};

/// The launcher of a sweep and its settings.
struct LaunchOptions {
  std::string launcher;  ///< "" (this process), "local" or "slurm"
  int jobs = 1;          ///< cells run at once by --launcher local
  SlurmOptions slurm;

  /// Throws std::invalid_argument naming the flag: an unknown launcher, --jobs below 1 or given
  /// without --launcher local, a SLURM option without --launcher slurm, a negative count.
  void check(bool jobs_given) const;
  /// The `bench run` arguments that launch the same way again (--launcher ... and its options).
  std::vector<std::string> arguments() const;
};

}  // namespace mb::bench
