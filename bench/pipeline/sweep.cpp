#include "bench/pipeline/sweep.h"

#include "bench/cli/options.h"
#include "bench/cli/progress.h"
#include "bench/pipeline/cell.h"
#include "bench/pipeline/demo_set.h"
#include "bench/pipeline/file_lock.h"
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

// Every encoder of the sweep, built (its spec parsed, its checkpoint read) before the first run,
// so a bad spec or file fails now rather than after the runs before it.
std::map<std::string, std::unique_ptr<Encoder>> makeEncoders(const RunConfig& c) {
  EncoderOptions eo;
  eo.precision = parsePrecision(c.precision);
  eo.threads = c.encoder_threads;
  eo.batch_size = std::max(c.encoder_batch, c.eval_envs);
  eo.input_size = c.encoder_input_size;
  std::map<std::string, std::unique_ptr<Encoder>> encoders;
  for (const auto& enc : c.encoders)
    if (enc != kStateEncoder && !encoders[enc]) encoders[enc] = makeEncoder(enc, eo);
  return encoders;
}

}  // namespace

SweepSummary runSweep(const RunConfig& c, const std::string& out_dir) {
  if (out_dir.empty()) throw std::invalid_argument("--out RUN_DIR is required");
  if (c.encoders.empty())
    throw std::invalid_argument("no encoders: set `encoders` in the config or pass --encoder SPEC[,SPEC...]");
  if (selectTasks(c.tasks).empty()) throw std::invalid_argument("tasks '" + c.tasks + "' select no task");
  const RenderOptions render = sweepRenderOptions(c);
  const std::string cache =
      !c.cache.empty() ? c.cache : (fs::absolute(out_dir).lexically_normal().parent_path() / "cache").string();
  fs::create_directories(out_dir);
  // One sweep per run folder: a second one would overwrite the first one's records and temporaries.
  const FileLock lock((fs::path(out_dir) / ".lock").string(), false,
                      "another bench run is writing " + out_dir + "; wait for it to finish or use another --out");
  writeFileAtomic((fs::path(out_dir) / "config.yaml").string(), c.toYaml());
  setRendererThreads(1, true);

  // Stage 1: plan the cells and find the runs already done.
  const SweepPlan plan = planSweep(c, out_dir);
  SweepSummary summary;
  summary.total = plan.total;
  summary.skipped = plan.skipped;
  Progress progress("run", summary.total);
  for (int i = 0; i < plan.skipped; ++i) progress.advance();
  std::map<std::string, std::unique_ptr<Encoder>> encoders = makeEncoders(c);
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

}  // namespace mb::bench
