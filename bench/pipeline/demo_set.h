#pragma once
// The second stage of `bench run`: a task's expert demonstrations, made once into the cache
// (CACHE/demos/*.hdf5, robomimic layout) and read back, their non-image parts kept in memory.

#include "bench/demos/demo_file.h"
#include "bench/pipeline/run_config.h"
#include "envs/tasks/task.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mb::bench {

/// The non-image parts of one demonstration, row-major.
struct DemoSteps {
  int64_t steps = 0;
  std::vector<float> state, proprio, actions;  ///< steps x state_dim, proprio_dim, action_dim
  int64_t state_dim = 0, proprio_dim = 0, action_dim = 0;
};

/// A task's demonstrations as a sweep uses them.
struct DemoSet {
  std::string path;                 ///< the cached demonstrations file
  std::vector<DemoSteps> episodes;  ///< in file order
  std::vector<uint64_t> seeds;      ///< the episode seed of each
};

/// Path of the cached file holding `count` successful expert demonstrations of the task for the
/// config's view, marker, image size, demo seed and noise: CACHE/demos/TASK_VIEW[_mark]_SIZE_sSEED
/// [_noiseN]_nCOUNT_rREVISION.hdf5. Records them (seeds demo_seed, demo_seed + 1, ... until
/// `count` succeeded) when the file is missing. Throws std::runtime_error when the expert fails on
/// too many seeds, or naming an existing file that does not hold what its name says.
std::string ensureDemos(const RunConfig& config, const std::string& cache, const TaskInfo& info,
                        const RenderOptions& render, int count);

/// The first `count` demonstrations of `reader` without their images.
DemoSet loadDemoSet(const DemoReader& reader, int count);

}  // namespace mb::bench
