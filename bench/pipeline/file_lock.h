#pragma once
// An advisory lock on a file (flock), held for the lifetime of the object: one `bench run` per run
// folder, one writer per cached demonstration file.

#include <string>

namespace mb::bench {

class FileLock {
 public:
  /// Locks `path` (created if missing). With `wait` false, throws std::runtime_error naming `path`
  /// and `what` when another process holds it; with `wait` true, blocks until it is free.
  FileLock(const std::string& path, bool wait, const std::string& what);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace mb::bench
