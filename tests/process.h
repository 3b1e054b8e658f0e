#pragma once
// Runs a command (or the bench executable, MB_BENCH_EXE) as a child process, for the tests of
// command lines: the one process runner of every test folder.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace mb::testing {

/// What a child process did.
struct ProcessRun {
  int status = -1;     ///< exit status, -1 if it could not start or did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` through /bin/sh with stderr joined to stdout, and waits for it.
inline ProcessRun runCommand(const std::string& command) {
  ProcessRun run;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

#ifdef MB_BENCH_EXE
/// Runs `bench ARGS`, with `environment` (e.g. "MB_ASSETS=/x ") before it.
inline ProcessRun runBench(const std::string& args, const std::string& environment = "") {
  return runCommand(environment + "'" + std::string(MB_BENCH_EXE) + "' " + args);
}
#endif

}  // namespace mb::testing
