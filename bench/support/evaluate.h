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

/// Embedding length of one observation: the encoder's embedding times the task's cameras.
int64_t observationEmbedDim(const Encoder& encoder, const TaskInfo& info);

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
