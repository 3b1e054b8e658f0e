#pragma once
// Command-line helpers shared by the bench subcommands.

#include "envs/renderer/view.h"

#include <CLI/CLI.hpp>
#include <string>

namespace mb::bench {

/// The options every rendering command takes: --view, --mark, --size.
struct ViewOptions {
  std::string view = "full";
  bool mark = false;
  int size = 224;

  /// Adds --view, --mark and --size to `command`.
  void addTo(CLI::App& command);
  /// Validates (throws std::invalid_argument naming the bad value) and builds RenderOptions.
  RenderOptions renderOptions() const;
};

/// Image sizes accepted by --size.
constexpr int kMinImageSize = 8;
constexpr int kMaxImageSize = 4096;

/// Throws std::invalid_argument unless `id` is a registered task (message lists the known ids).
void requireTask(const std::string& id);

/// "metaworld/drawer-close" -> "metaworld_drawer-close".
std::string fileStem(const std::string& task_id);

/// The subcommand `name` of `parent`, created with `description` if it does not exist yet
/// (lets several files add subcommands under one group such as `bench perf`).
CLI::App* subcommandGroup(CLI::App& parent, const std::string& name, const std::string& description);

/// Sets LP_NUM_THREADS (llvmpipe's rasterizer threads) unless `keep_existing` and it is set.
/// Takes effect only before the first OSMesa context of the process. Returns the value in force.
std::string setRendererThreads(int threads, bool keep_existing = false);

}  // namespace mb::bench
