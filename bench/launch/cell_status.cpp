#include "bench/launch/cell_status.h"

#include "bench/launch/slurm_jobs.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/run_record.h"

#include <filesystem>
#include <fstream>

namespace mb::bench {
namespace fs = std::filesystem;

const char* cellStateName(CellState s) {
  switch (s) {
    case CellState::kDone: return "done";
    case CellState::kRunning: return "running";
    case CellState::kPending: return "pending";
    case CellState::kFailed: return "failed";
  }
  return "?";
}

namespace {

// Records of `cell` present with the sweep's settings (a damaged or foreign one does not count).
int recordsDone(const std::string& out_dir, const ManifestCell& cell, const std::string& settings) {
  int n = 0;
  for (const auto& rel : cell.records) {
    const fs::path p = fs::path(out_dir) / rel;
    if (!fs::exists(p)) continue;
    try {
      if (readRecord(p.string()).settings == settings) ++n;
    } catch (const std::exception&) {
    }
  }
  return n;
}

std::string firstLine(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

}  // namespace

std::vector<CellStatus> cellStatuses(const std::string& out_dir, const Manifest& m) {
  const std::vector<Submission> submissions = readSubmissions(out_dir);
  const std::map<std::string, std::string> states = arrayTaskStates(submissions);
  std::vector<CellStatus> out;
  for (const ManifestCell& cell : m.cells) {
    CellStatus s;
    s.cell = &cell;
    s.records = recordsDone(out_dir, cell, m.settings);
    for (const Submission& sub : submissions)
      for (int c : sub.cells)
        if (c == cell.index) s.job = sub.job_id + "_" + std::to_string(c);
    std::string slurm_state;
    if (!s.job.empty()) {
      const auto it = states.find(s.job);
      slurm_state = it != states.end() ? it->second : "";
    }
    const std::string failure = cellFailurePath(out_dir, cell.index);
    const std::string note = fs::exists(failure) ? firstLine(failure) : "";
    const bool locked = FileLock::heldElsewhere(cellLockPath(out_dir, cell.index));
    if (s.records == static_cast<int>(cell.records.size())) {
      s.state = CellState::kDone;
      s.detail = slurm_state;
    } else if (locked || (activeState(slurm_state) && !queuedState(slurm_state))) {
      s.state = CellState::kRunning;
      s.detail = slurm_state;
    } else if (queuedState(slurm_state)) {
      s.state = CellState::kPending;
      s.detail = slurm_state;
    } else if (!note.empty() || !s.job.empty()) {
      // It ran (or SLURM ended or forgot its task) and left records missing.
      s.state = CellState::kFailed;
      s.detail = slurm_state.empty() && !s.job.empty() ? "no longer known to SLURM" : slurm_state;
      if (!note.empty()) s.detail += (s.detail.empty() ? "" : ": ") + note;
    } else {
      s.state = CellState::kPending;
      s.detail = "not launched";
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace mb::bench
