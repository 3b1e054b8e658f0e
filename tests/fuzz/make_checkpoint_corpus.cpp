// Writes the seeds of tests/fuzz/corpus/checkpoint/ with libtorch's own writer (torch::pickle_save
// in a torch.save zip, as bench pretrain does): two tensors of a state dict.
// Usage: fuzz_make_checkpoint_corpus CORPUS_DIR

#include "encoder/resnet.h"

#include <torch/serialize.h>

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_checkpoint_corpus CORPUS_DIR\n";
    return 2;
  }
  const std::filesystem::path dir = std::filesystem::path(argv[1]) / "checkpoint";
  std::filesystem::create_directories(dir);
  c10::Dict<std::string, torch::Tensor> sd;
  sd.insert("conv1.weight", torch::full({2, 3, 1, 1}, 0.5));
  sd.insert("bn1.running_mean", torch::zeros({2}));
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(sd));
  std::ofstream(dir / "small_state_dict.pt", std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return 0;
}
