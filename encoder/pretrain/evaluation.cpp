// Evaluation of saved pretraining runs (pretrain.h): the held-out motion error of a motion run
// (docs/pretrain.md's Figure 7 check), the objective loss of any run's state, and the motion a
// motion run predicts between frames.

#include "encoder/pretrain/pretrain.h"

#include "encoder/cpu_threads.h"
#include "encoder/pretrain/trainer.h"

#include <torch/torch.h>

#include <memory>
#include <stdexcept>

namespace mb {

using namespace pretraining;

namespace {

// A motion run restored from its state file, ready for inference.
struct MotionModel {
  RunSettings config;
  std::unique_ptr<Trainer> trainer;
};

MotionModel loadMotionModel(const std::string& state_path, int threads, ClipSet data) {
  torch::serialize::InputArchive ar;
  MotionModel m;
  m.config = readStateSettings(ar, state_path);
  if (m.config.objective != Objective::motion)
    throw std::runtime_error(state_path + " is a " + to_string(m.config.objective) + " run, not a motion run");
  if (data.keypoints && data.keypoints != m.config.keypoints)
    throw std::runtime_error("clip dataset has K = " + std::to_string(data.keypoints) + " but " + state_path +
                             " was trained with K = " + std::to_string(m.config.keypoints));
  setCpuThreads(threads);
  m.trainer = std::make_unique<Trainer>(m.config, std::move(data));
  std::vector<float> losses;
  m.trainer->load(ar, losses, state_path);
  m.trainer->net()->eval();
  return m;
}

}  // namespace

MotionEvaluation evaluateMotion(const std::string& state_path, const std::string& data_dir, int threads) {
  torch::serialize::InputArchive probe;
  const RunSettings cfg = readStateSettings(probe, state_path);
  if (cfg.objective != Objective::motion)
    throw std::runtime_error(state_path + " is a " + to_string(cfg.objective) + " run, not a motion run");
  MotionModel m = loadMotionModel(state_path, threads, loadClips(data_dir, Objective::motion, cfg.mark, cfg.size));
  torch::NoGradGuard no_grad;
  Net& net = m.trainer->net();
  const torch::Tensor mean = (net->target_sum / net->target_count.clamp_min(1)).to(torch::kFloat32);
  MotionEvaluation ev;
  double se = 0, se_mean = 0, se_zero = 0;
  const int k = m.config.keypoints;
  for (int ci : m.trainer->clips().usable) {
    const LoadedClip& clip = m.trainer->clips().clips[ci];
    const torch::Tensor idx = torch::tensor(std::vector<int64_t>(clip.contact.begin(), clip.contact.end()), torch::kInt64);
    const torch::Tensor q = net->backbone->forward(normalize(clip.frames.index_select(0, idx)));
    const torch::Tensor p = clip.points.index_select(0, idx);
    const int64_t n = idx.size(0);
    // All ordered pairs (a, b), a != b.
    std::vector<int64_t> ia, ib;
    for (int64_t a = 0; a < n; ++a)
      for (int64_t b = 0; b < n; ++b)
        if (a != b) ia.push_back(a), ib.push_back(b);
    const torch::Tensor ta = torch::tensor(ia, torch::kInt64), tb = torch::tensor(ib, torch::kInt64);
    const torch::Tensor pred = net->head->forward(torch::cat({q.index_select(0, ta), q.index_select(0, tb)}, 1)).view({-1, k, 3});
    const torch::Tensor target = p.index_select(0, tb) - p.index_select(0, ta);
    se += (pred - target).pow(2).sum().item<double>();
    se_mean += (mean.unsqueeze(0) - target).pow(2).sum().item<double>();
    se_zero += target.pow(2).sum().item<double>();
    ev.pairs += static_cast<int64_t>(ia.size());
  }
  const double values = static_cast<double>(ev.pairs) * k * 3;
  ev.mse = se / values;
  ev.mean_mse = se_mean / values;
  ev.zero_mse = se_zero / values;
  return ev;
}

double objectiveLoss(const std::string& state_path, const std::string& data_dir, int batches, std::uint64_t seed,
                     int threads) {
  if (batches < 1) throw std::runtime_error("objectiveLoss: batches must be at least 1");
  torch::serialize::InputArchive ar;
  const RunSettings cfg = readStateSettings(ar, state_path);
  ClipSet data = loadClips(data_dir, cfg.objective, cfg.mark, cfg.size);
  if (data.keypoints != cfg.keypoints || data.verbs != cfg.verbs)
    throw std::runtime_error("clip dataset " + data_dir + " does not match the keypoints/verbs of " + state_path);
  setCpuThreads(threads);
  Trainer trainer(cfg, std::move(data));
  std::vector<float> losses;
  trainer.load(ar, losses, state_path);
  try {
    return trainer.evalLoss(batches, seed);
  } catch (const c10::Error& e) {
    throw std::runtime_error("evaluating " + state_path + " on " + data_dir + ": " + firstLine(e.what()));
  }
}

std::vector<float> predictMotion(const std::string& state_path, const std::uint8_t* frames, int count, int height,
                                 int width, int threads) {
  if (count < 2) throw std::runtime_error("predictMotion needs at least two frames");
  ClipSet empty;
  MotionModel m = loadMotionModel(state_path, threads, std::move(empty));
  torch::NoGradGuard no_grad;
  const std::vector<std::uint8_t> rgb(frames, frames + static_cast<std::size_t>(count) * height * width * 3);
  const torch::Tensor q = m.trainer->net()->backbone->forward(normalize(toSquare(rgb, count, height, width, m.config.size)));
  const torch::Tensor pred =
      m.trainer->net()->head->forward(torch::cat({q.slice(0, 0, count - 1), q.slice(0, 1)}, 1)).contiguous();
  return {pred.data_ptr<float>(), pred.data_ptr<float>() + pred.numel()};
}

}  // namespace mb
