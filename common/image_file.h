#pragma once
// Reading a PNG or JPEG named as an input: its header's size is checked before the pixels are
// allocated, and a decoder failure is an error naming the file (a 40000 x 40000 PNG gave OpenCV's
// bare "Assertion failed ... pixels <= CV_IO_MAX_IMAGE_PIXELS"). Header-only (OpenCV).

#include "common/input_file.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace mb {

constexpr int kMaxImageSide = 16384;                       ///< pixels, either side
constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 26;  ///< width x height (8192 x 8192)
constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t(1) << 28;  ///< 256 MiB

/// Width and height from a PNG's IHDR or a JPEG's start-of-frame segment; throws
/// std::runtime_error "WHAT PATH: ..." when `bytes` are neither or the header is cut short.
inline std::pair<std::int64_t, std::int64_t> imageHeaderSize(const std::string& bytes, const std::string& path,
                                                              const std::string& what) {
  const auto u = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])); };
  const std::string name = what + " " + path + ": ";
  if (bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) {
    if (bytes.size() < 24 || bytes.compare(12, 4, "IHDR") != 0) throw std::runtime_error(name + "PNG without its IHDR header");
    return {(u(16) << 24) | (u(17) << 16) | (u(18) << 8) | u(19), (u(20) << 24) | (u(21) << 16) | (u(22) << 8) | u(23)};
  }
  if (bytes.size() >= 2 && u(0) == 0xFF && u(1) == 0xD8) {
    std::size_t at = 2;
    while (at + 4 <= bytes.size()) {
      if (u(at) != 0xFF) throw std::runtime_error(name + "damaged JPEG (no marker at byte " + std::to_string(at) + ")");
      const std::uint32_t marker = u(at + 1);
      if (marker == 0xFF) {  // fill byte
        ++at;
        continue;
      }
      if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // markers without a length
        at += 2;
        continue;
      }
      const std::size_t length = (u(at + 2) << 8) | u(at + 3);
      const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (frame) {
        if (at + 9 > bytes.size()) break;
        return {(u(at + 7) << 8) | u(at + 8), (u(at + 5) << 8) | u(at + 6)};
      }
      if (marker == 0xD9 || marker == 0xDA) break;  // end of image or scan data before any frame header
      at += 2 + length;
    }
    throw std::runtime_error(name + "JPEG without a frame header (damaged or cut short)");
  }
  throw std::runtime_error(name + "not a PNG or JPEG file");
}

/// Decodes the PNG or JPEG file `path` to 8-bit BGR after checking it is a regular file of at most
/// 256 MiB whose header declares at most kMaxImageSide x kMaxImageSide and kMaxImagePixels pixels;
/// throws std::runtime_error naming the file and the problem.
inline cv::Mat readImageFile(const std::string& path, const std::string& what) {
  const std::string bytes = readFileBytes(path, what, kMaxImageFileBytes);
  const auto [width, height] = imageHeaderSize(bytes, path, what);
  const std::string name = what + " " + path + ": ";
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
    throw std::runtime_error(name + "header declares " + std::to_string(width) + " x " + std::to_string(height) +
                             " pixels; at most " + std::to_string(kMaxImageSide) + " a side and " +
                             std::to_string(kMaxImagePixels) + " in all are read");
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(name + "cannot be decoded (" + e.err + ")");
  }
  if (bgr.empty()) throw std::runtime_error(name + "cannot be decoded as PNG/JPEG (damaged or cut short)");
  return bgr;
}

}  // namespace mb
