#pragma once
// On-disk cache of encoder features keyed by (encoder fingerprint, image content).

#include "encoder/encoder.h"

#include <optional>
#include <string>

namespace mb {

/// Features of (encoder fingerprint, image set) stored as one file per entry in a folder. Entries
/// carry their key, shape and a content hash; a truncated, corrupt or mismatched entry is treated as
/// missing, recomputed and overwritten. Writes are atomic (a temporary file of their own + rename),
/// so readers never see half an entry and writers of one entry, in any process, never mix theirs.
class FeatureCache {
 public:
  /// Uses (and creates when missing) folder `dir`; throws std::runtime_error when it cannot.
  explicit FeatureCache(std::string dir);

  /// The entry key of `images` under `encoder`: a 32-hex-digit hash of the encoder fingerprint,
  /// the image count, size and every pixel.
  static std::string key(const Encoder& encoder, const ImagesView& images);

  /// The stored features of `key`, or nothing when the entry is absent or damaged.
  std::optional<Features> load(const std::string& key) const;
  /// Stores `features` under `key`, replacing any entry.
  void store(const std::string& key, const Features& features) const;

  /// The cached features of `images` under `encoder`, computing and storing them on a miss.
  Features getOrCompute(Encoder& encoder, const ImagesView& images);

  /// Path of the entry file of `key`.
  std::string path(const std::string& key) const;

  /// Counts since construction: entries served, computed because absent, computed because damaged.
  int hits() const { return hits_; }
  int misses() const { return misses_; }
  int damaged() const { return damaged_; }

 private:
  std::string dir_;
  int hits_ = 0, misses_ = 0, damaged_ = 0;
  mutable bool last_load_damaged_ = false;
};

}  // namespace mb
