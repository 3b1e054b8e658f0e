#include "policy/observation.h"

#include <algorithm>
#include <stdexcept>

namespace mb::policy {

void CameraLayout::place(int64_t camera, const float* camera_rows, int64_t rows, float* steps) const {
  if (camera < 0 || camera >= cameras)
    throw std::out_of_range("camera layout: camera " + std::to_string(camera) + " of " + std::to_string(cameras));
  const int64_t dim = embedDim();
  for (int64_t t = 0; t < rows; ++t)
    std::copy(camera_rows + t * per_camera, camera_rows + (t + 1) * per_camera, steps + t * dim + camera * per_camera);
}

int64_t ObservationSpec::inputDim(int64_t embed_dim, int64_t state_dim, int64_t proprio_dim) const {
  return frames * embed_dim + (object_state ? state_dim : 0) + (proprio ? proprio_dim : 0);
}

void ObservationSpec::validate() const {
  if (frames < 0) throw std::invalid_argument("observation: frames must be >= 0, got " + std::to_string(frames));
  if (frames == 0 && !object_state && !proprio) throw std::invalid_argument("observation: the input row is empty");
}

namespace {
void appendTail(const ObservationSpec& spec, const float* state, int64_t state_dim, const float* proprio,
                int64_t proprio_dim, float* out) {
  if (spec.object_state) out = std::copy(state, state + state_dim, out);
  if (spec.proprio) std::copy(proprio, proprio + proprio_dim, out);
}
}  // namespace

std::vector<float> composeEpisode(const ObservationSpec& spec, int64_t steps, const float* embeddings,
                                  int64_t embed_dim, const float* state, int64_t state_dim, const float* proprio,
                                  int64_t proprio_dim) {
  spec.validate();
  const int64_t dim = spec.inputDim(embed_dim, state_dim, proprio_dim);
  std::vector<float> rows(static_cast<size_t>(steps * dim));
  for (int64_t t = 0; t < steps; ++t) {
    float* out = rows.data() + t * dim;
    for (int j = 0; j < spec.frames; ++j) {
      const int64_t src = std::max<int64_t>(t - spec.frames + 1 + j, 0);
      out = std::copy(embeddings + src * embed_dim, embeddings + (src + 1) * embed_dim, out);
    }
    appendTail(spec, state ? state + t * state_dim : nullptr, state_dim, proprio ? proprio + t * proprio_dim : nullptr,
               proprio_dim, out);
  }
  return rows;
}

FrameHistory::FrameHistory(const ObservationSpec& spec, int64_t embed_dim) : spec_(spec), embed_dim_(embed_dim) {
  spec_.validate();
  frames_.assign(static_cast<size_t>(spec_.frames), std::vector<float>(static_cast<size_t>(embed_dim)));
}

void FrameHistory::reset(const float* embedding) {
  for (auto& f : frames_) std::copy(embedding, embedding + embed_dim_, f.begin());
}

void FrameHistory::push(const float* embedding) {
  if (frames_.empty()) return;
  std::rotate(frames_.begin(), frames_.begin() + 1, frames_.end());
  std::copy(embedding, embedding + embed_dim_, frames_.back().begin());
}

void FrameHistory::compose(const float* state, int64_t state_dim, const float* proprio, int64_t proprio_dim,
                           float* row) const {
  for (const auto& f : frames_) row = std::copy(f.begin(), f.end(), row);
  appendTail(spec_, state, state_dim, proprio, proprio_dim, row);
}

}  // namespace mb::policy
