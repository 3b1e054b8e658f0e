#pragma once
// A ResNet inference engine on oneDNN: BatchNorm folded into the convolutions, ReLU and the
// residual sum fused as post-ops, weights reordered once into the layouts oneDNN prefers (blocked,
// channels-last), fp32 or bf16 activations with fp32 accumulation. No libtorch.

#include "encoder/encoder.h"
#include "encoder/imagenet_normalization.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mb {

/// A convolution with its BatchNorm folded in: `weight` is out x in x kernel x kernel (OIHW,
/// row-major), `bias` has `out` values; the layer computes conv(x, weight) + bias.
struct FoldedConv {
  int in_channels = 0, out_channels = 0, kernel = 1, stride = 1, padding = 0;
  std::vector<float> weight, bias;
};

/// A residual block: `convs` in sequence with ReLU after each but the last, then
/// relu(last + shortcut), where shortcut is `downsample` of the block input when present, else the
/// block input itself.
struct FoldedBlock {
  std::vector<FoldedConv> convs;
  bool has_downsample = false;
  FoldedConv downsample;
};

/// A whole network: normalize (x / 255 - mean) / std, stem conv + ReLU, 3x3/2 max-pool (pad 1),
/// the blocks, global average pool, then an optional Linear head (head_weight head_out x
/// feature_dim, row-major; empty when there is none).
struct FoldedResNet {
  std::array<float, 3> mean = kImageNetMean, std = kImageNetStd;
  FoldedConv stem;
  std::vector<FoldedBlock> blocks;
  int feature_dim = 0;
  std::vector<float> head_weight, head_bias;
  int head_out = 0;
  /// Width of the output: head_out when there is a head, else feature_dim.
  int outputDim() const { return head_out > 0 ? head_out : feature_dim; }
};

/// Whether this build has the oneDNN engine (found at configure time).
bool onednnAvailable();

/// The instruction set oneDNN dispatches to on this CPU (e.g. "avx512_core_bf16"), or "none".
std::string onednnIsa();

/// Whether oneDNN runs bf16 convolutions on this CPU: natively (AVX512-BF16, AMX) or emulated
/// (AVX512 without BF16). On AVX2 and older it creates no bf16 primitives.
bool onednnBf16Available();

/// GFLOP/s of an n x n x n oneDNN matmul (fp32 or bf16 inputs, fp32 accumulation) on `threads`
/// threads over at least `min_seconds`; 0 when the build lacks oneDNN.
double onednnGemmGflops(Precision precision, int threads, int n = 2048, double min_seconds = 1.0);

/// Runs a FoldedResNet with oneDNN on the CPU; one compiled plan per (batch, height, width,
/// threads) seen (the last four are kept). Not thread-safe: use one instance per thread.
class OneDnnResNet {
 public:
  /// Compiles nothing yet; throws std::runtime_error when the build lacks oneDNN.
  OneDnnResNet(FoldedResNet net, Precision precision);
  ~OneDnnResNet();
  OneDnnResNet(const OneDnnResNet&) = delete;
  OneDnnResNet& operator=(const OneDnnResNet&) = delete;
  /// Embeds images (count x H x W x 3 uint8, already at the network's input size) into `out`,
  /// count x outputDim() floats, row-major, on `threads` OpenMP threads (set for the calling thread).
  void forward(const ImagesView& images, float* out, int threads);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mb
