// libFuzzer target: loadRunConfig (yaml-cpp + the run config's key checks) on an arbitrary file,
// then the resolved config's YAML and settings hash.

#include "bench/pipeline/run_config.h"
#include "tests/fuzz/fuzz_input.h"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = mb::fuzz::writeInput(data, size, "config.yaml");
  try {
    const mb::bench::RunConfig c = mb::bench::loadRunConfig(path, {});
    (void)c.toYaml();
    (void)c.settingsHash();
  } catch (const std::exception&) {
  }
  return 0;
}
