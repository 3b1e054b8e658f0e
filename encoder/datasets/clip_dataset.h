#pragma once
// Egocentric clips for pretraining, in the project's on-disk format (docs/clips.md): a folder with
// dataset.json (keypoint count, verb vocabulary, clip list) and one HDF5 file per clip holding
// frames, optionally the same frames with hands removed, K 3-D hand points per frame in the
// camera frame, and per-frame contact flags.

#include <cstdint>
#include <string>
#include <vector>

namespace mb {

/// One clip in memory. Frames are RGB uint8, N x H x W x 3; points are N x K x 3 float (m, camera
/// frame: x right, y down, z forward), NaN on frames without a hand.
struct Clip {
  std::string id;
  std::string verb;
  int verb_class = -1;           ///< index into the dataset's verb vocabulary
  std::string source;            ///< where it came from (e.g. "epic-kitchens:P01_01:1234-1300", "synthetic:seed")
  double fps = 0;
  int frames = 0, height = 0, width = 0, keypoints = 0;
  std::vector<std::uint8_t> rgb;          ///< N x H x W x 3
  std::vector<std::uint8_t> rgb_no_hand;  ///< empty, or N x H x W x 3 with the hands removed
  std::vector<float> points;              ///< N x K x 3
  std::vector<std::uint8_t> contact;      ///< N, 1 when a hand touches an object
  /// Camera intrinsics (pixels) of the frames.
  double fx = 0, fy = 0, cx = 0, cy = 0;

  /// Throws std::runtime_error naming `where` if the arrays do not match the sizes, a contact
  /// frame has a non-finite point, or the verb class is negative.
  void validate(const std::string& where) const;
};

/// Index of a clip folder.
struct ClipDatasetIndex {
  int keypoints = 0;
  std::vector<std::string> verbs;    ///< verb vocabulary; Clip::verb_class indexes it
  std::vector<std::string> clips;    ///< clip ids, each stored as clips/<id>.h5
};

/// Writes and reads the on-disk format. Writes are atomic per file (temporary name, then rename).
class ClipDataset {
 public:
  /// Opens the dataset in `dir`; throws std::runtime_error naming dataset.json on a missing or
  /// malformed index.
  static ClipDataset open(const std::string& dir);
  /// Starts a new dataset in `dir` (created if needed) with `keypoints` points and `verbs`; throws
  /// std::runtime_error naming the folder when it already holds a dataset (its dataset.json), whose
  /// index would otherwise be rewritten and its clips orphaned.
  static ClipDataset create(const std::string& dir, int keypoints, const std::vector<std::string>& verbs);

  const ClipDatasetIndex& index() const { return index_; }
  const std::string& dir() const { return dir_; }
  /// Reads clip `id`; throws std::runtime_error naming its file on missing data, wrong K, an
  /// unknown verb or a truncated file.
  Clip read(const std::string& id) const;
  /// Validates and writes `clip` (its keypoint count and verb must match the index) and adds it
  /// to the index, which is rewritten atomically.
  void write(const Clip& clip);

 private:
  std::string dir_;
  ClipDatasetIndex index_;
  void writeIndex() const;
};

}  // namespace mb
