#pragma once
// Checks on a path named as an input file, made before it is opened: a folder, a device or a
// missing file is an error naming it, not a stream error ("basic_filebuf::underflow ... Is a
// directory") or an endless read of /dev/zero. Header-only, for every module.

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace mb {

/// Returns the size in bytes of the regular file `path` (symbolic links followed); throws
/// std::runtime_error "WHAT PATH: ..." when it does not exist, is a folder or is not a regular
/// file. `what` names the kind of input ("checkpoint", "config").
inline std::uintmax_t requireRegularFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  const std::string name = what + " " + path + ": ";
  if (st.type() == fs::file_type::not_found) throw std::runtime_error(name + "no such file");
  if (ec) throw std::runtime_error(name + "cannot be read: " + ec.message());
  if (st.type() == fs::file_type::directory) throw std::runtime_error(name + "is a folder, not a file");
  if (st.type() != fs::file_type::regular) throw std::runtime_error(name + "is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw std::runtime_error(name + "cannot be read: " + ec.message());
  return size;
}

/// The content of the regular file `path` (requireRegularFile), at most `max_bytes` long; throws
/// std::runtime_error naming the file when it is larger or a read fails.
inline std::string readFileBytes(const std::string& path, const std::string& what,
                                 std::uintmax_t max_bytes = std::uintmax_t(1) << 32) {
  const std::uintmax_t size = requireRegularFile(path, what);
  const std::string name = what + " " + path + ": ";
  if (size > max_bytes)
    throw std::runtime_error(name + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                             " this reader accepts");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(name + "cannot open: " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (size > 0 && !in.read(bytes.data(), static_cast<std::streamsize>(size)))
    throw std::runtime_error(name + "read error (the file shrank while being read?)");
  return bytes;
}

}  // namespace mb
