#pragma once
// Tasks by id ("suite/name").

#include "envs/tasks/task.h"

#include <memory>
#include <string>
#include <vector>

namespace mb {

/// Builds the task `id`; throws std::invalid_argument "unknown task id '...'" listing the known ids.
std::unique_ptr<Task> makeTask(const std::string& id);
/// Every registered id, sorted.
std::vector<std::string> taskIds();
/// Ids matching a selection: "all", a suite name ("metaworld"), or a comma-separated list of ids.
std::vector<std::string> selectTasks(const std::string& selection);

}  // namespace mb
