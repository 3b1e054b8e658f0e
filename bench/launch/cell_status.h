#pragma once
// Where each cell of a launched sweep stands (`bench status`): done from its records; running,
// pending or failed from its lock, its failure note and SLURM's state of its array task.

#include "bench/pipeline/manifest.h"

#include <string>
#include <vector>

namespace mb::bench {

/// done: every record written; running: a process holds the cell's lock or SLURM runs its task;
/// pending: queued in SLURM, or not launched yet; failed: it ran and ended without its records.
enum class CellState { kDone, kRunning, kPending, kFailed };

/// "done", "running", "pending" or "failed".
const char* cellStateName(CellState state);

/// One cell's standing.
struct CellStatus {
  const ManifestCell* cell = nullptr;
  int records = 0;  ///< its runs with a record of the sweep's settings
  CellState state = CellState::kPending;
  std::string job;     ///< "JOBID_INDEX" of its latest SLURM array task, "" when never submitted
  std::string detail;  ///< SLURM's state and/or the failure note's first line, "" when none
};

/// The standing of every cell of `manifest`, the sweep in `out_dir` (SLURM asked only when the
/// folder has submissions).
std::vector<CellStatus> cellStatuses(const std::string& out_dir, const Manifest& manifest);

}  // namespace mb::bench
