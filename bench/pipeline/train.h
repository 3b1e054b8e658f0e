#pragma once
// The fourth stage of `bench run`: the BC heads of a cell, one per run, built from the config and
// trained together on the first `demos` demonstrations of each run (policy::trainTogether: each
// head's weights are those it would have trained alone).

#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_config.h"
#include "policy/bc_policy.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace mb::bench {

/// The head of one run of a cell: the config's head, learning rate, batch, threads and the suite's
/// training steps, seeded with the run's seed; the state policy standardizes its inputs.
policy::PolicyConfig headConfig(const RunConfig& config, const TaskInfo& info, const Cell& cell,
                                const PlannedRun& run, int64_t input_dim, int64_t action_dim);

/// The untrained heads of every run of `cell`, in run order.
std::vector<std::unique_ptr<policy::BcPolicy>> makeHeads(const RunConfig& config, const TaskInfo& info,
                                                         const Cell& cell, int64_t input_dim, int64_t action_dim);

/// Trains heads[i] on the first cell.runs[i].demos of `inputs`, all together. When `eval_every`
/// > 0, `on_eval(step)` is called every eval_every steps and at the end (it may run the heads).
std::vector<policy::TrainStats> trainHeads(const std::vector<std::unique_ptr<policy::BcPolicy>>& heads,
                                           const Cell& cell, const std::vector<policy::DemoData>& inputs,
                                           int64_t eval_every, const std::function<void(int64_t)>& on_eval);

}  // namespace mb::bench
