#pragma once
// NumPy .npy files of 2-D float32 arrays (format version 1.0, little-endian, C order).

#include "encoder/encoder.h"

#include <cstdint>
#include <fstream>
#include <string>

namespace mb {

/// Writes `f` (rows x dim float32) to `path` as a .npy file; throws std::runtime_error on I/O errors.
void writeNpy(const std::string& path, const Features& f);

/// Reads a 2-D '<f4' C-order .npy file; throws std::runtime_error naming the file and the problem
/// (not .npy, other dtype or rank, truncated data).
Features readNpy(const std::string& path);

/// Writes a float32 .npy file of `dim` columns block of rows by block, so that large outputs need
/// not be held in memory. Rows go to `path`.tmp.<pid>.<n> (created exclusively); close() writes the row count into the header and
/// renames it to `path`, so a failed or killed writer never leaves a `path` that loads.
class NpyWriter {
 public:
  /// Creates the temporary file; throws std::runtime_error when it cannot be created.
  NpyWriter(const std::string& path, std::int64_t dim);
  /// Removes the temporary file unless close() succeeded.
  ~NpyWriter();
  NpyWriter(const NpyWriter&) = delete;
  NpyWriter& operator=(const NpyWriter&) = delete;
  /// Appends f.rows rows; throws std::runtime_error when f.dim differs from dim or on I/O errors.
  void append(const Features& f);
  /// Writes the final header, closes and renames the temporary file to `path`; throws std::runtime_error on
  /// I/O errors.
  void close();
  /// Rows appended so far.
  std::int64_t rows() const { return rows_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool closed_ = false;
  std::int64_t dim_, rows_ = 0;
};

}  // namespace mb
