#pragma once
// `bench run`'s pipeline: demonstrations made and cached, features through the encoder's feature
// cache, BC training, closed-loop evaluation, one JSON record per run, resumable.

#include "bench/support/run_config.h"
#include "bench/support/run_record.h"

#include <string>
#include <vector>

namespace mb::bench {

/// What a sweep did.
struct SweepSummary {
  int total = 0;    ///< runs in the sweep
  int skipped = 0;  ///< records that already existed with the same settings
  int done = 0;     ///< runs trained and evaluated now
};

/// The special encoder spec of the privileged-state policy (object_state + proprio as input).
inline constexpr const char* kStateEncoder = "state";

/// Runs every (task, encoder, demos, seed) of `config` into `out_dir`: writes out_dir/config.yaml,
/// skips runs whose record exists with the same settings hash, and writes each new record
/// atomically. Throws std::runtime_error naming the record when one exists with other settings.
SweepSummary runSweep(const RunConfig& config, const std::string& out_dir);

/// Path of the record of one run inside `out_dir`: records/ENCODER/TASK/runFileStem(...).json.
std::string recordPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed);

/// Every record under `run_dir`/records, sorted by path; throws std::runtime_error naming a file
/// that is not a valid record, or the folder when it has no records.
std::vector<RunRecord> readRecords(const std::string& run_dir);
/// Reads one record file (parseRecord); throws std::runtime_error naming it and the missing or bad
/// field.
RunRecord readRecord(const std::string& path);

/// Writes `content` to `path` through `path`.tmp and a rename (creates parent folders).
void writeFileAtomic(const std::string& path, const std::string& content);

/// "resnet18:random@64" -> "resnet18_random_64" (letters, digits, '-', '.', '_').
std::string specStem(const std::string& spec);

}  // namespace mb::bench
