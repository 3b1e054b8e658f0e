#include "bench/cli/options.h"

#include "envs/tasks/registry.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace mb::bench {

void ViewOptions::addTo(CLI::App& command) {
  command.add_option("--view", view, "view: full (everything) or no-robot (robot hidden, end effectors kept)")
      ->capture_default_str();
  command.add_flag("--mark", mark, "draw the red marker disk over the end effector(s)");
  command.add_option("--size", size,
                     "image width and height in pixels (" + std::to_string(kMinImageSize) + ".." +
                         std::to_string(kMaxImageSize) + ")")
      ->capture_default_str();
}

RenderOptions ViewOptions::renderOptions() const {
  RenderOptions options;
  options.view = parseView(view);  // throws std::invalid_argument naming the value
  options.marker = mark;
  if (size < kMinImageSize || size > kMaxImageSize)
    throw std::invalid_argument("bad image size " + std::to_string(size) + ": --size must be in " +
                                std::to_string(kMinImageSize) + ".." + std::to_string(kMaxImageSize));
  options.width = options.height = size;
  return options;
}

void requireTask(const std::string& id) {
  std::vector<std::string> ids = taskIds();
  if (std::find(ids.begin(), ids.end(), id) != ids.end()) return;
  std::string known;
  for (const auto& k : ids) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument("unknown task id '" + id + "' (known: " + (known.empty() ? "none registered" : known) + ")");
}

std::string fileStem(const std::string& task_id) {
  std::string s = task_id;
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

CLI::App* subcommandGroup(CLI::App& parent, const std::string& name, const std::string& description) {
  try {
    return parent.get_subcommand(name);
  } catch (const CLI::OptionNotFound&) {
    CLI::App* group = parent.add_subcommand(name, description);
    group->require_subcommand(1);
    return group;
  }
}

std::string setRendererThreads(int threads, bool keep_existing) {
  const char* current = std::getenv("LP_NUM_THREADS");
  if (keep_existing && current && *current) return current;
  const std::string value = std::to_string(threads);
  setenv("LP_NUM_THREADS", value.c_str(), 1);
  return value;
}

}  // namespace mb::bench
