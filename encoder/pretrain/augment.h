#pragma once
// Augmentation of training batches (torch ops; parameters drawn from the run's std::mt19937_64):
// random resized crop, horizontal flip, color jitter and grayscale, per objective.
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/pretrain.h"

#include <torch/torch.h>

#include <random>

namespace mb::pretraining {

/// What augment() does; the defaults do nothing.
struct AugSpec {
  double scale_min = 1, scale_max = 1;  ///< random resized crop: range of the area fraction
  double flip = 0;                      ///< horizontal flip probability
  double jitter = 0;                    ///< color jitter probability
  double brightness = 0, contrast = 0, saturation = 0, hue = 0;  ///< jitter ranges
  double gray = 0;                      ///< grayscale probability
  /// True when augment() changes anything.
  bool any() const { return scale_min < 1 || flip > 0 || jitter > 0 || gray > 0; }
};

/// The augmentation of `objective` (docs/pretrain.md): none for motion, crops for action, VIP and
/// R3M, the full MoCo v2 and VICReg pipelines.
AugSpec augSpec(Objective objective);

/// x: B x 3 x S x S in [0, 1]. Consecutive groups of `group` images share their parameters (the
/// frames of one VIP/R3M sample get the same crop). Returns the augmented batch in [0, 1].
torch::Tensor augment(const torch::Tensor& x, const AugSpec& spec, std::mt19937_64& rng, int group = 1);

}  // namespace mb::pretraining
