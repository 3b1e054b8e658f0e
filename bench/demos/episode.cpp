#include "bench/demos/episode.h"

#include "envs/tasks/registry.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

namespace mb::bench {

namespace {

template <class Matrix>
Matrix stackRows(const std::vector<Eigen::VectorXd>& rows, const char* what, uint64_t seed) {
  const Eigen::Index cols = rows.empty() ? 0 : rows[0].size();
  Matrix m(static_cast<Eigen::Index>(rows.size()), cols);
  for (size_t t = 0; t < rows.size(); ++t) {
    if (rows[t].size() != cols)
      throw std::runtime_error(std::string(what) + " changed size during the episode with seed " + std::to_string(seed) +
                               " (" + std::to_string(cols) + " -> " + std::to_string(rows[t].size()) + ")");
    m.row(static_cast<Eigen::Index>(t)) = rows[t].transpose().cast<typename Matrix::Scalar>();
  }
  return m;
}

// Gaussian noise from std::mt19937_64's raw output through Box-Muller, so that the values are the
// same on every platform (std::normal_distribution is implementation-defined).
class ActionNoise {
 public:
  ActionNoise(double stddev, uint64_t episode_seed) : stddev_(stddev), rng_(episode_seed * 0x9E3779B97F4A7C15ULL + 1) {}
  Eigen::VectorXd apply(const Eigen::VectorXd& action) {
    if (stddev_ <= 0) return action;
    Eigen::VectorXd a = action;
    for (Eigen::Index i = 0; i < a.size(); ++i) a[i] += stddev_ * normal();
    return a;
  }

 private:
  double uniform() { return (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }  // (0, 1)
  double normal() { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); }
  double stddev_;
  std::mt19937_64 rng_;
};

}  // namespace

EpisodeResult runExpertEpisode(Task& task, uint64_t seed, const RecordOptions& options) {
  EpisodeResult result;
  EpisodeRecord& rec = result.record;
  rec.seed = seed;
  std::vector<Eigen::VectorXd> proprio, object_state, actions, states;
  std::vector<float> rewards;

  Observation obs = task.reset(seed);
  ActionNoise noise(options.action_noise, seed);
  const int max_steps = task.maxPolicySteps();
  // The task truncates at its horizon; this only guards against a task that never does.
  const int hard_limit = 2 * max_steps + 10;
  while (true) {
    if (options.images)
      for (auto& [camera, image] : obs.images) rec.images[camera].push_back(image.clone());
    proprio.push_back(obs.proprio);
    object_state.push_back(obs.object_state);
    if (options.states) {
      std::vector<double> flat = task.world().state().flatten();
      states.push_back(Eigen::Map<const Eigen::VectorXd>(flat.data(), static_cast<Eigen::Index>(flat.size())));
    }
    Eigen::VectorXd action = task.expertAction();
    actions.push_back(action);
    StepResult step = task.step(noise.apply(action));
    rewards.push_back(static_cast<float>(step.reward));
    ++result.policy_steps;
    result.terminated = step.terminated;
    result.truncated = step.truncated;
    obs = std::move(step.observation);
    if (step.terminated || step.truncated) break;
    if (result.policy_steps >= hard_limit)
      throw std::runtime_error("task '" + task.info().id + "' neither terminated nor truncated after " +
                               std::to_string(result.policy_steps) + " policy steps (seed " + std::to_string(seed) + ")");
  }
  result.success = task.episodeSuccess();

  const size_t n = actions.size();
  for (auto& [camera, frames] : rec.images)
    if (frames.size() != n)
      throw std::runtime_error("camera '" + camera + "' was not rendered at every step of the episode with seed " + std::to_string(seed));
  rec.proprio = stackRows<RowMatrixf>(proprio, "proprio", seed);
  rec.object_state = stackRows<RowMatrixf>(object_state, "object_state", seed);
  rec.actions = stackRows<RowMatrixf>(actions, "the expert action", seed);
  rec.states = options.states ? stackRows<RowMatrixd>(states, "the simulation state", seed) : RowMatrixd(static_cast<Eigen::Index>(n), 0);
  rec.rewards = Eigen::Map<const Eigen::VectorXf>(rewards.data(), static_cast<Eigen::Index>(n));
  rec.dones.assign(n, 0);
  if (n > 0) rec.dones.back() = 1;
  return result;
}

void runExpertEpisodes(const TaskFactory& factory, const std::vector<uint64_t>& seeds, const ParallelOptions& options,
                       const std::function<void(size_t, EpisodeResult&&)>& sink) {
  const size_t total = seeds.size();
  if (total == 0) return;
  if (options.threads < 1) throw std::invalid_argument("thread count must be at least 1, got " + std::to_string(options.threads));
  const size_t threads = std::min<size_t>(static_cast<size_t>(options.threads), total);
  const size_t max_pending = options.max_pending > 0 ? static_cast<size_t>(options.max_pending) : 2 * threads;

  std::mutex mutex;
  std::condition_variable cv;
  std::map<size_t, EpisodeResult> finished;  // by index, not yet handed to the sink
  size_t next_to_start = 0, emitted = 0;
  bool stop = false;
  std::exception_ptr error;

  auto fail = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = e;
    stop = true;
    cv.notify_all();
  };

