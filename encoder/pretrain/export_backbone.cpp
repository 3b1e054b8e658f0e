#include "encoder/pretrain/export_backbone.h"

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
  const std::string tmp = path + ".export.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("write error on " + tmp);
  }
  EncoderOptions o;
  o.threads = threads;
  o.input_size = size;
  try {
    const auto encoder = makeEncoder("motion=" + tmp, o);
    saveEncoderCheckpoint(*encoder, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::remove(tmp.c_str());
}

}  // namespace mb::pretraining
