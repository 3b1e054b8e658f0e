#pragma once
// The trained backbone of a pretraining run as a project encoder checkpoint (`motion=PATH`).
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/resnet.h"

#include <string>

namespace mb::pretraining {

/// Writes `backbone` to `path` through the registry: a temporary file in the project format is
/// loaded with makeEncoder("motion=...") (strict) and saved with saveEncoderCheckpoint, so what is
/// written is exactly what `motion=PATH` reads (input side `size`). Throws on I/O errors.
void exportBackbone(const ResNet& backbone, int size, int threads, const std::string& path);

}  // namespace mb::pretraining
