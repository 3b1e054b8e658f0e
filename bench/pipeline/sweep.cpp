#include "bench/pipeline/sweep.h"

#include "bench/cli/options.h"
#include "bench/cli/progress.h"
#include "bench/pipeline/cell.h"
#include "bench/pipeline/demo_set.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/manifest.h"
#include "common/temp_file.h"
#include "encoder/feature_cache.h"
#include "envs/tasks/registry.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

namespace {

RenderOptions sweepRenderOptions(const RunConfig& c) {
  ViewOptions v;
  v.view = c.view;
  v.mark = c.mark;
  v.size = c.image_size;
  return v.renderOptions();
}

// Every encoder of `plan`'s cells, built (its spec parsed, its checkpoint read) before the first
// run, so a bad spec or file fails now rather than after the runs before it.
std::map<std::string, std::unique_ptr<Encoder>> makeEncoders(const RunConfig& c, const SweepPlan& plan) {
  EncoderOptions eo;
  eo.precision = parsePrecision(c.precision);
  eo.threads = c.encoder_threads;
  eo.batch_size = std::max(c.encoder_batch, c.eval_envs);
  eo.input_size = c.encoder_input_size;
  std::map<std::string, std::unique_ptr<Encoder>> encoders;
  for (const PlannedTask& task : plan.tasks)
    for (const Cell& cell : task.cells)
      if (!cell.state() && !encoders[cell.encoder]) encoders[cell.encoder] = makeEncoder(cell.encoder, eo);
  return encoders;
}

void checkSweep(const RunConfig& c, const std::string& out_dir) {
  if (out_dir.empty()) throw std::invalid_argument("--out RUN_DIR is required");
  if (c.encoders.empty())
    throw std::invalid_argument("no encoders: set `encoders` in the config or pass --encoder SPEC[,SPEC...]");
  if (selectTasks(c.tasks).empty()) throw std::invalid_argument("tasks '" + c.tasks + "' select no task");
}

// Stages 2..6 of the cells of `plan`.
SweepSummary runPlan(const RunConfig& c, const std::string& out_dir, const SweepPlan& plan) {
  const RenderOptions render = sweepRenderOptions(c);
  const std::string cache =
      !c.cache.empty() ? c.cache : (fs::absolute(out_dir).lexically_normal().parent_path() / "cache").string();
  writeFileAtomic((fs::path(out_dir) / "config.yaml").string(), c.toYaml());
  setRendererThreads(1, true);
  SweepSummary summary;
  summary.total = plan.total;
  summary.skipped = plan.skipped;
  Progress progress("run", summary.total);
  for (int i = 0; i < plan.skipped; ++i) progress.advance();
  std::map<std::string, std::unique_ptr<Encoder>> encoders = makeEncoders(c, plan);
  std::unique_ptr<FeatureCache> features;

  for (const PlannedTask& task : plan.tasks) {
    if (task.cells.empty()) continue;
    // Stage 2: the task's demonstrations (the most any count asks for), and its evaluation envs.
    const DemoReader reader(ensureDemos(c, cache, task.info, render, task.maxDemos()));
    TaskStage stage;
    stage.task = &task;
    stage.reader = &reader;
    stage.demos = loadDemoSet(reader, task.maxDemos());
    stage.render = render;
    stage.cache = cache;
    for (int e = 0; e < std::min(c.eval_envs, c.eval_episodes); ++e) stage.envs.push_back(makeTask(task.id));
    // Stages 3..6, cell by cell.
    for (const Cell& cell : task.cells) {
      Encoder* encoder = cell.state() ? nullptr : encoders.at(cell.encoder).get();
      if (encoder && !features) features = std::make_unique<FeatureCache>((fs::path(cache) / "features").string());
      runCell(c, out_dir, stage, cell, encoder, features.get(), [&] {
        ++summary.done;
        progress.advance();
      });
    }
  }
  progress.finish();
  return summary;
}

}  // namespace

SweepSummary runSweep(const RunConfig& c, const std::string& out_dir) {
  checkSweep(c, out_dir);
  fs::create_directories(out_dir);
  // One sweep per run folder: a second one would overwrite the first one's records and temporaries.
  const FileLock lock((fs::path(out_dir) / ".lock").string(), false,
                      "another bench run is writing " + out_dir + "; wait for it to finish or use another --out");
  // With the folder's exclusive lock no other bench process writes into it: every temporary file
  // there was left by a killed one (docs/reliability.md). A cache inside the folder is left alone.
  removeTemporaries(out_dir, false);
  for (const char* sub : {"records", "policies"}) removeTemporaries((fs::path(out_dir) / sub).string(), true);
  // Stage 1: plan the cells and find the runs already done.
  return runPlan(c, out_dir, planSweep(c, out_dir));
}

SweepSummary runSweepCell(const RunConfig& c, const std::string& out_dir, int cell) {
  checkSweep(c, out_dir);
  fs::create_directories(fs::path(out_dir) / "locks");
  // Cells run side by side (a shared lock each), never beside a whole sweep (an exclusive one).
  const FileLock sweep_lock((fs::path(out_dir) / ".lock").string(), false,
                            "a bench run of the whole sweep is writing " + out_dir + "; wait for it to finish",
                            FileLock::Mode::kShared);
  const FileLock cell_lock(cellLockPath(out_dir, cell), false,
                           "cell " + std::to_string(cell) + " of " + out_dir + " is being run by another process");
  const std::string failure = cellFailurePath(out_dir, cell);
  fs::remove(failure);
  try {
    // Stage 1: the sweep's plan, cut down to the one cell.
    SweepPlan plan = planSweep(c, out_dir);
    if (cell < 0 || cell >= plan.cells)
      throw std::invalid_argument("--cell " + std::to_string(cell) + ": the sweep has " + std::to_string(plan.cells) +
                                  " cells (0.." + std::to_string(plan.cells - 1) + ")");
    const Manifest all = makeManifest(c);
    const ManifestCell& mine = all.cells.at(static_cast<size_t>(cell));
    if (fs::exists(manifestPath(out_dir))) {
      const Manifest listed = readManifest(out_dir);
      if (listed.settings != all.settings || listed.cells != all.cells)
        throw std::runtime_error("manifest " + manifestPath(out_dir) +
                                 " lists other cells or settings than this config (settings " + listed.settings +
                                 ", config " + all.settings + "): run the cell with the folder's config.yaml");
    }
    SweepPlan one;
    one.cells = plan.cells;
    one.total = static_cast<int>(mine.records.size());
    for (PlannedTask& t : plan.tasks) {
      if (t.id != mine.task) continue;
      std::vector<Cell> kept;
      for (Cell& k : t.cells)
        if (k.index == cell) kept.push_back(std::move(k));
      t.cells = std::move(kept);
      one.tasks.push_back(std::move(t));
    }
    int to_do = 0;
    for (const PlannedTask& t : one.tasks)
      for (const Cell& k : t.cells) to_do += static_cast<int>(k.runs.size());
    one.skipped = one.total - to_do;
    return runPlan(c, out_dir, one);
  } catch (const std::exception& e) {
    writeFileAtomic(failure, std::string(e.what()) + "\n");
    throw;
  }
}

}  // namespace mb::bench
