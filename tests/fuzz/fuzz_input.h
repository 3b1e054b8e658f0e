#pragma once
// Shared by the fuzz targets: the parsers take paths, so each input is written to a file in a
// private temporary folder (made once per process, removed at exit).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace mb::fuzz {

/// The process's temporary folder (mkdtemp under $TMPDIR or /tmp), removed when the process exits.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/mb-fuzz-XXXXXX";
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary folder under " + tmpl);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratchDir(), ec);
    });
    return std::filesystem::path(tmpl);
  }();
  return dir;
}

/// Writes `size` bytes at `data` to `name` inside scratchDir() (replacing it) and returns its path.
inline std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path file = scratchDir() / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write the fuzz input");
  return file.string();
}

}  // namespace mb::fuzz
