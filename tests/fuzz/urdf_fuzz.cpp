// libFuzzer target: loadUrdf (urdfdom + the loader's checks) on an arbitrary file.
// A parser may only reject its input with std::exception; anything else is a finding.

#include "envs/physics/urdf_loader.h"
#include "tests/fuzz/fuzz_input.h"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = mb::fuzz::writeInput(data, size, "robot.urdf");
  try {
    mb::loadUrdf(path, (size & 1) != 0);
  } catch (const std::exception&) {
  }
  return 0;
}
