// `bench tasks`: the registered tasks and their fixed facts.

#include "bench/command.h"
#include "envs/tasks/registry.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mb::bench {
namespace {

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : sep) + item;
  return s;
}

void listTasks(const std::string& selection) {
  std::vector<std::string> ids = selectTasks(selection);
  std::vector<std::vector<std::string>> rows = {{"id", "robot", "camera(s)", "horizon", "action repeat", "action size"}};
  std::vector<std::string> failures;
  for (const auto& id : ids) {
    try {
      std::unique_ptr<Task> task = makeTask(id);
      const TaskInfo& info = task->info();
      rows.push_back({info.id, info.robot, join(info.cameras, ","), std::to_string(info.horizon),
                      std::to_string(info.action_repeat), std::to_string(info.action_dim)});
    } catch (const std::exception& e) {
      rows.push_back({id, "?", "?", "?", "?", "?"});
      failures.push_back(id + ": " + e.what());
    }
  }
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  auto print = [&](const std::vector<std::string>& row) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c) {
      // Text columns left-aligned, numbers right-aligned.
      bool numeric = c >= 3;
      std::string pad(width[c] - row[c].size(), ' ');
      line += numeric ? pad + row[c] : row[c] + pad;
      if (c + 1 < row.size()) line += "  ";
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cout << line << "\n";
  };
  print(rows[0]);
  std::vector<std::string> rule;
  for (size_t w : width) rule.push_back(std::string(w, '-'));
  print(rule);
  for (size_t r = 1; r < rows.size(); ++r) print(rows[r]);
  std::cout << ids.size() << " task" << (ids.size() == 1 ? "" : "s") << "; horizon in env steps, action repeat in env steps per policy step\n";
  if (!failures.empty()) {
    std::cout.flush();
    for (const auto& f : failures) std::cerr << "bench: cannot build " << f << "\n";
    throw std::runtime_error(std::to_string(failures.size()) + " of " + std::to_string(ids.size()) +
                             " tasks could not be built");
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto* cmd = app.add_subcommand("tasks", "List the registered tasks: id, robot, cameras, horizon, action repeat, action size");
  auto selection = std::make_shared<std::string>("all");
  auto ids_only = std::make_shared<bool>(false);
  cmd->add_flag("--ids", *ids_only, "print only the selected ids, one per line (for scripts)");
  cmd->add_option("--tasks", *selection, "which tasks, comma-separated: all, suite names (metaworld, robosuite, kitchen) and task ids")
      ->capture_default_str();
  cmd->footer("Each task is built once to read its facts (no episode is run).");
  cmd->callback([selection, ids_only]() {
    if (*ids_only) {
      for (const auto& id : selectTasks(*selection)) std::cout << id << "\n";
      return;
    }
    listTasks(*selection);
  });
});

}  // namespace
}  // namespace mb::bench
