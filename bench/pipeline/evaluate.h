#pragma once
// Closed-loop evaluation of a BC policy: several environments stepped side by side, the frames of
// all of them encoded in one batch per step, success by Task::episodeSuccess().

#include "encoder/encoder.h"
#include "envs/tasks/task.h"
#include "policy/bc_policy.h"
#include "policy/observation.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mb::bench {

/// What a policy is evaluated with.
struct EvalSetup {
  RenderOptions render;              ///< view, marker, image size of the observations
  Encoder* encoder = nullptr;        ///< frozen encoder; null for a privileged-state policy (no rendering)
  policy::ObservationSpec spec;      ///< how the input row is composed (must match training)
  /// Threads stepping (simulating and rendering) the envs between encoder batches; each env is
  /// stepped by one thread, so the outcome does not depend on this count.
  int sim_threads = 1;
  /// Called with every batch of frames before it is encoded (e.g. to time the encoder alone).
  std::function<void(const Images&)> on_batch;
};

/// Per-episode outcome, in seed order, and counts.
struct EvalResult {
  std::vector<uint64_t> seeds;
  std::vector<uint8_t> success;  ///< Task::episodeSuccess() at the episode's end
  int successes = 0;
  int64_t policy_steps = 0;      ///< over all episodes
  int64_t encoded_frames = 0;    ///< images through the encoder
  double encode_seconds = 0;     ///< wall time inside Encoder::encode (reporting only)
  double seconds = 0;            ///< wall time of the whole evaluation (reporting only)
  double rate() const { return success.empty() ? 0.0 : static_cast<double>(successes) / success.size(); }
};

/// How one observation's embedding is laid out: the task's cameras, each the encoder's embedding.
policy::CameraLayout cameraLayout(const Encoder& encoder, const TaskInfo& info);

/// The step embeddings (observations.size() x layout.embedDim()) of the observations of several
/// envs at one step: each camera's images of all of them encoded as one batch and placed by
/// cameraLayout. `on_batch` (if set) sees each batch first; `result` (if given) counts the frames
/// and the time inside Encoder::encode. Throws std::runtime_error naming the task and camera when
/// an observation lacks its image.
std::vector<float> stepEmbeddings(Encoder& encoder, const TaskInfo& info,
                                  const std::vector<const Observation*>& observations,
                                  const std::function<void(const Images&)>& on_batch = {},
                                  EvalResult* result = nullptr);

/// The policy inputs of envs evaluated side by side: each env's frame history takes the step
/// embedding of its observation every step (stepEmbeddings; the first of an episode fills it) and
/// composes the input row with the observation's object state and proprio (policy::FrameHistory),
/// the row training composes from the same step of a demonstration (features.h, demoInputs).
class EvalInputs {
 public:
  /// Inputs of `envs` envs (indices 0..envs-1) for `setup` on a task of `info`.
  EvalInputs(const EvalSetup& setup, const TaskInfo& info, size_t envs);
  /// The input rows (envs.size() x the spec's input length, row-major) of envs `envs[i]` at
  /// `observations[i]`, `fresh[i]` when that is its episode's first observation. `result`, if
  /// given, counts the encoded frames and the encoder's time.
  std::vector<float> rows(const std::vector<size_t>& envs, const std::vector<const Observation*>& observations,
                          const std::vector<bool>& fresh, EvalResult* result = nullptr);

 private:
  const EvalSetup& setup_;
  TaskInfo info_;
  bool visual_;
  int64_t embed_dim_;
  std::vector<policy::FrameHistory> history_;
};

/// The evaluation episode seeds of run `run_seed`: eval_seed + run_seed * 100000 + i, i < eval_episodes.
std::vector<uint64_t> evaluationSeeds(uint64_t eval_seed, int run_seed, int episodes);

/// One evaluation of a policy during or after training.
struct Evaluation {
  int64_t step = 0;   ///< training steps done when it was evaluated
  EvalResult result;  ///< its outcome
};

/// Index of the evaluation that counts: the last one, unless an earlier one has more successes
/// (the first of those). Throws std::invalid_argument when there is none.
size_t bestEvaluation(const std::vector<Evaluation>& evaluations);

/// Runs one episode per seed on the tasks in `envs` (all of one task id; an episode starts on the
/// first free env, in seed order). Each step renders every running env, encodes their frames as one
/// batch per camera, composes the inputs, runs the policy on them as one batch and steps each env.
/// The outcome depends only on the seeds, the policy, the setup (but not its thread count) and
/// envs.size().
/// `on_episode` (if given) is called after each finished episode.
EvalResult evaluatePolicy(std::vector<std::unique_ptr<Task>>& envs, const EvalSetup& setup,
                          const policy::BcPolicy& policy, const std::vector<uint64_t>& seeds,
                          const std::function<void()>& on_episode = {});

/// Copies the frames (CV_8UC3, all of one size) into one contiguous batch.
Images toImages(const std::vector<cv::Mat>& frames);

}  // namespace mb::bench
