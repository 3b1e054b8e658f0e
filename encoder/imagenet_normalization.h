#pragma once
// The input normalization of every encoder here: torchvision's ImageNet statistics.

#include <array>

namespace mb {

/// Per-channel mean of RGB pixel values scaled to [0, 1] (R, G, B), subtracted before the network.
inline constexpr std::array<float, 3> kImageNetMean{0.485f, 0.456f, 0.406f};
/// Per-channel standard deviation of RGB pixel values scaled to [0, 1], divided by after the mean.
inline constexpr std::array<float, 3> kImageNetStd{0.229f, 0.224f, 0.225f};

}  // namespace mb