  auto worker = [&]() {
    try {
      std::unique_ptr<Task> task = factory();
      if (!task) throw std::runtime_error("task factory returned no task");
      task->setRenderOptions(options.render, options.render_enabled);
      while (true) {
        size_t index;
        {
          std::unique_lock<std::mutex> lock(mutex);
          // Start episode i only while i is within the window of the sink's progress.
          cv.wait(lock, [&] { return stop || next_to_start >= total || next_to_start < emitted + max_pending; });
          if (stop || next_to_start >= total) return;
          index = next_to_start++;
        }
        EpisodeResult result = runExpertEpisode(*task, seeds[index], options.record);
        {
          std::lock_guard<std::mutex> lock(mutex);
          finished.emplace(index, std::move(result));
        }
        cv.notify_all();
      }
    } catch (...) {
      fail(std::current_exception());
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (size_t t = 0; t < threads; ++t) pool.emplace_back(worker);

  try {
    while (true) {
      EpisodeResult result;
      size_t index;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait(lock, [&] { return stop || finished.count(emitted) > 0; });
        if (stop) break;
        auto it = finished.find(emitted);
        index = it->first;
        result = std::move(it->second);
        finished.erase(it);
      }
      sink(index, std::move(result));  // outside the lock: workers keep running
      {
        std::lock_guard<std::mutex> lock(mutex);
        ++emitted;
        if (emitted == total) stop = true;
      }
      cv.notify_all();
      if (index + 1 == total) break;
    }
  } catch (...) {
    fail(std::current_exception());
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

void runExpertEpisodes(const std::string& task_id, const std::vector<uint64_t>& seeds, const ParallelOptions& options,
                       const std::function<void(size_t, EpisodeResult&&)>& sink) {
  runExpertEpisodes([task_id]() { return mb::makeTask(task_id); }, seeds, options, sink);
}

std::vector<EpisodeResult> runExpertEpisodes(const std::string& task_id, const std::vector<uint64_t>& seeds,
                                             const ParallelOptions& options) {
  std::vector<EpisodeResult> results;
  results.reserve(seeds.size());
  runExpertEpisodes(task_id, seeds, options, [&](size_t, EpisodeResult&& r) { results.push_back(std::move(r)); });
  return results;
}

std::string envArgsJson(const TaskInfo& info, const RenderOptions& render) {
  nlohmann::json kwargs = {
      {"task", info.id},
      {"suite", info.suite},
      {"robot", info.robot},
      {"cameras", info.cameras},
      {"horizon", info.horizon},
      {"action_repeat", info.action_repeat},
      {"action_dim", info.action_dim},
      {"success_steps", info.success_steps},
      {"env_step_seconds", info.env_step_seconds},
      {"max_policy_steps", info.action_repeat > 0 ? (info.horizon + info.action_repeat - 1) / info.action_repeat : 0},
      {"view", viewName(render.view)},
      {"marker", render.marker},
      {"marker_radius_224", render.marker_radius_224},
      {"image_width", render.width},
      {"image_height", render.height},
  };
  nlohmann::json args = {{"env_name", info.id}, {"type", "motionbench"}, {"env_kwargs", kwargs}};
  return args.dump();
}

DemoFileInfo demoFileInfo(const TaskInfo& info, const RenderOptions& render) {
  DemoFileInfo file;
  file.env = info.id;
  file.view = viewName(render.view);
  file.marker = render.marker;
  file.env_args = envArgsJson(info, render);
  return file;
}

}  // namespace mb::bench
