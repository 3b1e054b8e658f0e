// The `bench` command: every subcommand registers itself through CommandRegistration.

#include "bench/command.h"

#include <cstdlib>
#include <iostream>
#include <vector>

namespace mb::bench {

static std::vector<std::function<void(CLI::App&)>>& registry() {
  static std::vector<std::function<void(CLI::App&)>> adders;
  return adders;
}

CommandRegistration::CommandRegistration(std::function<void(CLI::App&)> add) { registry().push_back(std::move(add)); }

}  // namespace mb::bench

int main(int argc, char** argv) {
  // GNU OpenMP (libtorch's threads) spins between parallel regions unless told otherwise; on a
  // machine whose cores are shared that spinning took the work's time (docs/encoders.md). It reads
  // the variable when it is loaded, before main, so this reaches the bench processes this one starts
  // (the local launcher's cells); tools/run-default and tools/test export it for the first.
  ::setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  CLI::App app{"bench: a benchmark of frozen visual encoders for robot manipulation"};
  app.require_subcommand(1);
  for (auto& add : mb::bench::registry()) add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
