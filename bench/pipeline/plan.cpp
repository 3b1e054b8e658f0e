#include "bench/pipeline/plan.h"

#include "bench/pipeline/run_record.h"
#include "envs/tasks/registry.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace mb::bench {

int PlannedTask::maxDemos() const {
  return demo_counts.empty() ? 0 : *std::max_element(demo_counts.begin(), demo_counts.end());
}

std::vector<int> demoCounts(const RunConfig& c, const TaskInfo& info) {
  std::vector<int> v;
  for (int d : c.demos)
    if (d <= c.maxDemos(info.suite) && std::find(v.begin(), v.end(), d) == v.end()) v.push_back(d);
  return v;
}

namespace {

// True when the run's record exists with the sweep's settings (the run is done); a damaged record
// is reported and run again.
bool recordDone(const std::string& path, const std::string& settings) {
  if (!std::filesystem::exists(path)) return false;
  RunRecord old;
  try {
    old = readRecord(path);
  } catch (const std::exception& e) {
    std::cerr << "bench run: " << e.what() << "; running it again\n";
    return false;
  }
  if (old.settings != settings)
    throw std::runtime_error("record " + path + " was made with other settings (" + old.settings + ", now " +
                             settings + "): use another --out or the same config");
  return true;
}

}  // namespace

SweepPlan planSweep(const RunConfig& c, const std::string& out_dir) {
  const std::vector<std::string> ids = selectTasks(c.tasks);
  if (ids.empty()) throw std::invalid_argument("tasks '" + c.tasks + "' select no task");
  SweepPlan plan;
  // Task facts first: unknown suites fail before any work.
  for (const auto& id : ids) {
    PlannedTask t;
    t.id = id;
    t.info = makeTask(id)->info();
    c.trainSteps(t.info.suite);
    c.maxDemos(t.info.suite);
    plan.tasks.push_back(std::move(t));
  }
  // Counts above a suite's max_demos are skipped for that suite (the protocol's 50 demos are
  // RoboSuite's only); a task left with no count at all used to end as "0 runs", exit 0.
  for (PlannedTask& t : plan.tasks) {
    t.demo_counts = demoCounts(c, t.info);
    if (t.demo_counts.empty())
      throw std::invalid_argument("task " + t.id + ": every number of demonstrations asked for is above max_demos " +
                                  std::to_string(c.maxDemos(t.info.suite)) + " of suite '" + t.info.suite +
                                  "': lower --demos or raise max_demos");
  }
  const std::string ablation = c.ablationLabel();
  const std::string settings = c.settingsHash();
  for (PlannedTask& t : plan.tasks)
    for (const auto& enc : c.encoders) {
      Cell cell;
      cell.index = plan.cells++;
      cell.encoder = enc;
      for (int d : t.demo_counts)
        for (int r = 0; r < c.seeds; ++r) {
          ++plan.total;
          const std::string path = recordPath(out_dir, enc, t.id, c.view, ablation, d, r);
          if (recordDone(path, settings))
            ++plan.skipped;
          else
            cell.runs.push_back({d, r, path});
        }
      if (!cell.runs.empty()) t.cells.push_back(std::move(cell));
    }
  return plan;
}

}  // namespace mb::bench
