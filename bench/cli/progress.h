#pragma once
// A progress bar for long runs: label, done/total, rate per second and ETA.
// On a terminal it is redrawn in place; otherwise it prints a plain line every ~5 %.
// Wall-clock time is used for display only, never for decisions. Inside a main job
// (tools/run-default) every bar is prefixed with the job's stage and its time so far.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace mb::bench {

/// Where a bar stands in the main job that runs it: tools/run-default exports MB_JOB_STAGE (e.g.
/// "run-default stage 7 of 10: benchmark sweep") and MB_JOB_START (the job's start, seconds since the
/// Unix epoch) before each command it runs.
struct JobContext {
  std::string stage;            ///< empty outside a main job
  double start_epoch_s = -1;    ///< negative when unknown
};

/// The JobContext of this process's environment (empty stage when MB_JOB_STAGE is unset or empty).
JobContext jobContextFromEnvironment();

/// The prefix of a bar inside a job, "[STAGE, M:SS into the job] " (without the time when the
/// start is unknown), or "" outside one; `now_epoch_s` in seconds since the Unix epoch.
std::string formatJobPrefix(const JobContext& job, double now_epoch_s);

class Progress {
 public:
  enum class Mode { Auto, Tty, Lines, Off };

  /// Writes to `out` (stderr by default). Auto picks Tty when `out` is a terminal, Lines otherwise.
  Progress(std::string label, int64_t total, Mode mode = Mode::Auto, std::FILE* out = stderr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Counts `n` more items done (thread-safe).
  void advance(int64_t n = 1);
  /// Draws the final state and ends the line (called by the destructor if not called before).
  void finish();

  int64_t done() const;
  Mode mode() const { return mode_; }

  /// The text of one update, e.g. "demos [#####.....] 5/10 2.5/s ETA 0:02" (for tests).
  static std::string format(const std::string& label, int64_t done, int64_t total, double elapsed_s,
                            int bar_width = 24);

 private:
  void draw(bool final_line);

  std::string label_;
  JobContext job_;
  int64_t total_;
  Mode mode_;
  std::FILE* out_;
  mutable std::mutex mutex_;
  int64_t done_ = 0;
  int64_t next_line_at_ = 0;  // Lines mode: the count at which the next line is printed
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

/// Formats a duration in seconds as "m:ss" or "h:mm:ss" ("?" when not finite).
std::string formatDuration(double seconds);

}  // namespace mb::bench
