// libFuzzer target: DemoReader (HDF5 demonstration file) on an arbitrary file: open, then read
// every episode in full.

#include "bench/demos/demo_file.h"
#include "tests/fuzz/fuzz_input.h"

#include <H5Cpp.h>

#include <exception>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5::Exception::dontPrint();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = mb::fuzz::writeInput(data, size, "demos.hdf5");
  try {
    const mb::bench::DemoReader reader(path);
    for (int k = 0; k < reader.numEpisodes(); ++k) {
      (void)reader.episode(k);
      (void)reader.actions(k);
      for (const std::string& camera : reader.cameras()) (void)reader.images(k, camera);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
