#pragma once
// The settings of a `bench run` sweep: defaults (the protocol's numbers), then a YAML file, then
// command-line overrides; every key is checked, and a bad key or value is an error naming it.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mb::bench {

/// One sweep: which (encoder, task, demos, seed) runs, and how each is trained and evaluated.
struct RunConfig {
  // What runs (the sweep's axes; they do not change a run's result).
  std::string tasks = "all";                          ///< "all", a suite or comma-separated ids
  std::vector<std::string> encoders = {"resnet18:random"};  ///< encoder specs; "state" = privileged state
  std::vector<int> demos = {5, 10, 25, 50};           ///< numbers of demonstrations (capped per suite by max_demos)
  int seeds = 4;                                      ///< runs 0..seeds-1 per (encoder, task, demos)
  std::string cache;                                  ///< demo/feature cache folder ("" = <out>/../cache)
  // How each run goes (hashed into every record; changing them invalidates a run folder).
  std::string view = "full";                          ///< "full" or "no-robot", demos and evaluation
  bool mark = false;                                  ///< red end-effector marker in demos and evaluation
  bool temporal = false;                              ///< +Temp, temporal frame stacking: last 3 frame embeddings concatenated
  std::string ablation;                               ///< label in records and tables ("" = derived: temp, mark or full)
  int image_size = 224;                               ///< rendered image side (px), demos and evaluation
  int encoder_input_size = 0;                         ///< network input side (0 = the encoder's default)
  std::string precision = "fp32";                     ///< encoder precision, fp32 or bf16
  int encoder_batch = 64;                             ///< images per encoder forward pass
  std::string head = "protocol";                      ///< policy head: protocol or r3m
  bool proprio = false;                               ///< append proprioception to visual inputs (r3m style)
  std::map<std::string, int64_t> train_steps = {{"metaworld", 55000}, {"robosuite", 55000}, {"kitchen", 110000}};
  std::map<std::string, int> max_demos = {{"metaworld", 25}, {"robosuite", 50}, {"kitchen", 25}};
  double lr = 1e-4;                                   ///< Adam learning rate
  int batch = 128;                                    ///< samples per gradient step
  int eval_episodes = 100;                            ///< evaluation episodes per run
  int eval_envs = 10;                                 ///< environments stepped side by side in evaluation
  /// 0: the trained policy is evaluated once, at the end. N > 0: it is also evaluated every N
  /// training steps and the run's success rate is the best of these (R3M's protocol).
  int64_t eval_every = 0;
  uint64_t demo_seed = 0;                             ///< seed of the first demonstration episode
  /// DART-style noise on the actions executed while recording demonstrations (standard deviation
  /// per action entry; the recorded action is the expert's): 0 = none (docs/validity.md).
  double demo_noise = 0;
  uint64_t eval_seed = 1000000;                       ///< run r evaluates on eval_seed + r * 100000 + i
  int threads = 1;                                    ///< threads over the BC heads of an encoder and task trained together (no effect on results)
  int encoder_threads = 2;                            ///< encoder threads
  int sim_threads = 2;                                ///< threads generating demonstrations and stepping evaluation envs
  bool save_policies = false;                         ///< keep each trained policy under <out>/policies

  /// The ablation label of records: `ablation` if set, else "temp" (temporal) / "mark" / "full".
  std::string ablationLabel() const;
  /// Training steps for a task of `suite`; throws std::invalid_argument naming train_steps.<suite>.
  int64_t trainSteps(const std::string& suite) const;
  /// Most demonstrations a task of `suite` offers; throws std::invalid_argument naming max_demos.<suite>.
  int maxDemos(const std::string& suite) const;
  /// The resolved config as YAML (every key).
  std::string toYaml() const;
  /// 16 hex digits over every key that changes a run's result (all but tasks, encoders, demos, seeds, cache, threads, sim_threads).
  std::string settingsHash() const;
};

/// The known keys, in output order.
const std::vector<std::string>& runConfigKeys();

/// Builds a config: defaults, then the YAML file `path` (if not empty), then each (key, YAML value)
/// of `overrides` in order (a key may be "train_steps.kitchen"). Throws std::invalid_argument
/// naming the file or "command line", the key and the bad value; unknown keys are errors.
RunConfig loadRunConfig(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides);

/// Finds a config given by name ("quick" -> <source>/bench/configs/quick.yaml) or path.
std::string resolveConfigPath(const std::string& name_or_path);

}  // namespace mb::bench
