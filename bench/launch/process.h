#pragma once
// Child processes of the launchers: `bench run --cell K` on this machine, and SLURM's client
// commands (sbatch, squeue, sacct), each started from an argument vector (no shell).

#include <string>
#include <sys/types.h>
#include <vector>

namespace mb::bench {

/// What a finished command did.
struct CommandResult {
  int status = -1;     ///< exit status; 128 + N when killed by signal N; -1 when it could not start
  std::string output;  ///< its stdout (stderr too when asked)
};

/// Runs `argv` (argv[0] looked up in PATH), waits for it and returns its exit status and stdout,
/// stderr appended when `with_stderr` (else passed through).
CommandResult runCommand(const std::vector<std::string>& argv, bool with_stderr = false);

/// Starts `argv` with stdout and stderr written to `log_path` (truncated) and returns its pid;
/// throws std::runtime_error naming the log or the command when it cannot.
pid_t startLogged(const std::vector<std::string>& argv, const std::string& log_path);

/// The exit status of a waitpid status word: the exit code, or 128 + N after signal N.
int exitStatus(int wait_status);

/// The absolute path of `name` in PATH, or "" when it is not there.
std::string findInPath(const std::string& name);

/// The absolute path of the running executable (/proc/self/exe).
std::string selfExecutable();

}  // namespace mb::bench
