#include "bench/pipeline/cell.h"

#include "bench/pipeline/evaluate.h"
#include "bench/pipeline/features.h"
#include "bench/pipeline/file_lock.h"
#include "bench/pipeline/make_record.h"
#include "bench/pipeline/run_record.h"
#include "bench/pipeline/train.h"
#include "common/temp_file.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace mb::bench {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The cell's evaluations: per run, each evaluation with the training step it was made at, and the
// wall time spent in them (reporting only).
struct CellEvaluations {
  std::vector<std::vector<Evaluation>> of_run;
  std::vector<double> seconds;
};

void printRun(const RunConfig& c, const PlannedTask& task, const Cell& cell, const PlannedRun& run,
              const RunRecord& record, const policy::TrainStats& ts, double eval_s) {
  std::printf("%s %s %s %s demos=%d seed=%d: %d/%d (%.1f %%) loss %.4f -> %.4f, eval %.1f s\n", cell.encoder.c_str(),
              task.id.c_str(), c.view.c_str(), record.ablation.c_str(), run.demos, run.seed, record.successes,
              record.episodes, 100.0 * record.success_rate, ts.first_loss, ts.final_loss, eval_s);
  std::fflush(stdout);
}

}  // namespace

void runCell(const RunConfig& c, const std::string& out_dir, TaskStage& stage, const Cell& cell, Encoder* encoder,
             FeatureCache* features, const std::function<void()>& on_run_done) {
  const PlannedTask& task = *stage.task;
  const auto t0 = Clock::now();
  // Features: the demonstrations as input rows (a run with fewer demos takes the first ones).
  const policy::ObservationSpec spec = observationSpec(c, cell.state());
  const int64_t embed_dim = encoder ? cameraLayout(*encoder, task.info).embedDim() : 0;
  std::vector<std::vector<float>> embeddings;
  if (encoder) {
    // One process at a time computes the features of one encoder on one demonstrations file, so
    // cells of sweeps sharing the cache never compute the same entries side by side.
    const fs::path locks = fs::path(stage.cache) / "locks";
    fs::create_directories(locks);
    const FileLock lock(
        (locks / ("features_" + specStem(cell.encoder) + "_" + fs::path(stage.reader->path()).stem().string() + ".lock"))
            .string(),
        true, "features of " + cell.encoder + " on " + stage.reader->path());
    embeddings = demoEmbeddings(*encoder, features, *stage.reader, task.info, task.maxDemos());
  }
  const std::vector<policy::DemoData> inputs = demoInputs(spec, stage.demos, embeddings, embed_dim);

  // Train heads, evaluated during training when eval_every > 0 (the best evaluation counts).
  const DemoSteps& first = stage.demos.episodes.at(0);
  const auto heads = makeHeads(c, task.info, cell, spec.inputDim(embed_dim, first.state_dim, first.proprio_dim),
                               first.action_dim);
  EvalSetup setup;
  setup.render = stage.render;
  setup.encoder = encoder;
  setup.spec = spec;
  setup.sim_threads = c.sim_threads;
  CellEvaluations evals{std::vector<std::vector<Evaluation>>(heads.size()), std::vector<double>(heads.size(), 0)};
  auto evaluate = [&](size_t h, int64_t step) {
    const auto e0 = Clock::now();
    const std::vector<uint64_t> seeds = evaluationSeeds(c.eval_seed, cell.runs[h].seed, c.eval_episodes);
    evals.of_run[h].push_back({step, evaluatePolicy(stage.envs, setup, *heads[h], seeds)});
    evals.seconds[h] += secondsSince(e0);
  };
  const auto t_train = Clock::now();
  const std::vector<policy::TrainStats> stats = trainHeads(heads, cell, inputs, c.eval_every, [&](int64_t step) {
    for (size_t h = 0; h < heads.size(); ++h) evaluate(h, step);
  });
  double eval_during_training_s = 0;
  for (double e : evals.seconds) eval_during_training_s += e;
  const double train_s = secondsSince(t_train) - eval_during_training_s;
  const double features_s = std::chrono::duration<double>(t_train - t0).count();

  // Evaluate (once at the end unless evaluated during training) and write each run's record.
  for (size_t h = 0; h < heads.size(); ++h) {
    const PlannedRun& run = cell.runs[h];
    if (c.eval_every == 0) evaluate(h, stats[h].steps);
    // This process is the run's one writer (the run folder's or the cell's lock): temporary files
    // of its policy and record are a killed writer's.
    const std::string policy = policyPath(out_dir, cell.encoder, task.id, c.view, c.ablationLabel(), run.demos, run.seed);
    removeTemporariesOf(policy);
    removeTemporariesOf(run.record_path);
    if (c.save_policies) heads[h]->save(policy);
    const RunRecord record = makeRecord(c, task, cell, run, evals.of_run[h], stats[h], stage.demos);
    writeFileAtomic(run.record_path, recordJson(record));
    if (on_run_done) on_run_done();
    printRun(c, task, cell, run, record, stats[h], evals.seconds[h]);
  }
  std::printf("%s %s: %zu heads trained together in %.1f s (features %.1f s)\n", cell.encoder.c_str(), task.id.c_str(),
              heads.size(), train_s, features_s);
  std::fflush(stdout);
}

}  // namespace mb::bench
