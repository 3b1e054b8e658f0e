#pragma once
// Runs the bench executable (MB_BENCH_EXE) as a child process, for tests of the command line.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace mb::testing {

struct BenchRun {
  int status = -1;     ///< exit status, -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// Runs `bench ARGS` through the shell, with `environment` (e.g. "MB_ASSETS=/x ") before it.
inline BenchRun runBench(const std::string& args, const std::string& environment = "") {
  const std::string command = environment + "'" + std::string(MB_BENCH_EXE) + "' " + args + " 2>&1";
  BenchRun run;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace mb::testing
