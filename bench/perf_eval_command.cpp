// `bench perf eval`: frames per second of the evaluation loop beside the encoder alone on the same batches.

#include "bench/command.h"
#include "bench/encoder_cli.h"
#include "bench/pipeline/evaluate.h"
#include "bench/cli/options.h"
#include "envs/tasks/registry.h"

#include <chrono>
#include <cstdio>
#include <memory>

namespace mb::bench {
namespace {

struct PerfEvalArgs {
  std::string tasks = "all";
  EncoderCli encoder;
  int envs = 10, episodes = 10, size = 64, sim_threads = 2;
};

void run(const PerfEvalArgs& a) {
  using clock = std::chrono::steady_clock;
  if (a.envs < 1 || a.episodes < 1 || a.sim_threads < 1)
    throw std::invalid_argument("--envs, --episodes and --sim-threads must be at least 1");
  setRendererThreads(1, true);
  EncoderCli ec = a.encoder;
  if (ec.batch < a.envs) ec.batch = a.envs;
  auto encoder = ec.make();
  RenderOptions render;
  render.width = render.height = a.size;
  std::printf("bench perf eval: %s (%s, %d threads), %d envs side by side stepped by %d threads, %d episodes, %dx%d "
              "frames, untrained protocol head, LP_NUM_THREADS=1\n\n",
              a.encoder.spec.c_str(), encoder->backendName().c_str(), encoder->options().threads, a.envs, a.sim_threads,
              a.episodes, a.size, a.size);
  std::printf("| task | policy steps | eval frames/s | encoder share of eval time | encoder-only frames/s (same batches) |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  for (const auto& id : selectTasks(a.tasks)) {
    std::vector<std::unique_ptr<Task>> envs;
    for (int e = 0; e < a.envs; ++e) envs.push_back(makeTask(id));
    const TaskInfo info = envs[0]->info();
    policy::PolicyConfig pc;
    pc.input_dim = cameraLayout(*encoder, info).embedDim();
    pc.action_dim = info.action_dim;
    pc.steps = 1;
    policy::BcPolicy bc(pc);
    std::vector<Images> batches;
    EvalSetup setup;
    setup.render = render;
    setup.encoder = encoder.get();
    setup.sim_threads = a.sim_threads;
    setup.on_batch = [&](const Images& im) { batches.push_back(im); };
    std::vector<uint64_t> seeds;
    for (int i = 0; i < a.episodes; ++i) seeds.push_back(1000000 + static_cast<uint64_t>(i));
    const EvalResult r = evaluatePolicy(envs, setup, bc, seeds);
    const auto t0 = clock::now();
    int64_t frames = 0;
    for (const auto& b : batches) {
      encoder->encode(b.view());
      frames += b.count;
    }
    const double enc_s = std::chrono::duration<double>(clock::now() - t0).count();
    std::printf("| %s | %lld | %.0f | %.0f %% | %.0f |\n", id.c_str(), static_cast<long long>(r.policy_steps),
                r.encoded_frames / r.seconds, 100.0 * r.encode_seconds / r.seconds, frames / enc_s);
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<PerfEvalArgs>();
  auto* perf = subcommandGroup(app, "perf", "Speed measurements");
  auto* cmd = perf->add_subcommand("eval", "Evaluation-loop frames/s beside encoder-only throughput on the same batches");
  cmd->add_option("--tasks", a->tasks, "comma-separated: all, suite names and task ids")->capture_default_str();
  a->encoder.spec = "resnet18:random";
  a->encoder.addTo(*cmd, false);
  cmd->add_option("--envs", a->envs, "environments stepped side by side")->capture_default_str();
  cmd->add_option("--sim-threads", a->sim_threads, "threads stepping the envs between encoder batches")->capture_default_str();
  cmd->add_option("--episodes", a->episodes, "episodes per task")->capture_default_str();
  cmd->add_option("--size", a->size, "rendered image side in pixels")->check(CLI::Range(8, 4096))->capture_default_str();
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
