// `pretrain`: the run's settings from its options, the training loop (resume, periodic state,
// export, loss curve); the objectives' names and defaults. The parts live beside it: clip_set.h,
// augment.h, networks.h, objective.h (one file per objective under objectives/), trainer.h,
// export_backbone.h; evaluation.cpp evaluates saved runs.

#include "encoder/pretrain/pretrain.h"

#include "encoder/cpu_threads.h"
#include "encoder/pretrain/clip_set.h"
#include "encoder/pretrain/export_backbone.h"
#include "encoder/pretrain/trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mb {

namespace {

const char* kObjectiveNames[] = {"motion", "action", "mocov2", "vicreg", "vip", "r3m"};

}  // namespace

Objective parseObjective(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kObjectiveNames[i]) return static_cast<Objective>(i);
  throw std::invalid_argument("unknown objective '" + name + "' (known: motion, action, mocov2, vicreg, vip, r3m)");
}

std::string to_string(Objective objective) { return kObjectiveNames[static_cast<int>(objective)]; }

ObjectiveDefaults objectiveDefaults(Objective objective) {
  switch (objective) {
    case Objective::motion: return {"adam", 1e-4, 0, 32};
    case Objective::action: return {"adam", 1e-4, 0, 32};
    // MoCo v2: SGD 0.03 for batch 256 with weight decay 1e-4, scaled linearly to batch 64.
    case Objective::mocov2: return {"sgd", 0.03 * 64 / 256, 1e-4, 64};
    // VICReg: LARS with base lr 0.2 per 256 samples (published batch 2048), weight decay 1e-6.
    case Objective::vicreg: return {"lars", 0.2 * 64 / 256, 1e-6, 64};
    case Objective::vip: return {"adam", 1e-4, 0, 32};
    case Objective::r3m: return {"adam", 1e-4, 0, 16};
  }
  return {};
}

using namespace pretraining;

PretrainResult pretrain(const PretrainOptions& o, const StepCallback& on_step) {
  if (o.out.empty()) throw std::runtime_error("no output checkpoint given (--out)");
  if (o.steps < 0) throw std::runtime_error("steps must be >= 0");
  if (o.size < 16 || o.size > 1024) throw std::runtime_error("image size must be in 16..1024");
  if (o.threads < 1) throw std::runtime_error("threads must be at least 1");
  if (o.checkpoint_every < 0) throw std::runtime_error("checkpoint interval must be >= 0");
  // A NaN or infinite --lr (or weight decay) used to fall back to the default silently.
  if (!std::isfinite(o.lr) || !std::isfinite(o.weight_decay))
    throw std::runtime_error("lr and weight decay must be finite numbers");
  const ObjectiveDefaults def = objectiveDefaults(o.objective);
  RunSettings c;
  c.objective = o.objective;
  c.mark = o.mark;
  if (o.backbone.rfind("resnet", 0) != 0) throw std::runtime_error("unknown backbone '" + o.backbone + "' (known: resnet18, resnet34, resnet50)");
  try {
    c.depth = resnetArch(std::stoi(o.backbone.substr(6))).depth;
  } catch (const std::logic_error&) {
    throw std::runtime_error("unknown backbone '" + o.backbone + "' (known: resnet18, resnet34, resnet50)");
  }
  c.batch = o.batch > 0 ? o.batch : def.batch;
  if (c.batch < 2) throw std::runtime_error("batch must be at least 2 (BatchNorm and the contrastive losses need it)");
  c.size = o.size;
  c.threads = o.threads;
  c.seed = o.seed;
  c.optimizer = def.optimizer;
  c.lr = o.lr > 0 ? o.lr : def.lr;
  c.weight_decay = o.weight_decay >= 0 ? o.weight_decay : def.weight_decay;
  c.head_hidden = o.head_hidden;
  c.moco_queue = o.moco_queue;
  c.moco_dim = o.moco_dim;
  c.vicreg_expander = o.vicreg_expander;
  c.moco_momentum = o.moco_momentum;
  c.moco_temperature = o.moco_temperature;
  c.vip_gamma = o.vip_gamma;
  if (c.head_hidden < 1 || c.moco_queue < 1 || c.moco_dim < 1 || c.vicreg_expander < 1)
    throw std::runtime_error("head, queue and expander sizes must be positive");

  setCpuThreads(c.threads);
  ClipSet data = loadClips(o.data, o.objective, o.mark, o.size);
  c.keypoints = data.keypoints;
  c.verbs = data.verbs;
  if (o.objective == Objective::action && c.verbs < 2)
    throw std::runtime_error("clip dataset " + o.data + " has fewer than two verbs (objective action)");

  PretrainResult result;
  result.checkpoint = o.out;
  result.state = o.out + ".state";
  result.loss_csv = o.out + ".loss.csv";
  const std::filesystem::path parent = std::filesystem::path(o.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);

  try {
    Trainer trainer(c, std::move(data));
    int step = 0;
    if (o.resume && std::filesystem::exists(result.state)) {
      torch::serialize::InputArchive ar;
      const RunSettings saved = readStateSettings(ar, result.state);
      if (saved.str() != c.str())
        throw std::runtime_error("cannot resume " + result.state + ": it was made with other settings\n  saved: " +
                                 saved.str() + "\n  now:   " + c.str());
      step = trainer.load(ar, result.losses, result.state);
    }
    result.start_step = step;
    const auto t0 = std::chrono::steady_clock::now();
    while (step < o.steps) {
      const float loss = trainer.step();
      ++step;
      if (!std::isfinite(loss))
        throw std::runtime_error("non-finite loss at step " + std::to_string(step) + " (try a lower --lr)");
      result.losses.push_back(loss);
      // Only the resumable state: OUT itself is written once, at the end, so that its existence
      // means a finished run (an interrupted one is not mistaken for the encoder).
      if (o.checkpoint_every > 0 && step % o.checkpoint_every == 0 && step < o.steps)
        trainer.save(result.state, step, result.losses);
      if (on_step) on_step(step, o.steps, loss);
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int ran = step - result.start_step;
    result.steps_per_second = ran > 0 && result.seconds > 0 ? ran / result.seconds : 0;
    trainer.save(result.state, step, result.losses);
    exportBackbone(trainer.net()->backbone, c.size, c.threads, result.checkpoint);
  } catch (const c10::Error& e) {
    throw std::runtime_error("pretraining " + to_string(o.objective) + " on " + o.data + ": " + firstLine(e.what()));
  }
  writeLossCsv(result.losses, result.loss_csv);
  if (o.plot) {
    const std::string png = o.out + ".loss.png";
    try {
      writeLossPlot(result.losses, "bench pretrain " + to_string(o.objective) + (o.mark ? " +mark" : "") + " (" +
                                       o.backbone + ", " + std::to_string(c.size) + " px, batch " + std::to_string(c.batch) + ")",
                    png);
      result.loss_png = png;
    } catch (const std::runtime_error& e) {
      result.plot_warning = e.what();
    }
  }
  return result;
}

}  // namespace mb
