#include "bench/pipeline/train.h"

#include <map>
#include <stdexcept>

namespace mb::bench {

policy::PolicyConfig headConfig(const RunConfig& c, const TaskInfo& info, const Cell& cell, const PlannedRun& run,
                                int64_t input_dim, int64_t action_dim) {
  policy::PolicyConfig pc;
  pc.head = policy::parseHead(c.head);
  pc.input_dim = input_dim;
  pc.action_dim = action_dim;
  pc.standardize = cell.state();
  pc.lr = c.lr;
  pc.batch = c.batch;
  pc.steps = c.trainSteps(info.suite);
  pc.seed = static_cast<uint64_t>(run.seed);
  pc.threads = c.threads;
  return pc;
}

std::vector<std::unique_ptr<policy::BcPolicy>> makeHeads(const RunConfig& c, const TaskInfo& info, const Cell& cell,
                                                         int64_t input_dim, int64_t action_dim) {
  std::vector<std::unique_ptr<policy::BcPolicy>> heads;
  for (const PlannedRun& run : cell.runs)
    heads.push_back(std::make_unique<policy::BcPolicy>(headConfig(c, info, cell, run, input_dim, action_dim)));
  return heads;
}

std::vector<policy::TrainStats> trainHeads(const std::vector<std::unique_ptr<policy::BcPolicy>>& heads,
                                           const Cell& cell, const std::vector<policy::DemoData>& inputs,
                                           int64_t eval_every, const std::function<void(int64_t)>& on_eval) {
  if (heads.size() != cell.runs.size())
    throw std::invalid_argument("trainHeads: " + std::to_string(heads.size()) + " heads for " +
                                std::to_string(cell.runs.size()) + " runs");
  std::map<int, std::vector<policy::DemoData>> first_demos;  // demos -> the first `demos` inputs
  std::vector<policy::TrainJob> jobs;
  for (size_t i = 0; i < heads.size(); ++i) {
    const int demos = cell.runs[i].demos;
    if (demos < 1 || static_cast<size_t>(demos) > inputs.size())
      throw std::invalid_argument("trainHeads: a run of " + std::to_string(demos) + " demonstrations, " +
                                  std::to_string(inputs.size()) + " at hand");
    auto& first = first_demos[demos];
    if (first.empty()) first.assign(inputs.begin(), inputs.begin() + demos);
    jobs.push_back({heads[i].get(), &first});
  }
  return eval_every > 0 ? policy::trainTogether(jobs, on_eval, eval_every) : policy::trainTogether(jobs);
}

}  // namespace mb::bench
