#pragma once
// An advisory lock on a file (flock), held for the lifetime of the object: one `bench run` per run
// folder (or its cells, each once, side by side), one writer per cached demonstration file.

#include <string>

namespace mb::bench {

class FileLock {
 public:
  /// An exclusive lock excludes every other lock on the file; shared locks exclude only exclusive ones.
  enum class Mode { kExclusive, kShared };

  /// Locks `path` (created if missing) in `mode`. With `wait` false, throws std::runtime_error
  /// naming `path` and `what` when another process holds a conflicting lock; with `wait` true,
  /// blocks until it can lock.
  FileLock(const std::string& path, bool wait, const std::string& what, Mode mode = Mode::kExclusive);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  /// True when another process holds a lock on `path` that excludes an exclusive one (a missing
  /// file is not held). Probes with a non-blocking exclusive lock, released at once.
  static bool heldElsewhere(const std::string& path);

 private:
  int fd_ = -1;
};

}  // namespace mb::bench
