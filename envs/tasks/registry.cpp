#include "envs/tasks/registry.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mb {

namespace {

using Factory = std::function<std::unique_ptr<Task>()>;

// Built on first use, so that registrations in any translation unit's static initializers see it.
std::map<std::string, Factory>& factories() {
  static std::map<std::string, Factory> table;
  return table;
}

std::string knownIds() {
  std::string s;
  for (const auto& id : taskIds()) s += (s.empty() ? "" : ", ") + id;
  return s;
}

}  // namespace

TaskRegistration::TaskRegistration(const std::string& id, std::function<std::unique_ptr<Task>()> make) {
  if (!factories().emplace(id, std::move(make)).second) {
    std::fprintf(stderr, "task id '%s' is registered twice\n", id.c_str());
    std::abort();
  }
}

std::unique_ptr<Task> makeTask(const std::string& id) {
  auto it = factories().find(id);
  if (it == factories().end()) throw std::invalid_argument("unknown task id '" + id + "' (known: " + knownIds() + ")");
  return it->second();
}

std::vector<std::string> taskIds() {
  std::vector<std::string> ids;
  for (const auto& [id, f] : factories()) ids.push_back(id);
  return ids;
}

std::vector<std::string> selectTasks(const std::string& selection) {
  const std::vector<std::string> all = taskIds();
  std::vector<std::string> out;
  auto add = [&out](const std::string& id) {
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  std::stringstream ss(selection);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    if (item == "all") {
      for (const auto& id : all) add(id);
      continue;
    }
    bool suite = false;
    for (const auto& id : all)
      if (id.rfind(item + "/", 0) == 0) {
        add(id);
        suite = true;
      }
    if (suite) continue;
    if (!factories().count(item)) throw std::invalid_argument("unknown task id '" + item + "' (known: " + knownIds() + ")");
    add(item);
  }
  if (out.empty()) throw std::invalid_argument("no tasks selected by '" + selection + "'");
  return out;
}

}  // namespace mb
