#pragma once
// One cell of `bench run` (one encoder on one task) through the stages after the demonstrations:
// features -> train heads -> evaluate -> write records. The cell is the unit of work: a launcher
// or batched training takes cells.

#include "bench/pipeline/demo_set.h"
#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_config.h"
#include "encoder/encoder.h"
#include "encoder/feature_cache.h"
#include "envs/tasks/task.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mb::bench {

/// What the cells of one task share.
struct TaskStage {
  const PlannedTask* task = nullptr;                  ///< the task's plan
  const DemoReader* reader = nullptr;                 ///< its cached demonstrations (frames)
  DemoSet demos;                                      ///< their non-image parts, task.maxDemos() of them
  std::vector<std::unique_ptr<Task>> envs;            ///< evaluation envs, min(eval_envs, eval_episodes)
  RenderOptions render;                               ///< view, marker and image size of the frames
  std::string cache;                                  ///< the demo and feature cache folder
};

/// Runs every run of `cell`: the demonstrations' features through `encoder` and `features` (both
/// null for the state policy), the heads trained together, each evaluated (also during training
/// when eval_every > 0), saved when save_policies, and its record written atomically to its path.
/// Prints one line per run and one per cell; calls `on_run_done` after each record.
void runCell(const RunConfig& config, const std::string& out_dir, TaskStage& stage, const Cell& cell,
             Encoder* encoder, FeatureCache* features, const std::function<void()>& on_run_done);

}  // namespace mb::bench
