#pragma once
// The settings of a pretraining run as its state file stores them: everything that changes
// the trajectory, written as "key=value;..." and parsed back.
// Internal to encoder_pretrain (includes libtorch); the public interface is pretrain.h.

#include "encoder/pretrain/pretrain.h"

#include <cstdint>
#include <string>

namespace mb::pretraining {

/// A run's settings: objective, +Mark, backbone depth, batch, image side, the dataset's keypoints
/// and verbs, threads, seed, optimizer and the objectives' hyperparameters (pretrain.h's
/// PretrainOptions with the defaults resolved).
struct RunSettings {
  Objective objective = Objective::motion;
  bool mark = false;
  int depth = 50, batch = 32, size = 224, keypoints = 0, verbs = 0, threads = 1;
  std::uint64_t seed = 0;
  std::string optimizer;
  double lr = 0, weight_decay = 0;
  int head_hidden = 512, moco_queue = 4096, moco_dim = 128, vicreg_expander = 2048;
  double moco_momentum = 0.999, moco_temperature = 0.2, vip_gamma = 0.98;

  /// "objective=motion;mark=0;depth=50;..." with every field (doubles with 17 digits).
  std::string str() const;
  /// Parses str()'s form; throws std::runtime_error naming `where` and the missing or bad key.
  static RunSettings parse(const std::string& text, const std::string& where);
};

}  // namespace mb::pretraining
