// `bench demos`: expert demonstrations of a task, written as a robomimic-style HDF5 file.

#include "bench/command.h"
#include "bench/demos/demo_file.h"
#include "bench/demos/episode.h"
#include "bench/cli/options.h"
#include "bench/cli/progress.h"
#include "envs/tasks/registry.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <thread>

namespace mb::bench {
namespace {

struct DemoArgs {
  std::string task, out;
  int episodes = 25;
  uint64_t seed = 0;
  int threads = 1;
  double noise = 0;  ///< DART-style action noise (std per entry), as a sweep's demo_noise
  ViewOptions view;
};

void run(const DemoArgs& args) {
  RenderOptions options = args.view.renderOptions();
  if (args.episodes < 1) throw std::invalid_argument("--episodes must be at least 1, got " + std::to_string(args.episodes));
  if (args.threads < 1) throw std::invalid_argument("--threads must be at least 1, got " + std::to_string(args.threads));
  if (args.out.empty()) throw std::invalid_argument("--out FILE is required");
  if (!(args.noise >= 0 && args.noise <= 1))
    throw std::invalid_argument("--noise must be in [0, 1] (action units), got " + std::to_string(args.noise));
  // Built here first: an unknown id fails before any thread starts, and the facts go into env_args.
  TaskInfo info = makeTask(args.task)->info();

  std::vector<uint64_t> seeds;
  for (int i = 0; i < args.episodes; ++i) seeds.push_back(args.seed + static_cast<uint64_t>(i));

  DemoWriter writer(args.out, demoFileInfo(info, options));  // fails now if the output is unwritable
  ParallelOptions parallel;
  parallel.threads = args.threads;
  parallel.render = options;
  parallel.render_enabled = true;
  parallel.record.action_noise = args.noise;

  std::vector<uint64_t> dropped;
  std::vector<int> lengths;  // policy steps of the successful episodes
  {
    Progress progress("demos " + info.id, args.episodes);
    runExpertEpisodes(args.task, seeds, parallel, [&](size_t, EpisodeResult&& result) {
      if (result.success) {
        lengths.push_back(result.policy_steps);
        writer.add(result.record);
      } else
        dropped.push_back(result.record.seed);
      progress.advance();
    });
  }
  const int kept = writer.episodes();
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f", 100.0 * kept / args.episodes);
  std::cout << info.id << ": " << kept << " of " << args.episodes << " expert episodes succeeded (success rate " << rate
            << " %), dropped " << dropped.size();
  if (!dropped.empty()) {
    std::cout << " (seeds";
    for (size_t i = 0; i < dropped.size() && i < 20; ++i) std::cout << " " << dropped[i];
    if (dropped.size() > 20) std::cout << " ...";
    std::cout << ")";
  }
  std::cout << "\n";
  if (!lengths.empty()) {
    // The spec's slack rule: a clonable expert's median episode uses at most 70 % of the horizon.
    std::sort(lengths.begin(), lengths.end());
    const int max_steps = makeTask(args.task)->maxPolicySteps();
    const int median = lengths[lengths.size() / 2];
    std::snprintf(rate, sizeof rate, "%.0f", 100.0 * median / max_steps);
    std::cout << info.id << ": successful episodes take " << lengths.front() << "-" << lengths.back()
              << " policy steps, median " << median << " of " << max_steps << " (" << rate << " %)\n";
  }
  if (kept == 0)
    throw std::runtime_error("no successful episode of '" + info.id + "' among seeds " + std::to_string(args.seed) + ".." +
                             std::to_string(args.seed + args.episodes - 1) + "; '" + args.out + "' not written");
  writer.commit();
  std::cout << args.out << ": " << kept << " demos, " << writer.samples() << " samples, view " << viewName(options.view)
            << (options.marker ? " with marker" : "") << ", " << options.width << "x" << options.height << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  auto* cmd = app.add_subcommand("demos", "Record expert demonstrations of a task to an HDF5 file (robomimic layout)");
  cmd->add_option("--task", args->task, "task id (see `bench tasks`)")->required();
  cmd->add_option("--episodes", args->episodes, "episodes to run, with seeds S, S+1, ..., S+N-1")->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed S of the first episode")->check(CLI::NonNegativeNumber)->capture_default_str();
  args->view.addTo(*cmd);
  cmd->add_option("--noise", args->noise,
                  "DART-style noise: std of the Gaussian added to each executed action entry (the expert's action "
                  "is recorded), as `bench run`'s demo_noise")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "worker threads, each with its own task and renderer (the file is identical for any count)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output .hdf5 file (written to FILE.tmp, renamed when complete)")->required();
  cmd->footer(
      "Only successful episodes are kept (as data/demo_0, demo_1, ... in seed order); the dropped seeds and the\n"
      "success rate are printed. The layout is described in docs/bench.md.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
