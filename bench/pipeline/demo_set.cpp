#include "bench/pipeline/demo_set.h"

#include "bench/cli/options.h"
#include "bench/demos/episode.h"
#include "bench/pipeline/file_lock.h"
#include "common/temp_file.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

namespace {

std::string formatG(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<float> toVec(const RowMatrixf& m) { return std::vector<float>(m.data(), m.data() + m.size()); }

// Throws unless the cached file at `path` holds `count` demos of the task, view, marker and image
// size its name says: a file copied or renamed into the name would be used as if it did.
void checkCachedDemos(const std::string& path, const RunConfig& c, const TaskInfo& info, int count) {
  DemoReader check(path);  // throws naming the file when damaged
  if (check.numEpisodes() != count)
    throw std::runtime_error("demo cache " + path + " has " + std::to_string(check.numEpisodes()) + " demos, expected " +
                             std::to_string(count) + "; delete it");
  const DemoFileInfo& held = check.info();
  std::string mismatch;
  if (held.env != info.id) mismatch = "task " + held.env;
  else if (held.view != c.view || held.marker != c.mark) mismatch = "view " + held.view + (held.marker ? " with marker" : "");
  else if (!info.cameras.empty()) {
    const std::vector<cv::Mat> first = check.images(0, info.cameras[0]);
    if (first.empty() || first[0].rows != c.image_size || first[0].cols != c.image_size)
      mismatch = "images of " + (first.empty() ? std::string("no") : std::to_string(first[0].cols) + " x " +
                                                                        std::to_string(first[0].rows)) +
                 " pixels";
  }
  if (!mismatch.empty())
    throw std::runtime_error("demo cache " + path + " holds " + mismatch + ", not what its name says (" + info.id +
                             ", " + c.view + (c.mark ? " with marker" : "") + ", " + std::to_string(c.image_size) +
                             " px); delete it");
}

// Records `count` successful expert episodes (seeds from demo_seed on, at most 3 * count + 10
// tried) into a new file at `path`.
void recordDemos(const std::string& path, const RunConfig& c, const TaskInfo& info, const RenderOptions& render,
                 int count) {
  DemoWriter writer(path, demoFileInfo(info, render));
  ParallelOptions parallel;
  parallel.threads = c.sim_threads;
  parallel.render = render;
  parallel.record.action_noise = c.demo_noise;
  uint64_t next = c.demo_seed;
  const uint64_t limit = c.demo_seed + 3 * static_cast<uint64_t>(count) + 10;
  while (writer.episodes() < count) {
    if (next >= limit)
      throw std::runtime_error("expert of '" + info.id + "' succeeded on only " + std::to_string(writer.episodes()) +
                               " of seeds " + std::to_string(c.demo_seed) + ".." + std::to_string(limit - 1) +
                               ", fewer than the " + std::to_string(count) + " demonstrations needed");
    std::vector<uint64_t> seeds;
    const int need = count - writer.episodes();
    for (int i = 0; i < need && next < limit; ++i) seeds.push_back(next++);
    runExpertEpisodes(info.id, seeds, parallel, [&](size_t, EpisodeResult&& r) {
      if (r.success && writer.episodes() < count) writer.add(r.record);
    });
  }
  writer.commit();
}

}  // namespace

std::string ensureDemos(const RunConfig& c, const std::string& cache, const TaskInfo& info, const RenderOptions& render,
                        int count) {
  const std::string name = fileStem(info.id) + "_" + c.view + (c.mark ? "_mark" : "") + "_" +
                           std::to_string(c.image_size) + "_s" + std::to_string(c.demo_seed) +
                           (c.demo_noise > 0 ? "_noise" + formatG(c.demo_noise) : std::string()) + "_n" +
                           std::to_string(count) + "_r" + std::to_string(info.revision) + ".hdf5";
  const std::string path = (fs::path(cache) / "demos" / name).string();
  // Sweeps sharing the cache record each file once: the second waits for the first, then reads it.
  // The locks live in CACHE/locks, so the demos folder holds only demonstration files.
  const fs::path locks = fs::path(cache) / "locks";
  fs::create_directories(locks);
  const FileLock lock((locks / (name + ".lock")).string(), true, "demonstrations " + path);
  removeTemporariesOf(path);  // the file's one writer now: its temporary files are a killed writer's
  if (fs::exists(path))
    checkCachedDemos(path, c, info, count);
  else
    recordDemos(path, c, info, render, count);
  return path;
}

DemoSet loadDemoSet(const DemoReader& reader, int count) {
  DemoSet set;
  set.path = reader.path();
  set.episodes.resize(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const EpisodeRecord ep = reader.episode(k);
    DemoSteps& d = set.episodes[static_cast<size_t>(k)];
    d.steps = ep.size();
    d.state = toVec(ep.object_state);
    d.state_dim = ep.object_state.cols();
    d.proprio = toVec(ep.proprio);
    d.proprio_dim = ep.proprio.cols();
    d.actions = toVec(ep.actions);
    d.action_dim = ep.actions.cols();
    set.seeds.push_back(reader.seed(k));
  }
  return set;
}

}  // namespace mb::bench
