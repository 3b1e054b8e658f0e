// `bench perf sim`: simulation speed per task, with and without rendering, on one thread.

#include "bench/command.h"
#include "bench/cli/options.h"
#include "envs/tasks/registry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace mb::bench {
namespace {

struct PerfSimArgs {
  std::string tasks = "all";
  int steps = 1000;
  int size = 224;
};

struct Speed {
  double env_steps_per_s = 0, policy_steps_per_s = 0;
};

/// Drives `task` with its expert for at least `env_steps` env steps (resetting with seeds 0, 1, ...
/// when an episode ends; resets are part of the time) and returns the rates.
Speed measure(Task& task, int env_steps) {
  const TaskInfo& info = task.info();
  long env = 0, policy = 0;
  uint64_t seed = 0;
  auto start = std::chrono::steady_clock::now();
  while (env < env_steps) {
    task.reset(seed++);
    int k = 0;
    bool done = false;
    while (!done && env + static_cast<long>(k) * info.action_repeat < env_steps) {
      StepResult r = task.step(task.expertAction());
      ++k;
      done = r.terminated || r.truncated;
    }
    // The last policy step of a truncated episode may be cut short by the horizon.
    long episode_env = static_cast<long>(k) * info.action_repeat;
    if (done && episode_env > info.horizon) episode_env = info.horizon;
    env += episode_env;
    policy += k;
    if (k == 0) break;
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {env / seconds, policy / seconds};
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v >= 100 ? "%.0f" : "%.1f", v);
  return buf;
}

void run(const PerfSimArgs& args) {
  if (args.steps < 1) throw std::invalid_argument("--steps must be at least 1, got " + std::to_string(args.steps));
  if (args.size < kMinImageSize || args.size > kMaxImageSize)
    throw std::invalid_argument("bad image size " + std::to_string(args.size));
  // One core: llvmpipe's rasterizer threads at 1, set before the first OSMesa context exists.
  const std::string lp = setRendererThreads(1);
  std::vector<std::string> ids = selectTasks(args.tasks);
  if (ids.empty()) throw std::invalid_argument("no task matches '" + args.tasks + "'");

  std::cout << "Simulation speed: one thread, LP_NUM_THREADS=" << lp << " (llvmpipe rasterizer threads), "
            << args.steps << " env steps per measurement, driven by the expert's actions, resets included.\n"
            << "With rendering: the task renders its observation camera(s) at " << args.size << "x" << args.size
            << " after every policy step (every action-repeat env steps).\n\n";
  std::cout << "| task | env steps/s, no render | env steps/s, render | policy steps/s, render |\n"
            << "|---|---:|---:|---:|\n";
  for (const std::string& id : ids) {
    std::unique_ptr<Task> task = makeTask(id);
    RenderOptions options;
    options.width = options.height = args.size;
    task->setRenderOptions(options, false);
    Speed off = measure(*task, args.steps);
    task->setRenderOptions(options, true);
    task->reset(0);  // creates the renderer outside the timed part
    Speed on = measure(*task, args.steps);
    std::string cams = task->info().cameras.size() == 1 ? "" : " (" + std::to_string(task->info().cameras.size()) + " cameras)";
    std::cout << "| " << id << cams << " | " << fmt(off.env_steps_per_s) << " | " << fmt(on.env_steps_per_s) << " | "
              << fmt(on.policy_steps_per_s) << " |" << std::endl;
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<PerfSimArgs>();
  CLI::App* perf = subcommandGroup(app, "perf", "Measure speeds (run `bench perf --help` for the parts)");
  auto* cmd = perf->add_subcommand("sim", "Env steps per second of each task on one thread, without and with rendering");
  cmd->add_option("--tasks", args->tasks, "comma-separated: all, suite names and task ids")->capture_default_str();
  cmd->add_option("--steps", args->steps, "env steps per measurement")->capture_default_str();
  cmd->add_option("--size", args->size, "rendered image size (square)")->capture_default_str();
  cmd->footer(
      "Sets LP_NUM_THREADS=1 so that llvmpipe renders on the measuring thread's core only. Bullet runs on one\n"
      "thread. Prints a Markdown table.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
