#pragma once
// The clips a pretraining run samples from: every clip of a dataset loaded as square uint8
// frames with its hand points, contact frames and verb, and the ImageNet normalization of batches.
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/pretrain.h"

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

namespace mb::pretraining {

/// One clip in memory.
struct LoadedClip {
  std::string id;
  torch::Tensor frames;      ///< N x 3 x S x S uint8 (hand removed when the dataset has it)
  torch::Tensor points;      ///< N x K x 3 float, m, camera frame (NaN without a hand)
  std::vector<int> contact;  ///< indices of contact frames
  int verb = 0;              ///< verb class
  int count = 0;             ///< N
};

/// A dataset's clips and which of them the objective can sample from.
struct ClipSet {
  std::vector<LoadedClip> clips;
  std::vector<int> usable;  ///< clips the objective can sample from
  int keypoints = 0, verbs = 0;
};

/// N x H x W x 3 uint8 -> N x 3 x S x S uint8 (area filter when shrinking, bilinear when growing).
torch::Tensor toSquare(const std::vector<std::uint8_t>& rgb, int n, int h, int w, int size);

/// Loads every clip of the dataset in `dir` at `size` px (red discs at the projected hand points
/// with `mark`); a clip is usable when it has what `objective` samples (motion: two contact frames,
/// vip: two frames, r3m: three, else one). Throws std::runtime_error naming the dataset or clip
/// when there is no dataset, no clip, a verb out of range or no usable clip.
ClipSet loadClips(const std::string& dir, Objective objective, bool mark, int size);

/// uint8 N x 3 x S x S -> float, ImageNet-normalized.
torch::Tensor normalize(const torch::Tensor& u8);
/// float N x 3 x S x S in [0, 1] -> ImageNet-normalized.
torch::Tensor normalizeFloat(const torch::Tensor& x01);

}  // namespace mb::pretraining
