#include "bench/pipeline/make_record.h"

namespace mb::bench {

RunRecord makeRecord(const RunConfig& c, const PlannedTask& task, const Cell& cell, const PlannedRun& run,
                     const std::vector<Evaluation>& evaluations, const policy::TrainStats& ts, const DemoSet& demos) {
  const size_t best = bestEvaluation(evaluations);
  const EvalResult& er = evaluations[best].result;
  RunRecord record;
  record.encoder = cell.encoder;
  record.task = task.id;
  record.suite = task.info.suite;
  record.view = c.view;
  record.marker = c.mark;
  record.temporal = c.temporal;
  record.ablation = c.ablationLabel();
  record.demos = run.demos;
  record.seed = run.seed;
  record.episodes = static_cast<int>(er.seeds.size());
  record.successes = er.successes;
  record.success_rate = er.rate();
  record.eval_seeds = {er.seeds.front(), er.seeds.back()};
  record.eval_policy_steps = er.policy_steps;
  record.selection = c.eval_every > 0 ? "best-over-training" : "final";
  for (const Evaluation& e : evaluations) record.successes_over_training.emplace_back(e.step, e.result.successes);
  record.selected_step = evaluations[best].step;
  record.demo_seeds = {demos.seeds.at(0), demos.seeds.at(static_cast<size_t>(run.demos - 1))};
  record.train_steps = ts.steps;
  record.train_loss_first = ts.first_loss;
  record.train_loss_final = ts.final_loss;
  record.head = c.head;
  record.settings = c.settingsHash();
  return record;
}

}  // namespace mb::bench
