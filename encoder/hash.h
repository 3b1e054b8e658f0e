#pragma once
// A fast non-cryptographic 128-bit content hash for fingerprints and cache keys.

#include <cstddef>
#include <cstdint>
#include <string>

namespace mb {

/// Streams bytes into a 128-bit hash; the digest depends only on the concatenated bytes, not on how
/// they were split across update() calls. Not cryptographic: it detects changes, not tampering.
class Hasher {
 public:
  /// Adds `n` bytes at `data`.
  void update(const void* data, std::size_t n);
  /// Adds the string's length and bytes (so "ab","c" and "a","bc" differ).
  void update(const std::string& s);
  /// Adds one 64-bit integer (8 bytes, little-endian).
  void updateU64(std::uint64_t v) { update(&v, sizeof v); }
  /// The digest as 32 lowercase hex digits.
  std::string hex() const;

 private:
  void mix(std::uint64_t w);
  std::uint64_t a_ = 0x9e3779b97f4a7c15ull, b_ = 0xc2b2ae3d27d4eb4full, total_ = 0;
  unsigned char buf_[8] = {};
  unsigned fill_ = 0;
};

}  // namespace mb
