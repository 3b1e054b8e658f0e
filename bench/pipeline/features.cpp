#include "bench/pipeline/features.h"

#include "bench/pipeline/evaluate.h"

#include <stdexcept>

namespace mb::bench {

policy::ObservationSpec observationSpec(const RunConfig& c, bool state) {
  policy::ObservationSpec spec;
  if (state) {
    spec.frames = 0;
    spec.object_state = true;
    spec.proprio = true;
  } else {
    spec.frames = c.temporal ? 3 : 1;
    spec.proprio = c.proprio;
  }
  return spec;
}

std::vector<float> episodeEmbeddings(Encoder& encoder, FeatureCache* cache,
                                     const std::vector<Images>& frames_per_camera) {
  const policy::CameraLayout layout{static_cast<int64_t>(frames_per_camera.size()), encoder.embeddingSize()};
  const int64_t steps = frames_per_camera.empty() ? 0 : frames_per_camera[0].count;
  std::vector<float> rows(static_cast<size_t>(steps * layout.embedDim()), 0.f);
  for (size_t cam = 0; cam < frames_per_camera.size(); ++cam) {
    const Images& im = frames_per_camera[cam];
    if (im.count != steps)
      throw std::invalid_argument("episode embeddings: camera " + std::to_string(cam) + " has " +
                                  std::to_string(im.count) + " frames, camera 0 " + std::to_string(steps));
    const Features f = cache ? cache->getOrCompute(encoder, im.view()) : encoder.encode(im.view());
    layout.place(static_cast<int64_t>(cam), f.values.data(), f.rows, rows.data());
  }
  return rows;
}

std::vector<std::vector<float>> demoEmbeddings(Encoder& encoder, FeatureCache* cache, const DemoReader& reader,
                                               const TaskInfo& info, int count) {
  std::vector<std::vector<float>> out(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    std::vector<Images> frames;
    for (const auto& camera : info.cameras) frames.push_back(toImages(reader.images(k, camera)));
    out[static_cast<size_t>(k)] = episodeEmbeddings(encoder, cache, frames);
  }
  return out;
}

std::vector<policy::DemoData> demoInputs(const policy::ObservationSpec& spec, const DemoSet& demos,
                                         const std::vector<std::vector<float>>& embeddings, int64_t embed_dim) {
  std::vector<policy::DemoData> data(demos.episodes.size());
  for (size_t k = 0; k < demos.episodes.size(); ++k) {
    const DemoSteps& d = demos.episodes[k];
    data[k].steps = d.steps;
    data[k].inputs = policy::composeEpisode(spec, d.steps, embeddings.empty() ? nullptr : embeddings[k].data(),
                                            embed_dim, d.state.data(), d.state_dim, d.proprio.data(), d.proprio_dim);
    data[k].actions = d.actions;
  }
  return data;
}

}  // namespace mb::bench
