#pragma once
// The first stage of `bench run`: which cells a sweep has and which of their runs are still to do.
// A cell is one encoder on one task; its runs are the (demos, seed) pairs, trained together. Cells
// are numbered task-major (task t, encoder e of E: t * E + e), done or not, so a number names the
// same cell however much of the sweep is done (`bench run --cell K`).

#include "bench/pipeline/run_config.h"
#include "envs/tasks/task.h"

#include <string>
#include <vector>

namespace mb::bench {

/// The special encoder spec of the privileged-state policy (object_state + proprio as input).
inline constexpr const char* kStateEncoder = "state";

/// One run of a cell still to do: its number of demonstrations, its seed and its record's path.
struct PlannedRun {
  int demos = 0;
  int seed = 0;
  std::string record_path;  ///< recordPath(out_dir, ...)
};

/// One encoder on one task, with the runs of it still to do (in demos, then seed order).
struct Cell {
  int index = 0;        ///< its number among the sweep's cells (done ones included)
  std::string encoder;  ///< encoder spec, or kStateEncoder
  std::vector<PlannedRun> runs;

  /// True for the privileged-state policy's cell.
  bool state() const { return encoder == kStateEncoder; }
};

/// A task of the sweep: its facts, the demonstration counts its suite allows, and its cells with
/// runs to do (in the config's encoder order).
struct PlannedTask {
  std::string id;
  TaskInfo info;
  std::vector<int> demo_counts;  ///< the config's counts up to the suite's max_demos, each once
  std::vector<Cell> cells;
  /// The most demonstrations of demo_counts: the task's demonstrations file holds that many, done
  /// runs included, so the file is the same whichever runs are left.
  int maxDemos() const;
};

/// What a sweep will do.
struct SweepPlan {
  std::vector<PlannedTask> tasks;  ///< in the config's task order
  int total = 0;                   ///< runs in the sweep
  int skipped = 0;                 ///< runs whose record exists with the same settings
  int cells = 0;                   ///< cells in the sweep, done ones included
};

/// The config's demonstration counts up to the suite's max_demos, each once, in the config's order.
std::vector<int> demoCounts(const RunConfig& config, const TaskInfo& info);

/// Plans the sweep of `config` into `out_dir`: the tasks' facts (an unknown task or suite fails
/// here, before any work), their demonstration counts, and every run whose record is not in
/// `out_dir` yet (a damaged record is reported on stderr and run again). Throws
/// std::invalid_argument when a task is left with no count, std::runtime_error naming a record
/// that exists with other settings.
SweepPlan planSweep(const RunConfig& config, const std::string& out_dir);

}  // namespace mb::bench
