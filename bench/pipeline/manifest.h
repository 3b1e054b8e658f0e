#pragma once
// The manifest of a sweep split into cells (RUN_DIR/cells.json): which encoder and task each cell
// number names and which records it writes, written by a launcher before any cell runs and read
// by `bench run --cell K` and `bench status`; and the names of each cell's own files.

#include "bench/pipeline/run_config.h"

#include <string>
#include <vector>

namespace mb::bench {

/// One cell as the manifest lists it.
struct ManifestCell {
  int index = 0;                     ///< the K of `bench run --cell K`
  std::string encoder, task;         ///< encoder spec (or "state") and task id
  std::vector<std::string> records;  ///< its runs' record paths relative to the run folder, (demos, seed) order
  bool operator==(const ManifestCell& o) const;
};

/// Every cell of a sweep, and how it was last launched.
struct Manifest {
  std::string settings;                 ///< RunConfig::settingsHash of the sweep
  std::vector<ManifestCell> cells;      ///< in index order (plan.h numbers them)
  std::vector<std::string> launch_args; ///< `bench run` arguments of the last launch, after --config and --out
};

/// The manifest of `config`'s sweep: every cell, done or not, numbered as planSweep numbers them.
/// Throws std::invalid_argument as planSweep does for unknown tasks or counts.
Manifest makeManifest(const RunConfig& config);

/// RUN_DIR/cells.json.
std::string manifestPath(const std::string& out_dir);
/// The manifest as JSON (two-space indent, trailing newline).
std::string manifestJson(const Manifest& manifest);
/// Reads RUN_DIR/cells.json; throws std::runtime_error naming the file and what is missing or bad.
Manifest readManifest(const std::string& out_dir);
/// Writes `manifest` to RUN_DIR/cells.json atomically. Throws std::runtime_error naming the file
/// when one is there listing other cells or settings (the run folder holds another sweep).
void writeManifest(const std::string& out_dir, const Manifest& manifest);

/// RUN_DIR/locks/cell-K.lock: held (flock) by the process running cell K.
std::string cellLockPath(const std::string& out_dir, int cell);
/// RUN_DIR/logs/cell-K.log: the output of cell K's process under a launcher.
std::string cellLogPath(const std::string& out_dir, int cell);
/// RUN_DIR/logs/cell-K.failed: why cell K's last process failed; removed when it starts again.
std::string cellFailurePath(const std::string& out_dir, int cell);

}  // namespace mb::bench
