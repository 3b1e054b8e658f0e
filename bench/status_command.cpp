// `bench status RUN_DIR`: where the cells of a launched sweep stand, and the command that runs
// what is missing.

#include "bench/command.h"
#include "bench/launch/cell_status.h"
#include "bench/launch/process.h"
#include "bench/pipeline/manifest.h"

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mb::bench {
namespace {
namespace fs = std::filesystem;

std::string quotedIfNeeded(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t'\"$\\;&|<>*?()") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void status(const std::string& out_dir) {
  const Manifest m = readManifest(out_dir);
  const std::vector<CellStatus> cells = cellStatuses(out_dir, m);
  int count[4] = {0, 0, 0, 0};
  size_t enc_width = 7, task_width = 4;
  for (const CellStatus& s : cells) {
    ++count[static_cast<int>(s.state)];
    enc_width = std::max(enc_width, s.cell->encoder.size());
    task_width = std::max(task_width, s.cell->task.size());
  }
  std::printf("%s: %zu cells: %d done, %d running, %d pending, %d failed\n", out_dir.c_str(), cells.size(),
              count[static_cast<int>(CellState::kDone)], count[static_cast<int>(CellState::kRunning)],
              count[static_cast<int>(CellState::kPending)], count[static_cast<int>(CellState::kFailed)]);
  std::printf("%-5s %-8s %-7s %-*s %-*s %-12s %s\n", "cell", "state", "records", static_cast<int>(enc_width), "encoder",
              static_cast<int>(task_width), "task", "slurm task", "detail");
  for (const CellStatus& s : cells) {
    const std::string records = std::to_string(s.records) + "/" + std::to_string(s.cell->records.size());
    std::printf("%-5d %-8s %-7s %-*s %-*s %-12s %s\n", s.cell->index, cellStateName(s.state), records.c_str(),
                static_cast<int>(enc_width), s.cell->encoder.c_str(), static_cast<int>(task_width),
                s.cell->task.c_str(), s.job.empty() ? "-" : s.job.c_str(), s.detail.c_str());
  }
  const int missing = count[static_cast<int>(CellState::kPending)] + count[static_cast<int>(CellState::kFailed)];
  if (missing == 0 && count[static_cast<int>(CellState::kRunning)] == 0) {
    std::printf("every cell is done: bench report %s\n", out_dir.c_str());
    return;
  }
  // The launch again: done cells are skipped, queued and running ones left to their job.
  std::string command = quotedIfNeeded(selfExecutable()) + " run --config " +
                        quotedIfNeeded((fs::path(out_dir) / "config.yaml").string()) + " --out " +
                        quotedIfNeeded(out_dir);
  std::vector<std::string> args = m.launch_args;
  if (args.empty()) args = {"--launcher", "local", "--jobs", "1"};
  for (const auto& a : args) command += " " + quotedIfNeeded(a);
  std::printf("to run what is missing (done cells are skipped, queued and running ones left alone):\n  %s\n",
              command.c_str());
}

CommandRegistration reg([](CLI::App& app) {
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "status", "Where the cells of a sweep run with --launcher stand: done, running, pending, failed");
  cmd->add_option("RUN_DIR", *out, "the run folder (its cells.json lists the cells)")->required();
  cmd->footer(
      "done: every record written; running: its process holds RUN_DIR/locks/cell-K.lock or SLURM runs it;\n"
      "pending: queued in SLURM or not launched; failed: it ended without its records (RUN_DIR/logs/cell-K.failed,\n"
      "SLURM's state from squeue, and sacct where accounting runs). Prints the command that launches what is missing.");
  cmd->callback([out]() { status(*out); });
});

}  // namespace
}  // namespace mb::bench
