#pragma once
// Import of published encoder checkpoints (torch.save zip files) into torchvision-named ResNet
// state dicts. Includes libtorch.

#include "encoder/resnet.h"

#include <map>
#include <string>

namespace mb {

/// The checkpoint layouts makeEncoder reads (see encoder.h for the structure of each).
enum class CheckpointFormat { imagenet, r3m, vip, mocov2, vicreg, motion };

/// Parses "imagenet", "r3m", "vip", "mocov2", "vicreg" or "motion"; throws std::invalid_argument else.
CheckpointFormat parseCheckpointFormat(const std::string& name);
/// The spec name of a format ("imagenet", ...).
std::string to_string(CheckpointFormat f);

/// A checkpoint reduced to what the encoder needs.
struct ImportedCheckpoint {
  ResNetArch arch;
  /// Backbone tensors by torchvision name (conv1.weight, layer1.0.bn1.running_mean, ...), fp32.
  std::map<std::string, torch::Tensor> backbone;
  /// VIP's Linear(2048, 1024): weight out x in and bias out; undefined for other formats.
  torch::Tensor head_weight, head_bias;
  /// Input size stored in a project checkpoint; 0 when the file has none.
  int input_size = 0;
};

/// Reads the torch.save file (zip format) `path` as `format` and maps it to torchvision names: wrapper keys ('r3m', 'vip',
/// 'state_dict') are unwrapped, `module.` prefixes stripped, MoCo's encoder_q selected and the
/// documented extra heads dropped. The zip structure and every record's CRC-32 are checked first and
/// the pickle is read by a bounds-checked reader of its own (libtorch 1.13's cannot read Python
/// state_dicts), so a truncated, corrupt or foreign file is a std::runtime_error naming the file;
/// so are missing wrapper keys and non-tensor values.
ImportedCheckpoint importCheckpoint(const std::string& path, CheckpointFormat format);

}  // namespace mb
