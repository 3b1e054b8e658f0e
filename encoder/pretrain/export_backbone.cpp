#include "encoder/pretrain/export_backbone.h"

#include "common/temp_file.h"

#include "encoder/encoder.h"

#include <torch/torch.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace mb::pretraining {

void exportBackbone(const ResNet& backbone, int size, int threads, const std::string& path) {
  c10::Dict<std::string, torch::Tensor> tensors;
  for (const auto& [key, t] : namedTensors(*backbone)) tensors.insert(key, t.detach().to(torch::kCPU).contiguous().clone());
  c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
  root.insert("format", std::string("motionbench-encoder"));
  root.insert("version", static_cast<std::int64_t>(1));
  root.insert("arch", backbone->arch.name());
  root.insert("input_size", static_cast<std::int64_t>(size));
  root.insert("backbone", tensors);
  const std::vector<char> bytes = torch::pickle_save(root);
  TempFile exported(path, ".export");  // the backbone as written, read back below through makeEncoder
  if (!writeAll(exported.fd(), bytes.data(), bytes.size()) || !exported.closeFd())
    throw std::runtime_error("cannot write " + exported.path() + ": " + std::strerror(errno));
  const std::string& tmp = exported.path();
  EncoderOptions o;
  o.threads = threads;
  o.input_size = size;
  const auto encoder = makeEncoder("motion=" + tmp, o);
  saveEncoderCheckpoint(*encoder, path);  // `exported` is removed on return or on an exception
}

}  // namespace mb::pretraining
