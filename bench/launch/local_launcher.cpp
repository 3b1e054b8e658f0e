#include "bench/launch/local_launcher.h"

#include "bench/launch/launch_plan.h"
#include "bench/launch/process.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/run_record.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <sys/wait.h>

namespace mb::bench {
namespace fs = std::filesystem;

LocalLaunchSummary launchLocal(const RunConfig& c, const std::string& out_dir, const LaunchOptions& options) {
  fs::create_directories(out_dir);
  const FileLock sweep_lock((fs::path(out_dir) / ".lock").string(), false,
                            "a bench run of the whole sweep is writing " + out_dir + "; wait for it to finish",
                            FileLock::Mode::kShared);
  const LaunchPlan lp = prepareLaunch(c, out_dir, options);
  LocalLaunchSummary summary;
  summary.cells = static_cast<int>(lp.manifest.cells.size());
  summary.runs = lp.total_runs;
  summary.skipped = lp.done_runs;
  std::vector<int> queue;
  for (int k : lp.unfinished) {
    if (FileLock::heldElsewhere(cellLockPath(lp.out_dir, k)))
      std::printf("bench run: cell %d is being run by another process; not started again\n", k);
    else
      queue.push_back(k);
  }
  std::printf("bench run: %d cells, %zu to run, %d at a time; logs in %s/logs\n", summary.cells, queue.size(),
              options.jobs, lp.out_dir.c_str());
  std::fflush(stdout);
  std::map<pid_t, int> running;  // pid -> cell
  size_t next = 0;
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < options.jobs) {
      const int k = queue[next++];
      running[startLogged(cellCommand(lp, std::to_string(k)), cellLogPath(lp.out_dir, k))] = k;
      ++summary.launched;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("bench run --launcher local: waitpid failed with cells still running");
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const int k = it->second;
    running.erase(it);
    const ManifestCell& cell = lp.manifest.cells.at(static_cast<size_t>(k));
    const int code = exitStatus(status);
    if (code == 0) {
      std::printf("bench run: cell %d (%s %s) done\n", k, cell.encoder.c_str(), cell.task.c_str());
    } else {
      ++summary.failed;
      if (WIFSIGNALED(status) && !fs::exists(cellFailurePath(lp.out_dir, k)))
        writeFileAtomic(cellFailurePath(lp.out_dir, k), "killed by signal " + std::to_string(WTERMSIG(status)) + "\n");
      std::printf("bench run: cell %d (%s %s) failed with status %d; see %s\n", k, cell.encoder.c_str(),
                  cell.task.c_str(), code, cellLogPath(lp.out_dir, k).c_str());
    }
    std::fflush(stdout);
  }
  return summary;
}

}  // namespace mb::bench
