#pragma once
// The SLURM jobs of a run folder: each submission of cells as an array job (one line of
// RUN_DIR/slurm/jobs.tsv: job id, then the cells, which are its array indices) and the state
// SLURM reports for each array task, from squeue and from sacct where accounting runs.

#include <map>
#include <string>
#include <vector>

namespace mb::bench {

/// One `sbatch --array` of cells.
struct Submission {
  std::string job_id;      ///< the array job's id
  std::vector<int> cells;  ///< its array indices, one per cell
};

/// RUN_DIR/slurm/jobs.tsv.
std::string submissionsPath(const std::string& out_dir);
/// The folder's submissions, oldest first (none when the file is missing). Throws
/// std::runtime_error naming the file and line when a line is not JOB_ID TAB CELL,CELL...
std::vector<Submission> readSubmissions(const std::string& out_dir);
/// Appends `submission` to RUN_DIR/slurm/jobs.tsv.
void appendSubmission(const std::string& out_dir, const Submission& submission);

/// SLURM's state of each array task of `submissions` it still knows, keyed "JOBID_INDEX": squeue
/// (every state, so recently ended tasks too) first, then sacct for those squeue no longer lists
/// (when sacct is installed and accounting runs). Empty when neither command is in PATH.
std::map<std::string, std::string> arrayTaskStates(const std::vector<Submission>& submissions);

/// True for the states of a task that is queued or running (PENDING, RUNNING, COMPLETING, ...).
bool activeState(const std::string& state);
/// True for the states of a task that is queued and not yet started (PENDING, REQUEUED, ...).
bool queuedState(const std::string& state);

}  // namespace mb::bench
