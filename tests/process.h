#pragma once
// Runs a command (or the bench executable, MB_BENCH_EXE) as a child process, for the tests of
// command lines: the one process runner of every test folder.

#include <array>
#include <csignal>
#include <cstdio>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

/// Runs `command` as runCommand does, with every file it writes limited to `max_file_bytes`
/// (RLIMIT_FSIZE) and SIGXFSZ ignored: a write past the limit fails with EFBIG ("File too large"),
/// as a write to a full disk fails with ENOSPC, deterministically and without root.
inline ProcessRun runCommandWithFileLimit(const std::string& command, rlim_t max_file_bytes) {
  ProcessRun run;
  int fds[2];
  if (pipe(fds) != 0) return run;
  const std::string line = command + " 2>&1";
  const pid_t pid = fork();
  if (pid < 0) return run;
  if (pid == 0) {  // only async-signal-safe calls until exec
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{max_file_bytes, max_file_bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::array<char, 4096> buf;
  ssize_t n;
  while ((n = read(fds[0], buf.data(), buf.size())) > 0) run.output.append(buf.data(), static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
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
