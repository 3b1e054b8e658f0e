#pragma once
// Tasks by id ("suite/name"). Each task file registers its own factory, so that adding a task
// touches only its own files and assets.

#include "envs/tasks/task.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mb {

/// Adds a task factory to the registry at static-initialization time. Construct one as a static
/// object in the task's .cpp file:
///   static const TaskRegistration kRegistration("suite/name", [] { return std::make_unique<T>(); });
/// Registering an id twice prints the id and aborts at program start.
struct TaskRegistration {
  TaskRegistration(const std::string& id, std::function<std::unique_ptr<Task>()> make);
};

/// Builds the task `id`; throws std::invalid_argument "unknown task id '...'" listing the known ids.
std::unique_ptr<Task> makeTask(const std::string& id);
/// Every registered id, sorted.
std::vector<std::string> taskIds();
/// Ids matching a selection: a comma-separated list of "all", suite names ("metaworld") and ids, in
/// the order given, each id once; throws std::invalid_argument naming an unknown item.
std::vector<std::string> selectTasks(const std::string& selection);

}  // namespace mb
