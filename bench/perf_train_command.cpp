// `bench perf train`: BC training steps/s and GFLOP/s of heads trained one at a time beside the
// same heads trained together (policy::trainTogether), beside the GEMM rate at the head's shape.

#include "bench/command.h"
#include "bench/cli/options.h"
#include "encoder/perf.h"
#include "policy/bc_policy.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

namespace mb::bench {
namespace {

struct PerfTrainArgs {
  std::vector<int> heads = {1, 4, 8};
  std::vector<int> threads = {1, 2};
  int input_dim = 512, action_dim = 7, batch = 128, steps = 200, demos = 25, demo_steps = 40;
  std::string head = "protocol";
};

// Random demonstrations of the given shape (the timing does not depend on the values).
std::vector<policy::DemoData> randomDemos(const PerfTrainArgs& a) {
  std::mt19937_64 rng(1);
  std::normal_distribution<float> normal;
  std::vector<policy::DemoData> demos(static_cast<size_t>(a.demos));
  for (auto& d : demos) {
    d.steps = a.demo_steps;
    for (int64_t i = 0; i < d.steps * a.input_dim; ++i) d.inputs.push_back(normal(rng));
    for (int64_t i = 0; i < d.steps * a.action_dim; ++i) d.actions.push_back(0.5f * std::tanh(normal(rng)));
  }
  return demos;
}

void run(const PerfTrainArgs& a) {
  using clock = std::chrono::steady_clock;
  if (a.steps < 1 || a.demos < 1 || a.demo_steps < 1 || a.input_dim < 1 || a.action_dim < 1 || a.batch < 1)
    throw std::invalid_argument("--steps, --demos, --demo-steps, --input-dim, --action-dim and --batch must be at least 1");
  const std::vector<policy::DemoData> demos = randomDemos(a);
  policy::PolicyConfig base;
  base.head = policy::parseHead(a.head);
  base.input_dim = a.input_dim;
  base.action_dim = a.action_dim;
  base.batch = a.batch;
  base.steps = a.steps;
  base.lr = 1e-3;
  const double gflop = policy::trainGflopPerStep(base);
  std::printf("# bench perf train\n\n%s head, input %d, action %d, batch %d, %d steps per head, %.3f GFLOP per head "
              "step (forward x 3), BLAS %s\n\n",
              a.head.c_str(), a.input_dim, a.action_dim, a.batch, a.steps, gflop, blasLibrary().c_str());
  std::printf("| threads | heads | one at a time: head steps/s | GFLOP/s | together: head steps/s | GFLOP/s | speed-up | "
              "GEMM %dx%dx512 GFLOP/s | GEMM 2048^3 GFLOP/s |\n",
              a.batch, a.input_dim);
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int t : a.threads) {
    if (t < 1) throw std::invalid_argument("--threads values must be at least 1");
    const double gemm_layer = measureGemmGflops(a.batch, a.input_dim, 512, t, 0.5);
    const double gemm_big = measureGemmGflops(Precision::fp32, t, 2048, 0.5);
    for (int h : a.heads) {
      if (h < 1) throw std::invalid_argument("--heads values must be at least 1");
      std::vector<std::unique_ptr<policy::BcPolicy>> alone, together;
      std::vector<policy::TrainJob> jobs;
      for (int k = 0; k < h; ++k) {
        policy::PolicyConfig c = base;
        c.seed = static_cast<uint64_t>(k);
        c.threads = t;
        alone.push_back(std::make_unique<policy::BcPolicy>(c));
        together.push_back(std::make_unique<policy::BcPolicy>(c));
        jobs.push_back({together.back().get(), &demos});
      }
      const auto t0 = clock::now();
      for (auto& p : alone) p->train(demos);
      const double alone_s = std::chrono::duration<double>(clock::now() - t0).count();
      const auto t1 = clock::now();
      policy::trainTogether(jobs);
      const double together_s = std::chrono::duration<double>(clock::now() - t1).count();
      const double head_steps = double(h) * a.steps;
      std::printf("| %d | %d | %.0f | %.1f | %.0f | %.1f | %.2f | %.1f | %.1f |\n", t, h, head_steps / alone_s,
                  head_steps * gflop / alone_s, head_steps / together_s, head_steps * gflop / together_s,
                  alone_s / together_s, gemm_layer, gemm_big);
      std::fflush(stdout);
    }
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<PerfTrainArgs>();
  auto* perf = subcommandGroup(app, "perf", "Speed measurements");
  auto* cmd = perf->add_subcommand("train", "BC training steps/s and GFLOP/s: heads one at a time vs together, beside the GEMM rate");
  cmd->add_option("--heads", a->heads, "numbers of heads trained (one at a time, then together)")->capture_default_str();
  cmd->add_option("--threads", a->threads, "libtorch/BLAS thread counts to measure")->capture_default_str();
  cmd->add_option("--head", a->head, "protocol or r3m")->check(CLI::IsMember({"protocol", "r3m"}))->capture_default_str();
  cmd->add_option("--input-dim", a->input_dim, "input features per row (512: one ResNet-18 frame)")->capture_default_str();
  cmd->add_option("--action-dim", a->action_dim, "action size")->capture_default_str();
  cmd->add_option("--batch", a->batch, "samples per gradient step")->capture_default_str();
  cmd->add_option("--steps", a->steps, "gradient steps per head")->capture_default_str();
  cmd->add_option("--demos", a->demos, "random demonstrations to sample from")->capture_default_str();
  cmd->add_option("--demo-steps", a->demo_steps, "rows per demonstration")->capture_default_str();
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
