#pragma once
// The interface every pretraining objective implements (one file each under objectives/), and
// what its loss sees: the run's settings, clips, networks, augmentation and random stream.
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/augment.h"
#include "encoder/pretrain/clip_set.h"
#include "encoder/pretrain/networks.h"
#include "encoder/pretrain/settings.h"

#include <torch/torch.h>

#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace mb::pretraining {

/// What an objective's loss works with. Sampling and augmentation draw from `rng` in the order the
/// loss asks, so a run is reproducible from its seed.
struct LossContext {
  const RunSettings& settings;
  const ClipSet& clips;
  Net& net;
  const AugSpec& aug;
  std::mt19937_64& rng;
  /// True when measuring a saved run's loss (objectiveLoss): running state (motion's target sum,
  /// MoCo's key encoder and queue) is left alone.
  bool evaluating = false;

  /// A uniform index in [0, n).
  int pick(int n);
  /// A uniform clip among the usable ones.
  const LoadedClip& pickClip();
  /// Two augmented views of `batch` random frames, each normalized.
  std::pair<torch::Tensor, torch::Tensor> twoViews();
  /// The frames of `per` indices per sample, augmented with one crop per sample, normalized;
  /// frame-major (all first frames, then all second ones, ...).
  torch::Tensor sampleFrames(const std::vector<std::pair<const LoadedClip*, std::vector<int>>>& samples, int per);
};

/// A pretraining objective: its loss on a freshly sampled batch, and what it does after each
/// optimizer step.
class PretrainObjective {
 public:
  virtual ~PretrainObjective() = default;
  /// The objective's loss on a batch sampled through `ctx` (BatchNorm in training mode).
  virtual torch::Tensor loss(LossContext& ctx) = 0;
  /// Called after every optimizer step of training (MoCo enqueues the step's keys).
  virtual void afterStep(Net& net) {}
};

/// The implementation of `objective`.
std::unique_ptr<PretrainObjective> makeObjective(Objective objective);

/// One per file of objectives/.
std::unique_ptr<PretrainObjective> makeMotionObjective();
std::unique_ptr<PretrainObjective> makeActionObjective();
std::unique_ptr<PretrainObjective> makeMocoV2Objective();
std::unique_ptr<PretrainObjective> makeVicregObjective();
std::unique_ptr<PretrainObjective> makeVipObjective();
std::unique_ptr<PretrainObjective> makeR3mObjective();

}  // namespace mb::pretraining
