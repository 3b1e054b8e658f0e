#include "bench/launch/slurm_launcher.h"

#include "bench/launch/process.h"
#include "bench/launch/slurm_jobs.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/run_record.h"

#include <filesystem>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

namespace {

// `s` in single quotes for the shell.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string sbatchScriptPath(const std::string& out_dir) {
  return (fs::path(out_dir) / "slurm" / "sweep.sbatch").string();
}

std::string sbatchScript(const LaunchPlan& lp, const SlurmOptions& o) {
  std::string s = "#!/bin/bash\n";
  s += "# The cells of the sweep in " + lp.out_dir + ", one per array task (bench run --launcher slurm).\n";
  s += "#SBATCH --job-name=mb-" + fs::path(lp.out_dir).filename().string() + "\n";
  s += "#SBATCH --output=" + (fs::path(lp.out_dir) / "logs" / "cell-%a.log").string() + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (o.cpus_per_task > 0) s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  if (!o.mem.empty()) s += "#SBATCH --mem=" + o.mem + "\n";
  for (const auto& a : o.sbatch_args) s += "#SBATCH " + a + "\n";
  std::string command = "exec";
  const std::vector<std::string> argv = cellCommand(lp, "CELL");
  for (size_t i = 0; i + 1 < argv.size(); ++i) command += " " + quoted(argv[i]);
  return s + command + " \"$SLURM_ARRAY_TASK_ID\"\n";
}

SlurmLaunchSummary launchSlurm(const RunConfig& c, const std::string& out_dir, const LaunchOptions& options) {
  if (findInPath("sbatch").empty())
    throw std::runtime_error(
        "--launcher slurm: sbatch is not in PATH (SLURM's client commands are needed; tools/setup installs them "
        "and tools/slurm-local start runs a single-node cluster)");
  for (const auto& a : options.slurm.sbatch_args)
    if (a.empty() || a[0] != '-' || a.find('\n') != std::string::npos)
      throw std::invalid_argument("command line: --sbatch-arg '" + a + "' is not one sbatch option (-x or --name=value)");
  fs::create_directories(out_dir);
  const FileLock sweep_lock((fs::path(out_dir) / ".lock").string(), false,
                            "a bench run of the whole sweep is writing " + out_dir + "; wait for it to finish",
                            FileLock::Mode::kShared);
  const LaunchPlan lp = prepareLaunch(c, out_dir, options);
  SlurmLaunchSummary summary;
  summary.total_cells = static_cast<int>(lp.manifest.cells.size());
  // Cells an earlier submission still queues or runs are left to it.
  const std::vector<Submission> earlier = readSubmissions(lp.out_dir);
  const std::map<std::string, std::string> states = arrayTaskStates(earlier);
  for (int k : lp.unfinished) {
    std::string latest;
    for (const Submission& s : earlier)
      for (int cell : s.cells)
        if (cell == k) latest = s.job_id + "_" + std::to_string(k);
    const auto it = latest.empty() ? states.end() : states.find(latest);
    if ((it != states.end() && activeState(it->second)) || FileLock::heldElsewhere(cellLockPath(lp.out_dir, k)))
      summary.active.push_back(k);
    else
      summary.cells.push_back(k);
  }
  if (summary.cells.empty()) return summary;
  const std::string script = sbatchScriptPath(lp.out_dir);
  writeFileAtomic(script, sbatchScript(lp, options.slurm));
  fs::create_directories(fs::path(lp.out_dir) / "logs");
  std::string array = indexList(summary.cells);
  if (options.slurm.max_parallel > 0) array += "%" + std::to_string(options.slurm.max_parallel);
  const CommandResult r = runCommand({"sbatch", "--parsable", "--array=" + array, script}, true);
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (r.status != 0) throw std::runtime_error("sbatch --array=" + array + " " + script + " failed: " + out);
  // --parsable prints "JOBID" or "JOBID;CLUSTER" on its last line.
  const std::string last = out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
  summary.job_id = last.substr(0, last.find(';'));
  if (summary.job_id.empty() || summary.job_id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch printed no job id: '" + out + "'");
  appendSubmission(lp.out_dir, {summary.job_id, summary.cells});
  return summary;
}

}  // namespace mb::bench
