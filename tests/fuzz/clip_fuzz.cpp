// libFuzzer target: ClipDataset::read (HDF5 clip file) on an arbitrary clips/c.h5 in a dataset
// whose index (4 keypoints, verbs "open" and "close") is fixed.

#include "encoder/datasets/clip_dataset.h"
#include "tests/fuzz/fuzz_input.h"

#include <H5Cpp.h>

#include <exception>

namespace {
const char kIndex[] =
    R"({"format": "motionbench-clips", "version": 1, "keypoints": 4, "verbs": ["open", "close"], "clips": ["c"]})";
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5::Exception::dontPrint();
  mb::fuzz::writeInput(reinterpret_cast<const uint8_t*>(kIndex), sizeof(kIndex) - 1, "clips/dataset.json");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mb::fuzz::writeInput(data, size, "clips/clips/c.h5");
  try {
    const mb::ClipDataset dataset = mb::ClipDataset::open((mb::fuzz::scratchDir() / "clips").string());
    (void)dataset.read("c");
  } catch (const std::exception&) {
  }
  return 0;
}
