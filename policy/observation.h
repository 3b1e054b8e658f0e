#pragma once
// What a policy sees: how one step's embedding is laid out over the task's cameras, and how one
// input row is composed from frame embeddings, proprioception and privileged state, the same way
// for demonstrations (training) and rollouts (evaluation). This header does not include libtorch.

#include <cstdint>
#include <string>
#include <vector>

namespace mb::policy {

/// Where each camera's embedding sits in one step's embedding: the task's cameras in their order
/// (TaskInfo::cameras), each `per_camera` values long, camera c's at offset c * per_camera.
struct CameraLayout {
  int64_t cameras = 1;     ///< cameras rendered per step
  int64_t per_camera = 0;  ///< the encoder's embedding length

  /// Length of one step's embedding: cameras * per_camera.
  int64_t embedDim() const { return cameras * per_camera; }
  /// Copies the embeddings of camera `camera` for `rows` steps (rows x per_camera, row-major) to
  /// their place in those steps' embeddings `steps` (rows x embedDim(), row-major).
  /// Throws std::out_of_range unless 0 <= camera < cameras.
  void place(int64_t camera, const float* camera_rows, int64_t rows, float* steps) const;
};

/// The parts of a policy input row, in this order: `frames` frame embeddings (oldest first; the
/// first frame of an episode repeats while there is no earlier one), then the privileged object
/// state (when `object_state`), then proprioception (when `proprio`).
struct ObservationSpec {
  int frames = 1;             ///< 1 (current frame) or 3 (+Temp); 0 for a state-only policy
  bool object_state = false;  ///< append the task's privileged object state
  bool proprio = false;       ///< append proprioception (R3M-style head, state policy)

  /// Length of one input row for embeddings of `embed_dim` and the given state sizes.
  int64_t inputDim(int64_t embed_dim, int64_t state_dim, int64_t proprio_dim) const;
  /// Throws std::invalid_argument unless frames >= 0 and something is in the row.
  void validate() const;
};

/// Builds the T input rows of one demonstration: row t holds the embeddings of frames
/// max(t - frames + 1 + j, 0) for j = 0..frames-1, then state and proprio of step t.
/// `embeddings` is T x embed_dim, `state` T x state_dim, `proprio` T x proprio_dim (row-major);
/// parts the spec does not use may be empty. Returns T x inputDim(...) row-major.
std::vector<float> composeEpisode(const ObservationSpec& spec, int64_t steps, const float* embeddings,
                                  int64_t embed_dim, const float* state, int64_t state_dim, const float* proprio,
                                  int64_t proprio_dim);

/// The rolling input of one evaluation episode: push the embedding of each new observation
/// (reset fills the history with the first one), then write the input row.
class FrameHistory {
 public:
  FrameHistory(const ObservationSpec& spec, int64_t embed_dim);
  /// Starts an episode with its first observation's embedding (may be null when frames == 0).
  void reset(const float* embedding);
  /// Adds the embedding of the next observation, dropping the oldest.
  void push(const float* embedding);
  /// Writes the input row (inputDim floats) for the newest observation with its state and proprio.
  void compose(const float* state, int64_t state_dim, const float* proprio, int64_t proprio_dim, float* row) const;

 private:
  ObservationSpec spec_;
  int64_t embed_dim_;
  std::vector<std::vector<float>> frames_;  // oldest first
};

}  // namespace mb::policy
