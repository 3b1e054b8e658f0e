#pragma once
// Shared fixtures of the encoder tests: checkpoint files of every published structure and
// torchvision reference features, written by make_fixtures.py with Debian's python3-torch and
// torchvision into a folder beside the test executable (once per version of the script).

#include "encoder/encoder.h"

#include <string>

namespace mb::test {

/// The fixture folder and the images the references were computed on.
struct EncoderFixtures {
  std::string dir;
  Images images;  // 2 x 64 x 64 x 3, deterministic
  /// dir + "/" + name.
  std::string file(const std::string& name) const { return dir + "/" + name; }
};

/// Creates the fixtures on first use (about 20 s); throws std::runtime_error with Python's output
/// when they cannot be written.
const EncoderFixtures& fixtures();

/// The Python interpreter with torch and torchvision: $MB_PYTHON, else /usr/bin/python3.
std::string python();

/// Runs a shell command, returning its exit status; stdout and stderr go to `output` when given.
int run(const std::string& command, std::string* output = nullptr);

/// Options used throughout the tests: 2 threads, fp32, the given backend.
EncoderOptions testOptions(Backend backend = Backend::automatic, Precision precision = Precision::fp32);

}  // namespace mb::test
