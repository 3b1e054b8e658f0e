#pragma once
// The last stage of `bench run`: a run's record from its plan, its training and its evaluations.

#include "bench/pipeline/demo_set.h"
#include "bench/pipeline/evaluate.h"
#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_config.h"
#include "bench/pipeline/run_record.h"
#include "policy/bc_policy.h"

#include <vector>

namespace mb::bench {

/// The record of run `run` of `cell` on `task`: the config's view, marker, ablation, head and
/// settings hash; the evaluation that counts (bestEvaluation: "best-over-training" when the config
/// evaluates during training, else the one "final" evaluation) and every evaluation's successes;
/// the training's steps and losses; the seeds of the first and last demonstration used.
RunRecord makeRecord(const RunConfig& config, const PlannedTask& task, const Cell& cell, const PlannedRun& run,
                     const std::vector<Evaluation>& evaluations, const policy::TrainStats& training,
                     const DemoSet& demos);

}  // namespace mb::bench
