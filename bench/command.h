#pragma once
// How a `bench` subcommand joins the command line: each command file registers itself once.

#include <CLI/CLI.hpp>
#include <functional>

namespace mb::bench {

/// Adds a subcommand to the `bench` app. Construct one as a static object in the command's file:
///   static CommandRegistration reg([](CLI::App& app) { auto* c = app.add_subcommand(...); ... });
/// The callback of each subcommand does the work and throws std::exception subclasses on errors;
/// main prints "bench: error: <what>" and exits with status 1.
struct CommandRegistration {
  explicit CommandRegistration(std::function<void(CLI::App&)> add);
};

}  // namespace mb::bench
