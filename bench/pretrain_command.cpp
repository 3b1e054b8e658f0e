// `bench pretrain`: trains a ResNet backbone on a clip dataset with one of the pretraining
// objectives (the motion encoder or a baseline's) and exports it as a project encoder checkpoint.

#include "bench/command.h"
#include "bench/cli/progress.h"
#include "encoder/pretrain/pretrain.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace mb::bench {
namespace {

struct PretrainArgs {
  std::string objective;
  std::string eval_data;
  PretrainOptions options;
};

double meanOf(const std::vector<float>& v, std::size_t begin, std::size_t end) {
  double s = 0;
  for (std::size_t i = begin; i < end; ++i) s += v[i];
  return end > begin ? s / double(end - begin) : 0;
}

void run(PretrainArgs& a) {
  a.options.objective = parseObjective(a.objective);
  // Zero steps would export the random initialization as a trained encoder (and the summary read
  // the loss of a step that never ran).
  if (a.options.steps < 1) throw std::invalid_argument("--steps must be at least 1, got " + std::to_string(a.options.steps));
  if (!a.eval_data.empty() && a.options.objective != Objective::motion)
    throw std::invalid_argument("--eval-data needs --objective motion");
  std::unique_ptr<Progress> progress;
  const PretrainResult r = pretrain(a.options, [&](int step, int total, float) {
    if (!progress) {
      progress = std::make_unique<Progress>("pretrain " + a.objective, total - step + 1);
    }
    progress->advance();
  });
  if (progress) progress->finish();
  const std::size_t n = r.losses.size(), w = std::max<std::size_t>(1, std::min<std::size_t>(10, n / 4));
  if (n == 0) throw std::runtime_error("pretraining ran no step (" + r.state + ")");
  std::printf("%s: steps %d..%zu in %.1f s (%.2f steps/s); loss mean of first %zu steps %.6g, last %zu steps %.6g\n",
              a.objective.c_str(), r.start_step + 1, n, r.seconds, r.steps_per_second, w, meanOf(r.losses, 0, w), w,
              meanOf(r.losses, n - w, n));
  // The spec prefix names the objective (motion and action both make the method's encoder).
  const std::string prefix =
      a.options.objective == Objective::motion || a.options.objective == Objective::action ? "motion" : a.objective;
  std::printf("wrote %s (encoder: %s=%s), %s, %s%s\n", r.checkpoint.c_str(), prefix.c_str(), r.checkpoint.c_str(), r.state.c_str(),
              r.loss_csv.c_str(), r.loss_png.empty() ? "" : (", " + r.loss_png).c_str());
  if (!r.plot_warning.empty()) std::fprintf(stderr, "bench pretrain: warning: loss plot not written: %s\n", r.plot_warning.c_str());
  if (!a.eval_data.empty()) {
    const MotionEvaluation ev = evaluateMotion(r.state, a.eval_data, a.options.threads);
    std::printf("held-out %s: %lld pairs, RMSE %.3f cm (predicting the mean motion %.3f cm, no motion %.3f cm), MSE ratio %.3f\n",
                a.eval_data.c_str(), static_cast<long long>(ev.pairs), 100 * std::sqrt(ev.mse), 100 * std::sqrt(ev.mean_mse),
                100 * std::sqrt(ev.zero_mse), ev.mse / ev.mean_mse);
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<PretrainArgs>();
  PretrainOptions& o = a->options;
  CLI::App* cmd = app.add_subcommand("pretrain", "Pretrain a ResNet backbone on a clip dataset (docs/pretrain.md)");
  cmd->add_option("--objective", a->objective, "motion | action | mocov2 | vicreg | vip | r3m")->required();
  cmd->add_flag("--mark", o.mark, "draw red markers at the projected hand points on the training frames (+Mark)");
  cmd->add_option("--backbone", o.backbone, "resnet18 | resnet34 | resnet50")->capture_default_str();
  cmd->add_option("--data", o.data, "clip dataset folder (docs/clips.md)")->required();
  cmd->add_option("--steps", o.steps, "total optimizer steps")->capture_default_str();
  cmd->add_option("--batch", o.batch, "samples per step (0: the objective's default)")->capture_default_str();
  cmd->add_option("--size", o.size, "square training image side, pixels")->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of weights, sampling and augmentation")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--threads", o.threads, "CPU threads (results depend on the count)")->capture_default_str();
  cmd->add_option("--lr", o.lr, "learning rate (0: the objective's default)")->capture_default_str();
  cmd->add_option("--weight-decay", o.weight_decay, "weight decay (< 0: the objective's default)")->capture_default_str();
  cmd->add_option("--checkpoint-every", o.checkpoint_every, "steps between resumable checkpoints (0: end only)")
      ->capture_default_str();
  cmd->add_flag("--resume", o.resume, "continue from OUT.state when it exists");
  cmd->add_option("--head-hidden", o.head_hidden, "motion head hidden width")->capture_default_str();
  cmd->add_option("--moco-queue", o.moco_queue, "MoCo queue of negatives (published 65536)")->capture_default_str();
  cmd->add_option("--moco-momentum", o.moco_momentum, "MoCo key-encoder momentum")->capture_default_str();
  cmd->add_option("--vicreg-expander", o.vicreg_expander, "VICReg expander width (published 8192)")->capture_default_str();
  cmd->add_flag("!--no-plot", o.plot, "do not write OUT.loss.png");
  cmd->add_option("--eval-data", a->eval_data, "motion only: held-out clip dataset to report the motion error on");
  cmd->add_option("--out", o.out, "encoder checkpoint to write (OUT.state, OUT.loss.csv, OUT.loss.png beside it)")->required();
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
