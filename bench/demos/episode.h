#pragma once
// Expert episodes: one on a Task, or many on several threads with results in episode order.

#include "bench/demos/demo_file.h"
#include "envs/tasks/task.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mb::bench {

struct EpisodeResult {
  EpisodeRecord record;
  bool success = false;  ///< Task::episodeSuccess() at the end
  bool terminated = false, truncated = false;
  int policy_steps = 0;  ///< == record.size()
};

struct RecordOptions {
  bool images = true;  ///< keep the observation images (only there if the task renders)
  bool states = true;  ///< keep SimState::flatten() before each step
  /// DART-style noise injection: the executed action is the expert's plus zero-mean Gaussian noise
  /// of this standard deviation per entry (in action units, [-1, 1] per entry; clipped by the
  /// task), drawn from a generator seeded by the episode seed. The recorded action stays the
  /// expert's, so demonstrations show how the expert recovers from small deviations. 0: none.
  double action_noise = 0;
};

/// Runs one expert episode: reset(seed), then expertAction()/step() until terminated or
/// truncated. Row t of the record holds the observation and state before step t, the action of
/// step t and its reward; dones is 1 on the last row. The task's render options decide the
/// images (every camera of info().cameras, if rendering is enabled).
EpisodeResult runExpertEpisode(Task& task, uint64_t seed, const RecordOptions& options = {});

using TaskFactory = std::function<std::unique_ptr<Task>()>;

struct ParallelOptions {
  int threads = 1;
  RenderOptions render;          ///< applied to each thread's task
  bool render_enabled = true;
  RecordOptions record;
  /// Most results finished but not yet handed to the sink (bounds memory); 0 means 2 * threads.
  int max_pending = 0;
};

/// Runs episodes with seeds[i] on `threads` threads, each with its own Task from `factory`
/// (built and used on that thread). `sink(i, result)` is called on the calling thread in index
/// order 0, 1, 2, ..., so the output does not depend on the thread count. The first exception of
/// a worker or of the sink stops the run and is rethrown here.
void runExpertEpisodes(const TaskFactory& factory, const std::vector<uint64_t>& seeds, const ParallelOptions& options,
                       const std::function<void(size_t, EpisodeResult&&)>& sink);
/// The same with mb::makeTask(task_id) as the factory.
void runExpertEpisodes(const std::string& task_id, const std::vector<uint64_t>& seeds, const ParallelOptions& options,
                       const std::function<void(size_t, EpisodeResult&&)>& sink);
/// Collects every result in index order.
std::vector<EpisodeResult> runExpertEpisodes(const std::string& task_id, const std::vector<uint64_t>& seeds,
                                             const ParallelOptions& options);

/// The `env_args` JSON of a demo file: task facts, view, marker and image size.
std::string envArgsJson(const TaskInfo& info, const RenderOptions& render);
/// File-level attributes for demonstrations of `info` rendered with `render`.
DemoFileInfo demoFileInfo(const TaskInfo& info, const RenderOptions& render);

}  // namespace mb::bench
