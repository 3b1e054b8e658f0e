// Writes the binary seed files of tests/fuzz/corpus/ with the project's own writers:
// demo_file/ (DemoWriter: one and two episodes, one and two cameras) and clip/ (ClipDataset::write:
// with and without hand-removed frames, contact and no-contact frames).
// Usage: fuzz_make_corpus CORPUS_DIR

#include "bench/demos/demo_file.h"
#include "encoder/datasets/clip_dataset.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

mb::bench::EpisodeRecord episode(uint64_t seed, int n, const std::vector<std::string>& cameras) {
  mb::bench::EpisodeRecord ep;
  ep.seed = seed;
  for (const std::string& cam : cameras)
    for (int t = 0; t < n; ++t) ep.images[cam].push_back(cv::Mat(4, 6, CV_8UC3, cv::Scalar(t, seed, 7)));
  ep.proprio = mb::bench::RowMatrixf::Constant(n, 3, 0.25f);
  ep.object_state = mb::bench::RowMatrixf::Constant(n, 2, -0.5f);
  ep.actions = mb::bench::RowMatrixf::Constant(n, 4, 0.125f);
  ep.rewards = Eigen::VectorXf::Zero(n);
  ep.rewards[n - 1] = 1;
  ep.dones.assign(n, 0);
  ep.dones.back() = 1;
  ep.states = mb::bench::RowMatrixd::Constant(n, 5, 1.5);
  return ep;
}

void demoFile(const fs::path& path, int episodes, const std::vector<std::string>& cameras) {
  mb::bench::DemoFileInfo info;
  info.env = "metaworld/drawer-close";
  info.env_args = R"({"env_name":"metaworld/drawer-close"})";
  mb::bench::DemoWriter w(path.string(), info);
  for (int k = 0; k < episodes; ++k) w.add(episode(k, 2 + k, cameras));
  w.commit();
}

mb::Clip clip(const std::string& id, bool no_hand) {
  mb::Clip c;
  c.id = id;
  c.verb = "close";
  c.verb_class = 1;
  c.source = "fuzz-seed";
  c.fps = 10;
  c.frames = 2;
  c.height = 3;
  c.width = 4;
  c.keypoints = 4;
  c.rgb.assign(2 * 3 * 4 * 3, 90);
  if (no_hand) c.rgb_no_hand.assign(c.rgb.size(), 30);
  c.points.assign(2 * 4 * 3, 0.5f);
  for (int k = 0; k < 12; ++k) c.points[12 + k] = NAN;  // frame 1: no hand
  c.contact = {1, 0};
  c.fx = c.fy = 2;
  c.cx = 2;
  c.cy = 1.5;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_corpus CORPUS_DIR\n";
    return 2;
  }
  const fs::path root = argv[1];
  fs::create_directories(root / "demo_file");
  demoFile(root / "demo_file/one_episode.hdf5", 1, {"corner"});
  demoFile(root / "demo_file/two_episodes.hdf5", 2, {"corner", "wrist"});
  const fs::path scratch = fs::temp_directory_path() / ("mb_fuzz_corpus_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  mb::ClipDataset d = mb::ClipDataset::create(scratch.string(), 4, {"open", "close"});
  d.write(clip("plain", false));
  d.write(clip("no_hand", true));
  fs::create_directories(root / "clip");
  fs::copy_file(scratch / "clips/plain.h5", root / "clip/plain.h5", fs::copy_options::overwrite_existing);
  fs::copy_file(scratch / "clips/no_hand.h5", root / "clip/no_hand.h5", fs::copy_options::overwrite_existing);
  fs::remove_all(scratch);
  return 0;
}
