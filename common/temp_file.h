#pragma once
// Temporary files for atomic outputs: each writer creates its own file exclusively under a name no
// other process or thread uses (PATH.tmp.<pid>.<n>), writes it, and renames it over PATH when
// complete. Two processes writing the same output never share, truncate or delete each other's
// temporary file, and a planted file or symbolic link of that name is never followed or written
// through (the exclusive create fails instead). Header-only, for every module.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace mb {

/// A fresh name beside `path`: "PATH.tmp.<pid>.<n>" then `suffix` (n counts the names this
/// process made), e.g. suffix ".mp4" for writers that choose the format by extension.
inline std::string uniqueTempPath(const std::string& path, const std::string& suffix = "") {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + suffix;
}

/// Creates the file `path`, which must not exist (O_CREAT | O_EXCL: an existing file or symbolic
/// link is an error, not followed), and returns its open descriptor; throws std::runtime_error naming it.
inline int createExclusive(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  return fd;
}

/// Creates a fresh temporary file beside `path` (uniqueTempPath, exclusively) and returns its
/// name, closed, for writers that open files by name and are removed by their caller on failure.
inline std::string createTempFile(const std::string& path, const std::string& suffix = "") {
  const std::string name = uniqueTempPath(path, suffix);
  ::close(createExclusive(name));
  return name;
}

/// Writes all of `size` bytes to `fd`; false (errno set) when a write fails (a full disk).
inline bool writeAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// One output's temporary file: created exclusively at construction (uniqueTempPath), renamed over
/// the final path by commit(), removed by the destructor unless committed. Writers that open files
/// by name (streams, libtorch, OpenCV, gnuplot) write to path(), which they truncate but did not create.
class TempFile {
 public:
  /// Creates the temporary file of `final_path` (its folder must exist); throws std::runtime_error.
  explicit TempFile(std::string final_path, const std::string& suffix = "")
      : final_(std::move(final_path)), temp_(uniqueTempPath(final_, suffix)) {
    fd_ = createExclusive(temp_);
  }
  ~TempFile() {
    closeFd();
    if (!committed_) std::remove(temp_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return temp_; }
  const std::string& finalPath() const { return final_; }
  /// The open descriptor (-1 after closeFd()).
  int fd() const { return fd_; }
  /// Closes the descriptor; returns false (errno set) when the close reports a failed write.
  bool closeFd() {
    if (fd_ < 0) return true;
    const int r = ::close(fd_);
    fd_ = -1;
    return r == 0;
  }
  /// Closes the descriptor and renames the file over the final path; throws std::runtime_error
  /// naming both (the temporary file is then removed by the destructor).
  void commit() {
    if (!closeFd()) throw std::runtime_error("cannot write " + temp_ + ": " + std::strerror(errno));
    if (std::rename(temp_.c_str(), final_.c_str()) != 0)
      throw std::runtime_error("cannot rename " + temp_ + " to " + final_ + ": " + std::strerror(errno));
    committed_ = true;
  }

 private:
  std::string final_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace mb
