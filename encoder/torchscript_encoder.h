#pragma once
// Encoders of any architecture exported from Python as TorchScript (`torch.jit.trace` or
// `torch.jit.script`), run by libtorch's interpreter. This header does not include libtorch.

#include "encoder/encoder.h"

#include <memory>
#include <string>

namespace mb {

/// Loads the TorchScript module at `path` (the `torchscript=PATH[@N]` spec). Its forward takes a
/// float32 N x 3 x S x S tensor of RGB values in [0, 1] (S = options.input_size, 224 when 0) and
/// returns a (N, D) tensor; any normalization is the module's own. D is read from a forward pass on
/// a probe batch of two mid-grey images. Throws std::runtime_error naming the file and the shapes
/// when the file is not a TorchScript archive, the probe fails, or the output is not (2, D) with
/// D >= 1 or is not finite.
std::unique_ptr<Encoder> makeTorchScriptEncoder(const std::string& path, const EncoderOptions& options);

}  // namespace mb
