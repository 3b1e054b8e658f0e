#pragma once
// The networks of a pretraining run: the backbone and each objective's heads, queue and
// buffers as one module, so that one save/load covers them.
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/settings.h"
#include "encoder/resnet.h"

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace mb::pretraining {

/// Linear layers of `widths` (ReLU between, BatchNorm1d before each ReLU with `batchnorm`; the last
/// layer has a bias only with `last_bias`).
torch::nn::Sequential mlp(const std::vector<int64_t>& widths, bool batchnorm, bool last_bias);

/// Every module and buffer of a run: the backbone (random from the settings' seed) and, per
/// objective, motion's head and running target sum, action's classifier, MoCo's head, key encoder
/// and queue, VICReg's expander, VIP's projection (R3M trains the backbone alone).
struct NetImpl : torch::nn::Module {
  explicit NetImpl(const RunSettings& c);
  /// The parameters the optimizer updates: the backbone's, then the head's.
  std::vector<torch::Tensor> trainable();

  ResNet backbone{nullptr}, key_backbone{nullptr};
  torch::nn::Sequential head{nullptr}, key_head{nullptr};
  torch::Tensor queue, queue_ptr, target_sum, target_count;
};
TORCH_MODULE(Net);

/// Row-wise Euclidean norm with 1e-12 under the square root (finite gradient at 0).
torch::Tensor safeNorm(const torch::Tensor& x);

}  // namespace mb::pretraining
