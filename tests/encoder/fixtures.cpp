#include "fixtures.h"

#include "tests/process.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace mb::test {
namespace fs = std::filesystem;

std::string python() {
  const char* p = std::getenv("MB_PYTHON");
  return p && *p ? p : "/usr/bin/python3";
}

int run(const std::string& command, std::string* output) {
  mb::testing::ProcessRun r = mb::testing::runCommand(command);
  if (output) *output = std::move(r.output);
  return r.status;
}

namespace {

Images make_images(int n, int h, int w) {
  Images im;
  im.count = n;
  im.height = h;
  im.width = w;
  im.pixels.resize(static_cast<std::size_t>(n) * h * w * 3);
  // Smooth gradients plus noise, so neighbouring pixels correlate as in photographs.
  std::uint32_t state = 12345;
  for (int i = 0; i < n; ++i)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) {
          state = state * 1664525u + 1013904223u;
          const int noise = static_cast<int>((state >> 24) % 64) - 32;
          const int base = (c == 0 ? x * 255 / w : c == 1 ? y * 255 / h : (x + y + 60 * i) % 256);
          im.pixels[((static_cast<std::size_t>(i) * h + y) * w + x) * 3 + c] =
              static_cast<std::uint8_t>(std::clamp(base + noise, 0, 255));
        }
  return im;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

const EncoderFixtures& fixtures() {
  // ctest runs every test in its own process (two at a time): the fixtures are made once, next to
  // the test executable, in a folder named for the script's content, under a file lock.
  static EncoderFixtures f;
  static std::string error;
  if (f.dir.empty() && error.empty()) {
    f.images = make_images(2, 64, 64);
    const std::string script = MB_SOURCE_DIR "/tests/encoder/make_fixtures.py";
    const std::string content = read_all(script);
    const std::string tag = std::to_string(std::hash<std::string>{}(content + read_all(__FILE__)) % 1000000007ull);
    const fs::path base = fs::read_symlink("/proc/self/exe").parent_path();
    const std::string dir = (base / ("encoder_fixtures_" + tag)).string();
    const std::string lock_path = (base / "encoder_fixtures.lock").string();
    const int lock = open(lock_path.c_str(), O_CREAT | O_RDWR, 0644);
    if (lock >= 0) flock(lock, LOCK_EX);
    std::error_code ec;
    if (!fs::is_directory(dir)) {
      for (const auto& e : fs::directory_iterator(base, ec)) {  // fixtures of older script versions
        if (e.path().filename().string().rfind("encoder_fixtures_", 0) == 0) fs::remove_all(e.path(), ec);
      }
      const std::string tmp = dir + ".tmp";
      fs::remove_all(tmp, ec);
      fs::create_directories(tmp);
      const std::string raw = tmp + "/images.u8";
      std::ofstream(raw, std::ios::binary)
          .write(reinterpret_cast<const char*>(f.images.pixels.data()), static_cast<std::streamsize>(f.images.pixels.size()));
      std::string out;
      const std::string cmd = python() + " " + script + " " + tmp + " " + raw + " 2 64 64";
      if (run(cmd, &out) != 0) {
        error = "fixture generation failed (" + cmd + "):\n" + out;
      } else {
        fs::rename(tmp, dir, ec);
        if (ec) error = "cannot rename " + tmp + ": " + ec.message();
      }
    }
    if (lock >= 0) close(lock);
    if (error.empty()) f.dir = dir;
  }
  if (!error.empty()) throw std::runtime_error(error);
  return f;
}

EncoderOptions testOptions(Backend backend, Precision precision) {
  EncoderOptions o;
  o.threads = 2;
  o.backend = backend;
  o.precision = precision;
  return o;
}

}  // namespace mb::test
