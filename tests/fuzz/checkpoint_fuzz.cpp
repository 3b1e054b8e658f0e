// libFuzzer target: importCheckpoint (the zip directory, the unpickler and the checks of each
// layout) on an arbitrary file; the input's last byte picks the layout read. Links libtorch.

#include "encoder/checkpoint.h"
#include "tests/fuzz/fuzz_input.h"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const mb::CheckpointFormat formats[] = {mb::CheckpointFormat::imagenet, mb::CheckpointFormat::r3m,
                                                 mb::CheckpointFormat::vip,      mb::CheckpointFormat::mocov2,
                                                 mb::CheckpointFormat::vicreg,   mb::CheckpointFormat::motion};
  const std::string path = mb::fuzz::writeInput(data, size, "checkpoint.pt");
  try {
    (void)mb::importCheckpoint(path, formats[size ? data[size - 1] % 6 : 0]);
  } catch (const std::exception&) {
  }
  return 0;
}
