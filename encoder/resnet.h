#pragma once
// ResNet backbones in the libtorch C++ frontend with torchvision's parameter and buffer names
// (conv1, bn1, layer1..layer4 of blocks conv1..conv3/bn1..bn3/downsample.0/1; no fc). Includes
// libtorch: use it only from the few translation units that need tensors.

#include <torch/torch.h>

#include <map>
#include <string>
#include <vector>

namespace mb {

/// Depth and block layout of one torchvision ResNet: `blocks[i]` blocks in layer i+1, Bottleneck
/// blocks (expansion 4) when `bottleneck`, else BasicBlock.
struct ResNetArch {
  int depth = 50;
  bool bottleneck = true;
  std::vector<int> blocks{3, 4, 6, 3};
  /// Width of the pooled embedding: 512 * (bottleneck ? 4 : 1).
  std::int64_t featureDim() const { return bottleneck ? 2048 : 512; }
  /// "resnet18", "resnet34", "resnet50", ...
  std::string name() const { return "resnet" + std::to_string(depth); }
};

/// The torchvision architecture of depth 18, 34, 50, 101 or 152; throws std::invalid_argument else.
ResNetArch resnetArch(int depth);

/// One residual block (torchvision BasicBlock or Bottleneck, stride on the 3x3 conv).
struct ResNetBlockImpl : torch::nn::Module {
  ResNetBlockImpl(bool bottleneck, std::int64_t in_channels, std::int64_t planes, std::int64_t stride);
  /// x: N x C x H x W float -> N x C' x H/stride x W/stride.
  torch::Tensor forward(torch::Tensor x);

  bool bottleneck;
  std::int64_t stride;
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr}, bn2{nullptr}, bn3{nullptr};
  torch::nn::Sequential downsample{nullptr};
};
TORCH_MODULE(ResNetBlock);

/// A ResNet backbone ending in the global average pool (fc removed).
struct ResNetImpl : torch::nn::Module {
  explicit ResNetImpl(const ResNetArch& arch);
  /// x: N x 3 x H x W normalized float (any H, W >= 1) -> N x featureDim() pooled features.
  torch::Tensor forward(torch::Tensor x);
  /// Re-initializes like torchvision (Kaiming-normal fan-out convs, BN weight 1 / bias 0) from a
  /// generator seeded with `seed`, so the same seed gives the same weights on every run.
  void initRandom(std::uint64_t seed);

  ResNetArch arch;
  torch::nn::Conv2d conv1{nullptr};
  torch::nn::BatchNorm2d bn1{nullptr};
  std::vector<torch::nn::Sequential> layers;  // registered as layer1..layer4
};
TORCH_MODULE(ResNet);

/// Every parameter and buffer of `module` by its dotted torchvision name.
std::map<std::string, torch::Tensor> namedTensors(const torch::nn::Module& module);

/// Copies `state` into `module`, strictly: every key must exist with the same shape and every
/// parameter/buffer of the module must be given, except BatchNorm's `num_batches_tracked` (optional,
/// unused in inference; old torchvision files lack it). Errors name `source`, the key and the shapes.
void loadStrict(torch::nn::Module& module, const std::map<std::string, torch::Tensor>& state,
                 const std::string& source);

/// Infers the architecture from torchvision-named backbone keys (Bottleneck when
/// layer1.0.conv3.weight exists; depth from the block counts); throws naming `source` when the
/// keys are not a known ResNet.
ResNetArch inferResnetArch(const std::map<std::string, torch::Tensor>& state, const std::string& source);

}  // namespace mb
