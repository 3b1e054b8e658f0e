#pragma once
// Reading the images an encoder embeds: PNG/JPEG folders and robomimic-style demonstration files
// (data/demo_K/obs/<camera>_image, N x H x W x 3 uint8). No libtorch.

#include "encoder/encoder.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace mb {

/// The PNG/JPEG files (.png, .jpg, .jpeg, any case) directly in `dir`, sorted by file name.
/// Throws std::runtime_error when `dir` is not a readable folder or holds no such file.
std::vector<std::string> listImageFiles(const std::string& dir);

/// Decodes `files` as RGB. When `size` > 0 every image is resized to size x size (area filter when
/// shrinking, bilinear when growing); otherwise all files must share the first one's size. Throws
/// std::runtime_error naming the file that cannot be decoded or whose size differs.
Images loadImageFiles(const std::vector<std::string>& files, int size = 0);

/// Resizes every image to size x size (area filter when shrinking, bilinear when growing); returns
/// a copy even when the size already matches.
Images resizeImages(const ImagesView& images, int size);

/// Calls `fn(begin, chunk)` for consecutive chunks of at most `batch` (>= 1) images of `images`,
/// `begin` the index of the chunk's first image, each chunk resized to size x size as resizeImages
/// does unless it already is; `chunk` is valid during the call only. How the encoders batch their input.
template <class Fn>
void forEachInputBatch(const ImagesView& images, std::int64_t batch, int size, Fn&& fn) {
  for (std::int64_t begin = 0; begin < images.count; begin += batch) {
    ImagesView chunk = images.slice(begin, std::min<std::int64_t>(batch, images.count - begin));
    Images resized;
    if (chunk.height != size || chunk.width != size) {
      resized = resizeImages(chunk, size);
      chunk = resized.view();
    }
    fn(begin, chunk);
  }
}

/// Reads the first `count` size x size RGB images stored raw (uint8, N x H x W x 3 as Images holds
/// them, no header) in `path`, a regular file of a whole number of at least `count` such images;
/// throws std::runtime_error naming the file when it is missing, a folder or of another size.
Images readRawImages(const std::string& path, int count, int size);

/// One camera's frames of one demonstration of a demonstration file.
struct DemoImages {
  std::string demo;  // e.g. "demo_3"
  Images images;
};

/// The camera names of a demonstration file: the `<camera>` of every `<camera>_image` dataset in the
/// first demonstration's obs group, sorted. Throws std::runtime_error naming the file on bad layout.
std::vector<std::string> demoCameras(const std::string& path);

/// The demonstration names under data/ ("demo_0", "demo_1", ...), sorted by their number.
std::vector<std::string> demoNames(const std::string& path);

/// Reads data/<demo>/obs/<camera>_image of `path` (N x H x W x 3 uint8). Throws std::runtime_error
/// naming the file, the dataset and the problem (missing, wrong rank, type or channel count).
Images loadDemoImages(const std::string& path, const std::string& demo, const std::string& camera);

}  // namespace mb
