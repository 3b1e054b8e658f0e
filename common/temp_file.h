#pragma once
// Temporary files for atomic outputs: each writer creates its own file exclusively under a name no
// other process or thread uses (PATH.tmp.<pid>.<n>), writes it, and renames it over PATH when
// complete. Two processes writing the same output never share, truncate or delete each other's
// temporary file, and a planted file or symbolic link of that name is never followed or written
// through (the exclusive create fails instead). A killed process leaves its temporary file; a
// writer that owns a folder or an output name (under a lock) removes those left there
// (removeTemporaries). Header-only, for every module.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace mb {

/// A fresh name beside `path`: "PATH.tmp.<pid>.<n>" then `suffix` (n counts the names this
/// process made), e.g. suffix ".mp4" for writers that choose the format by extension.
inline std::string uniqueTempPath(const std::string& path, const std::string& suffix = "") {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + suffix;
}

/// True when `tail` is the part uniqueTempPath or mkstemp add to an output's name: ".tmp.<pid>.<n>",
/// optionally followed by one suffix ".EXT", or ".tmp" and six letters or digits (mkstemp's
/// "PATH.tmpXXXXXX", bench/pipeline/run_record.cpp's writeFileAtomic).
inline bool isTemporaryTail(const std::string& tail) {
  if (tail.compare(0, 4, ".tmp") != 0) return false;
  const auto all = [&](std::size_t from, std::size_t to, bool letters) {
    if (from >= to) return false;
    for (std::size_t i = from; i < to; ++i) {
      const int c = static_cast<unsigned char>(tail[i]);
      if (!(letters ? std::isalnum(c) : std::isdigit(c))) return false;
    }
    return true;
  };
  if (tail.size() == 10 && all(4, 10, true)) return true;
  if (tail.size() < 5 || tail[4] != '.') return false;
  const std::size_t dot = tail.find('.', 5);
  if (dot == std::string::npos || !all(5, dot, false)) return false;
  const std::size_t end = std::min(tail.find('.', dot + 1), tail.size());
  if (!all(dot + 1, end, false)) return false;
  return end == tail.size() || (end + 1 < tail.size() && tail.find('.', end + 1) == std::string::npos);
}

/// True when the file name `name` (no folder) is a temporary name of some output: a non-empty
/// output name followed by an isTemporaryTail.
inline bool isTemporaryName(const std::string& name) {
  for (std::size_t at = name.find(".tmp", 1); at != std::string::npos; at = name.find(".tmp", at + 1))
    if (isTemporaryTail(name.substr(at))) return true;
  return false;
}

/// Removes the temporary files (isTemporaryName; also links and folders of such names, not
/// followed) that a killed writer left in `dir`, in its subfolders too when `recursive`, and
/// returns how many it removed. Only for a caller that knows no other process writes there now
/// (it holds the folder's exclusive lock); a missing `dir` removes nothing.
inline int removeTemporaries(const std::string& dir, bool recursive) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return 0;
  std::vector<fs::path> found;
  const auto consider = [&](const fs::directory_entry& e) {
    if (isTemporaryName(e.path().filename().string())) found.push_back(e.path());
  };
  if (recursive) {
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      consider(*it);
      if (isTemporaryName(it->path().filename().string())) it.disable_recursion_pending();
    }
  } else {
    for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) consider(*it);
  }
  int removed = 0;
  for (const fs::path& p : found) removed += fs::remove_all(p, ec) > 0 && !ec ? 1 : 0;
  return removed;
}

/// Removes the temporary files of the output `path` (its name followed by an isTemporaryTail)
/// that killed writers of it left beside it, and returns how many. Only for a caller that is the
/// output's one writer now (it holds the output's lock).
inline int removeTemporariesOf(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const std::string name = p.filename().string();
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  std::vector<fs::path> found;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string other = it->path().filename().string();
    if (other.size() > name.size() && other.compare(0, name.size(), name) == 0 &&
        isTemporaryTail(other.substr(name.size())))
      found.push_back(it->path());
  }
  int removed = 0;
  for (const fs::path& f : found) removed += fs::remove_all(f, ec) > 0 && !ec ? 1 : 0;
  return removed;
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
