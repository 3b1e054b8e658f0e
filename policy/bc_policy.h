#pragma once
// Behavioral cloning heads trained with MSE on expert actions: the protocol's head over frozen
// features, the R3M-style head, and the same machinery over privileged state. No libtorch here.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mb::policy {

/// Which network maps an input row to an action.
///  protocol: LayerNorm(d) -> 512 -> 256 -> 128 -> action, ReLU between, tanh out (the study's head)
///  r3m:      BatchNorm1d(d) -> 256 -> 256 -> action, ReLU between, tanh out (R3M's evaluation head)
enum class Head { protocol, r3m };

/// "protocol" or "r3m".
std::string to_string(Head h);
/// Parses "protocol" or "r3m"; throws std::invalid_argument naming the value otherwise.
Head parseHead(const std::string& s);

/// Everything that decides the trained weights (together with the data).
struct PolicyConfig {
  Head head = Head::protocol;
  int64_t input_dim = 0;
  int64_t action_dim = 0;
  /// Standardize each input feature with the training data's mean and std (kept with the weights;
  /// a std below 1e-3 counts as 1); used for privileged state, whose entries have unrelated scales.
  bool standardize = false;
  double lr = 1e-4;      ///< Adam learning rate
  int batch = 128;       ///< samples per gradient step
  int64_t steps = 55000; ///< gradient steps
  uint64_t seed = 0;     ///< weight initialization and sampling
  int threads = 1;       ///< threads over the heads trained together; initialization and act() use one
};

/// One demonstration: `steps` rows of inputs (input_dim floats each) and of expert actions.
struct DemoData {
  int64_t steps = 0;
  std::vector<float> inputs;   ///< steps x input_dim, row-major
  std::vector<float> actions;  ///< steps x action_dim, row-major
};

/// What training reports.
struct TrainStats {
  int64_t steps = 0;
  double first_loss = 0;  ///< mean MSE of the first min(100, steps) steps
  double final_loss = 0;  ///< mean MSE of the last min(100, steps) steps
};

class BcPolicy;

/// GFLOP of one training step of a head with `config`'s architecture and batch: the forward
/// pass's 2 x multiply-adds of every Linear layer, times 3 for the backward pass (gradients of
/// inputs and of weights).
double trainGflopPerStep(const PolicyConfig& config);

/// One head of a joint training: the policy to train and its demonstrations (borrowed, not owned).
struct TrainJob {
  BcPolicy* policy = nullptr;
  const std::vector<DemoData>* demos = nullptr;
};

/// Trains several policies at once, each exactly as BcPolicy::train would alone: its own seed
/// (sampling), data, standardization and Adam moments. The heads are spread over the config's
/// `threads` threads, each head running its forward pass, backward pass and Adam step on one
/// thread with a single-threaded BLAS, so a head's weights are bit-identical whether it trains
/// alone or beside others and whatever the thread count (tests/policy/policy_test.cpp checks).
/// The policies must share head, input_dim, action_dim, lr, batch, steps and threads; throws
/// std::invalid_argument otherwise, for a policy listed twice, or for the data errors of train().
/// `on_step(done)` is called every `every` steps and at the end; it may run the policies (act).
std::vector<TrainStats> trainTogether(const std::vector<TrainJob>& jobs,
                                      const std::function<void(int64_t)>& on_step = {}, int64_t every = 1000);

/// Largest difference, relative to the largest gradient of each parameter, between the gradients
/// of training's hand-written backward pass and libtorch autograd's, for a head of `config`
/// (weights perturbed from their initial values) on `rows` random input rows; a test hook.
double backwardCheck(const PolicyConfig& config, int64_t rows);

/// A BC policy: an MLP head with its own weights, trained on demonstrations, run on batches.
/// Training and inference are deterministic for the same config, data and thread count.
class BcPolicy {
 public:
  /// Builds the network with orthogonal weights (gain 1) and zero biases from `config.seed`.
  /// Throws std::invalid_argument for non-positive sizes, batch or steps, or a bad learning rate.
  explicit BcPolicy(const PolicyConfig& config);
  ~BcPolicy();
  BcPolicy(const BcPolicy&) = delete;
  BcPolicy& operator=(const BcPolicy&) = delete;

  /// Trains for config.steps Adam steps on MSE (trainTogether with this policy alone); each sample draws a demonstration uniformly, then a
  /// step uniformly within it (std::mt19937_64 seeded with config.seed). `on_step(done)` is called
  /// every `every` steps and at the end, if given; it may run the policy (act), training resumes in
  /// training mode after it. Throws std::invalid_argument for empty data, rows of the wrong size or
  /// `every` < 1.
  TrainStats train(const std::vector<DemoData>& demos, const std::function<void(int64_t)>& on_step = {},
                   int64_t every = 1000);
  /// Actions for `rows` input rows (rows x input_dim, row-major), each in [-1, 1]: rows x action_dim.
  std::vector<float> act(const float* inputs, int64_t rows) const;

  /// Writes the weights and the config to `path` (via `path`.tmp and rename), creating its folder.
  void save(const std::string& path) const;
  /// Reads a policy written by save(); throws std::runtime_error naming the file if it is missing,
  /// truncated or not a policy file.
  static std::unique_ptr<BcPolicy> load(const std::string& path);

  const PolicyConfig& config() const { return config_; }

 private:
  friend std::vector<TrainStats> trainTogether(const std::vector<TrainJob>&, const std::function<void(int64_t)>&,
                                               int64_t);
  struct Impl;
  PolicyConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mb::policy
