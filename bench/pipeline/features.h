#pragma once
// The third stage of `bench run`: a cell's demonstrations as the policy's training inputs, their
// frames through the frozen encoder (and the feature cache), laid out per camera as evaluation
// lays them out (policy::CameraLayout), composed into input rows (policy::composeEpisode).

#include "bench/demos/demo_file.h"
#include "bench/pipeline/demo_set.h"
#include "bench/pipeline/run_config.h"
#include "encoder/encoder.h"
#include "encoder/feature_cache.h"
#include "policy/bc_policy.h"
#include "policy/observation.h"

#include <vector>

namespace mb::bench {

/// The input row of a cell's policy: the privileged-state policy sees object state and proprio;
/// a visual one 1 frame embedding (3 with +Temp), and proprio when the config asks for it.
policy::ObservationSpec observationSpec(const RunConfig& config, bool state);

/// The step embeddings (steps x layout.embedDim(), row-major) of one episode whose frames of
/// camera c are `frames_per_camera[c]` (all of `steps` images): each camera's frames encoded as one
/// input (through `cache` when not null) and placed by cameraLayout.
std::vector<float> episodeEmbeddings(Encoder& encoder, FeatureCache* cache,
                                     const std::vector<Images>& frames_per_camera);

/// episodeEmbeddings of the first `count` demonstrations of `reader`, the task's cameras in order.
std::vector<std::vector<float>> demoEmbeddings(Encoder& encoder, FeatureCache* cache, const DemoReader& reader,
                                               const TaskInfo& info, int count);

/// The training inputs of every demonstration of `demos`: input rows composed by `spec` from the
/// step embeddings (`embeddings[k]`, embed_dim each; empty for the state policy), state and proprio,
/// and the expert's actions.
std::vector<policy::DemoData> demoInputs(const policy::ObservationSpec& spec, const DemoSet& demos,
                                         const std::vector<std::vector<float>>& embeddings, int64_t embed_dim);

}  // namespace mb::bench
