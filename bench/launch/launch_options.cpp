#include "bench/launch/launch_options.h"

#include <stdexcept>

namespace mb::bench {

void LaunchOptions::check(bool jobs_given) const {
  if (!launcher.empty() && launcher != "local" && launcher != "slurm")
    throw std::invalid_argument("command line: unknown --launcher '" + launcher + "' (known: local, slurm)");
  if (jobs_given && launcher != "local")
    throw std::invalid_argument("command line: --jobs is an option of --launcher local");
  if (jobs < 1) throw std::invalid_argument("command line: --jobs " + std::to_string(jobs) + " is not 1 or more");
  const SlurmOptions& s = slurm;
  const bool any_slurm = !s.partition.empty() || !s.time.empty() || s.cpus_per_task != 0 || !s.mem.empty() ||
                         s.max_parallel != 0 || !s.sbatch_args.empty();
  if (any_slurm && launcher != "slurm")
    throw std::invalid_argument(
        "command line: --partition, --time, --cpus-per-task, --mem, --max-parallel and --sbatch-arg are options of "
        "--launcher slurm");
  if (s.cpus_per_task < 0)
    throw std::invalid_argument("command line: --cpus-per-task " + std::to_string(s.cpus_per_task) + " is negative");
  if (s.max_parallel < 0)
    throw std::invalid_argument("command line: --max-parallel " + std::to_string(s.max_parallel) + " is negative");
}

std::vector<std::string> LaunchOptions::arguments() const {
  std::vector<std::string> a;
  if (launcher.empty()) return a;
  a = {"--launcher", launcher};
  if (launcher == "local") {
    a.insert(a.end(), {"--jobs", std::to_string(jobs)});
    return a;
  }
  auto add = [&](const char* flag, const std::string& v) {
    if (!v.empty()) a.insert(a.end(), {flag, v});
  };
  add("--partition", slurm.partition);
  add("--time", slurm.time);
  if (slurm.cpus_per_task > 0) add("--cpus-per-task", std::to_string(slurm.cpus_per_task));
  add("--mem", slurm.mem);
  if (slurm.max_parallel > 0) add("--max-parallel", std::to_string(slurm.max_parallel));
  for (const auto& s : slurm.sbatch_args) a.push_back("--sbatch-arg=" + s);
  return a;
}

}  // namespace mb::bench
