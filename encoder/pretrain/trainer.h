#pragma once
// One pretraining run in memory: its clips, networks, optimizer (Adam, SGD with momentum, or LARS
// over it), objective and random stream; a step, the loss of a saved state, and the resumable
// state file (OUT.state: weights, optimizer, step, RNG, losses, settings).
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/objective.h"

#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mb::pretraining {

/// The first line of a libtorch error (they carry a C++ backtrace).
std::string firstLine(const std::string& s);

/// Opens the state file at `path` into `ar` and reads its run settings; throws std::runtime_error
/// naming the file when it is missing or not a state file.
RunSettings readStateSettings(torch::serialize::InputArchive& ar, const std::string& path);

/// A run: networks built from the settings' seed, the run's RNG seeded from it.
class Trainer {
 public:
  Trainer(const RunSettings& c, ClipSet clips);

  /// One optimizer step on a fresh batch; returns its loss.
  float step();
  /// Mean loss over `batches` batches drawn with `seed`; weights, buffers and the run's RNG are
  /// left as they were (BatchNorm running statistics are restored afterwards).
  double evalLoss(int batches, std::uint64_t seed);
  /// Writes the resumable state (through `path`.tmp and a rename).
  void save(const std::string& path, int step, const std::vector<float>& losses);
  /// Restores weights, optimizer, RNG and losses from `ar` (opened from `path`); returns the step.
  int load(torch::serialize::InputArchive& ar, std::vector<float>& losses, const std::string& path);

  Net& net() { return net_; }
  const ClipSet& clips() const { return clips_; }

 private:
  // The objective's loss on a freshly sampled batch (training mode BatchNorm).
  torch::Tensor loss();
  // LARS (You et al. 2017, as VICReg uses it): rescales the weight tensors' gradients.
  void larsGradients();

  RunSettings c_;
  ClipSet clips_;
  Net net_;
  AugSpec aug_;
  std::unique_ptr<PretrainObjective> objective_;
  std::mt19937_64 rng_;
  std::unique_ptr<torch::optim::Optimizer> opt_;
  bool evaluating_ = false;
};

}  // namespace mb::pretraining
