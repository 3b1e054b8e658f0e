// The `bench` command: every subcommand registers itself through CommandRegistration.

#include "bench/command.h"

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
