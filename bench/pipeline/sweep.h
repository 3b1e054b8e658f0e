#pragma once
// `bench run`'s pipeline as a line of stages over plain data: plan cells (plan.h) -> ensure demos
// (demo_set.h) -> features (features.h) -> train heads (train.h) -> evaluate (evaluate.h) -> write
// record (make_record.h, run_record.h); cell.h runs one cell through the last four. Resumable:
// runs whose record exists are skipped.

#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_config.h"
#include "bench/pipeline/run_record.h"

#include <string>

namespace mb::bench {

/// What a sweep did.
struct SweepSummary {
  int total = 0;    ///< runs in the sweep
  int skipped = 0;  ///< records that already existed with the same settings
  int done = 0;     ///< runs trained and evaluated now
};

/// Runs every (task, encoder, demos, seed) of `config` into `out_dir`: writes out_dir/config.yaml,
/// skips runs whose record exists with the same settings hash, and writes each new record
/// atomically. Holds out_dir/.lock exclusively, so nothing else runs in the folder meanwhile.
/// Throws std::runtime_error naming the record when one exists with other settings.
SweepSummary runSweep(const RunConfig& config, const std::string& out_dir);

/// Runs cell `cell` of `config`'s sweep only (`bench run --cell K`), as runSweep would, beside
/// other processes running other cells of the folder: holds out_dir/.lock shared and
/// cellLockPath(out_dir, cell) exclusively, and checks the cell against out_dir/cells.json when
/// the folder has one. On failure writes the error to cellFailurePath (removed when it starts) and
/// rethrows. Throws std::invalid_argument when the sweep has no cell `cell`, std::runtime_error
/// when the manifest names another cell or another process runs it.
SweepSummary runSweepCell(const RunConfig& config, const std::string& out_dir, int cell);

}  // namespace mb::bench
