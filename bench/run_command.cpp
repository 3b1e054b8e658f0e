// `bench run`: the benchmark sweep (demos -> features -> BC training -> evaluation -> records).

#include "bench/cli/launch_cli.h"
#include "bench/command.h"
#include "bench/launch/launch_plan.h"
#include "bench/launch/local_launcher.h"
#include "bench/launch/slurm_launcher.h"
#include "bench/pipeline/run_config.h"
#include "bench/pipeline/sweep.h"
#include "encoder/encoder.h"

#include <cstdio>
#include <memory>

namespace mb::bench {
namespace {

struct RunArgs {
  std::string tasks, encoders, demos, view, config, out, cache;
  int seeds = 0;
  bool mark = false, temporal = false;
  std::vector<std::string> sets;
  int cell = -1;
  LaunchOptions launch;
};

void launchSlurmAndPrint(const RunConfig& config, const RunArgs& a) {
  const SlurmLaunchSummary s = launchSlurm(config, a.out, a.launch);
  if (!s.active.empty())
    std::printf("bench run: cells %s are still queued or running in an earlier job; not submitted again\n",
                indexList(s.active).c_str());
  if (s.job_id.empty()) {
    std::printf("bench run: nothing to submit: %s\n",
                s.active.empty() ? "every cell is done" : "every unfinished cell is queued or running");
    return;
  }
  std::printf("bench run: submitted job %s: %zu of %d cells (array %s); bench status %s\n", s.job_id.c_str(),
              s.cells.size(), s.total_cells, indexList(s.cells).c_str(), a.out.c_str());
}

void run(const RunArgs& a, CLI::App& cmd) {
  std::vector<std::pair<std::string, std::string>> overrides;
  auto given = [&](const char* flag) { return cmd.count(flag) > 0; };
  if (given("--tasks")) overrides.emplace_back("tasks", a.tasks);
  if (given("--encoder")) overrides.emplace_back("encoders", a.encoders);
  if (given("--demos")) overrides.emplace_back("demos", a.demos);
  if (given("--seeds")) overrides.emplace_back("seeds", std::to_string(a.seeds));
  if (given("--view")) overrides.emplace_back("view", a.view);
  if (given("--mark")) overrides.emplace_back("mark", "true");
  if (given("--temporal")) overrides.emplace_back("temporal", "true");
  if (given("--cache")) overrides.emplace_back("cache", a.cache);
  for (const auto& s : a.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("command line: --set '" + s + "' is not KEY=VALUE");
    overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  a.launch.check(given("--jobs"));
  if (a.cell >= 0 && !a.launch.launcher.empty())
    throw std::invalid_argument("command line: --cell runs one cell in this process; it takes no --launcher");
  if (given("--cell") && a.cell < 0)
    throw std::invalid_argument("command line: --cell " + std::to_string(a.cell) + " is not 0 or more");
  const RunConfig config = loadRunConfig(resolveConfigPath(a.config), overrides);
  if (a.launch.launcher == "slurm") return launchSlurmAndPrint(config, a);
  if (a.launch.launcher == "local") {
    const LocalLaunchSummary s = launchLocal(config, a.out, a.launch);
    std::printf("bench run: %d runs, %d already done; %d of %d cells run, %d failed; records in %s/records\n", s.runs,
                s.skipped, s.launched, s.cells, s.failed, a.out.c_str());
    if (s.failed > 0)
      throw std::runtime_error(std::to_string(s.failed) + " cells failed (their logs: " + a.out +
                               "/logs); bench status " + a.out + " lists them");
    return;
  }
  const SweepSummary s = a.cell >= 0 ? runSweepCell(config, a.out, a.cell) : runSweep(config, a.out);
  std::printf("bench run: %d runs, %d done now, %d already done (skipped); records in %s/records\n", s.total, s.done,
              s.skipped, a.out.c_str());
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Train BC policies on frozen encoder features and evaluate them (a sweep)");
  cmd->add_option("--tasks", a->tasks, "comma-separated: all, suite names and task ids (config key tasks)");
  cmd->add_option("--encoder", a->encoders,
                  "encoder spec(s), comma-separated; 'state' = privileged-state policy (config key encoders):\n" +
                      encoderSpecHelp());
  cmd->add_option("--demos", a->demos, "numbers of demonstrations, e.g. 5,10,25 (config key demos)");
  cmd->add_option("--seeds", a->seeds, "independent runs per (encoder, task, demos) (config key seeds)");
  cmd->add_option("--view", a->view, "full or no-robot, in demos and evaluation (config key view)");
  cmd->add_flag("--mark", a->mark, "red end-effector marker in demos and evaluation (config key mark)");
  cmd->add_flag("--temporal,--temp", a->temporal,
                "+Temp, temporal frame stacking: the last 3 frame embeddings concatenated (config key temporal; "
                "--temp is its former name)");
  cmd->add_option("--config", a->config, "YAML config: a file, or a name under bench/configs (paper, quick, ci, ...)");
  cmd->add_option("--cache", a->cache, "demo and feature cache folder (default: RUN_DIR/../cache)");
  cmd->add_option("--set", a->sets, "KEY=VALUE override of any config key, e.g. train_steps.kitchen=2000 (repeatable)");
  cmd->add_option("--out", a->out, "run folder: config.yaml and records/")->required();
  cmd->add_option("--cell", a->cell,
                  "run cell K only (one encoder on one task, numbered as RUN_DIR/cells.json lists them), beside "
                  "processes running other cells (what a launcher starts)");
  addLaunchOptions(*cmd, a->launch);
  cmd->footer(
      "Defaults are the protocol's numbers (bench/configs/paper.yaml); the config file overrides them\n"
      "and command-line flags override the file. Existing records with the same settings are kept\n"
      "(resume); the resolved config is written to RUN_DIR/config.yaml. With --launcher the cells run as\n"
      "separate processes and RUN_DIR/cells.json lists them; `bench status RUN_DIR` shows where they stand.");
  cmd->callback([a, cmd]() { run(*a, *cmd); });
});

}  // namespace
}  // namespace mb::bench
