#pragma once
// Expert demonstrations in the robomimic HDF5 layout.
//
//   data                       attrs: env (task id), view ("full"/"no-robot"), marker (0/1),
//                                     env_args (JSON string), total (samples over all demos)
//   data/demo_K                attrs: num_samples, seed      (K = 0, 1, ... over kept episodes)
//     obs/<camera>_image       (N, H, W, 3) uint8 RGB, gzip, one chunk per frame
//     obs/proprio              (N, P) float32
//     obs/object_state         (N, S) float32
//     actions                  (N, A) float32
//     rewards                  (N) float32
//     dones                    (N) uint8, 1 at the last step
//     states                   (N, D) float64, SimState::flatten() before each step
//
// Row t holds the observation and state before step t, the action taken at step t and the
// reward it earned. The writer builds the file in memory, writes it to its own temporary file
// FILE.tmp.<pid>.<n> (created exclusively) on commit() and renames that to FILE, so nothing
// half-written ever carries the final name and an existing FILE is only replaced on success.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace mb::bench {

using RowMatrixf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMatrixd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One episode, N steps.
struct EpisodeRecord {
  uint64_t seed = 0;
  std::map<std::string, std::vector<cv::Mat>> images;  ///< camera -> N frames, CV_8UC3, RGB order
  RowMatrixf proprio;       ///< N x P
  RowMatrixf object_state;  ///< N x S
  RowMatrixf actions;       ///< N x A
  Eigen::VectorXf rewards;  ///< N
  std::vector<uint8_t> dones;  ///< N
  RowMatrixd states;        ///< N x D

  int64_t size() const { return actions.rows(); }
};

/// The file-level attributes of `data`.
struct DemoFileInfo {
  std::string env;       ///< task id
  std::string view = "full";
  bool marker = false;
  std::string env_args = "{}";  ///< JSON
  int64_t total = 0;     ///< samples over all demos (filled by the reader; the writer counts)
};

/// Dataset name of a camera's images inside obs/: "<camera>_image".
std::string imageDatasetName(const std::string& camera);

class DemoWriter {
 public:
  /// Creates the temporary file beside `path` (and missing parent directories); throws
  /// std::runtime_error naming the file if it cannot be created.
  DemoWriter(std::string path, DemoFileInfo info);
  /// Without a successful commit(), deletes the temporary file; `path` is untouched.
  ~DemoWriter();
  DemoWriter(const DemoWriter&) = delete;
  DemoWriter& operator=(const DemoWriter&) = delete;

  /// Appends the episode as data/demo_<episodes()>. Throws std::invalid_argument for an
  /// inconsistent record (sizes disagree, no steps, shapes differ from earlier episodes), before
  /// writing anything. Throws std::runtime_error if writing fails; the writer is then failed and
  /// commit() throws too.
  void add(const EpisodeRecord& episode);
  /// Writes `total`, writes the file to its temporary file and renames that to the final path;
  /// throws std::runtime_error naming the file and the reason (a full disk), the temporary file removed.
  void commit();

  int episodes() const { return episodes_; }
  int64_t samples() const { return samples_; }
  const std::string& path() const { return path_; }
  /// The temporary file (PATH.tmp.<pid>.<n>), "" after commit() or a failure.
  std::string tempPath() const;

 private:
  struct Impl;
  std::string path_;
  DemoFileInfo info_;
  std::unique_ptr<Impl> impl_;
  int episodes_ = 0;
  int64_t samples_ = 0;
  bool failed_ = false, committed_ = false;
};

class DemoReader {
 public:
  /// Opens and checks the file's structure; throws std::runtime_error naming the file and what
  /// is missing or damaged.
  explicit DemoReader(const std::string& path);
  ~DemoReader();
  DemoReader(const DemoReader&) = delete;
  DemoReader& operator=(const DemoReader&) = delete;

  const DemoFileInfo& info() const { return info_; }
  const std::string& path() const { return path_; }
  int numEpisodes() const { return static_cast<int>(num_samples_.size()); }
  int64_t numSamples(int k) const;
  uint64_t seed(int k) const;
  /// Cameras with an <camera>_image dataset in demo_0, sorted.
  const std::vector<std::string>& cameras() const { return cameras_; }

  /// Everything of demo_k.
  EpisodeRecord episode(int k) const;
  /// Only the images of one camera of demo_k (N frames, CV_8UC3 RGB).
  std::vector<cv::Mat> images(int k, const std::string& camera) const;
  RowMatrixf actions(int k) const;

 private:
  struct Impl;
  std::string path_;
  DemoFileInfo info_;
  std::vector<int64_t> num_samples_;
  std::vector<uint64_t> seeds_;
  std::vector<std::string> cameras_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mb::bench
