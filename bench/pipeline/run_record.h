#pragma once
// The record of one finished run (`bench run` writes one JSON file per run under
// RUN_DIR/records/): one struct, its JSON form, its file naming and its reading and writing, in
// one place.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mb::bench {

/// The schema version written into every record. Records without the field are from before it
/// (version 0) and are read for their core fields (encoder .. success_rate) only.
inline constexpr int kRecordSchemaVersion = 1;

/// One finished run: what was trained and evaluated, and the outcome.
struct RunRecord {
  int schema_version = kRecordSchemaVersion;
  std::string encoder, task, suite, view, ablation;
  bool marker = false;    ///< evaluated (and demonstrated) with the end-effector marker
  bool temporal = false;  ///< +Temp, temporal frame stacking: 3 frames' embeddings as the input (JSON field "temp")
  int demos = 0, seed = 0;
  int episodes = 0, successes = 0;  ///< evaluation episodes and how many succeeded
  double success_rate = 0;          ///< successes / episodes of the selected evaluation
  std::array<uint64_t, 2> eval_seeds{};  ///< first and last evaluation episode seed
  int64_t eval_policy_steps = 0;         ///< policy steps over the selected evaluation's episodes
  std::string selection;                 ///< "final" or "best-over-training"
  std::vector<std::pair<int64_t, int>> successes_over_training;  ///< (training step, successes) per evaluation
  int64_t selected_step = 0;             ///< training step of the evaluation that counts
  std::array<uint64_t, 2> demo_seeds{};  ///< seeds of the first and last demonstration used
  int64_t train_steps = 0;
  double train_loss_first = 0, train_loss_final = 0;  ///< mean MSE of the first and last 100 steps
  std::string head;      ///< BC head ("protocol" or "r3m")
  std::string settings;  ///< settings hash of the run's config (RunConfig::settingsHash)
  std::string path;      ///< file it was read from (not stored)

  bool operator==(const RunRecord& o) const;
};

/// The record as pretty-printed JSON (keys sorted, trailing newline), schema_version included.
std::string recordJson(const RunRecord& record);
/// Parses a record's JSON text read from `path`; throws std::runtime_error naming `path` and the
/// missing or mistyped field, a schema version newer than this program's, or impossible counts.
RunRecord parseRecord(const std::string& text, const std::string& path);

/// "VIEW_ABLATION_dDEMOS_sSEED": the stem of a run's record (.json) and saved policy (.pt) files.
std::string runFileStem(const std::string& view, const std::string& ablation, int demos, int seed);

/// "resnet18:random@64" -> "resnet18_random_64" (letters, digits, '-', '.', '_').
std::string specStem(const std::string& spec);

/// Path of the record of one run inside `out_dir`: records/specStem(ENCODER)/TASK/runFileStem(...).json
/// (TASK as fileStem gives it: "metaworld/drawer-close" -> "metaworld_drawer-close").
std::string recordPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed);
/// Path of the saved policy of one run inside `out_dir`: policies/ENCODER/TASK/runFileStem(...).pt,
/// named as recordPath names the record.
std::string policyPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed);

/// Reads one record file (parseRecord); throws std::runtime_error naming it and the missing or bad
/// field.
RunRecord readRecord(const std::string& path);
/// Every record under `run_dir`/records, sorted by path; throws std::runtime_error naming a file
/// that is not a valid record, or the folder when it has no records.
std::vector<RunRecord> readRecords(const std::string& run_dir);

/// Writes `content` to `path` through a temporary file of its own (`path`.tmpXXXXXX, mkstemp) and
/// a rename (creates parent folders); the file is left mode 0644.
void writeFileAtomic(const std::string& path, const std::string& content);

}  // namespace mb::bench
