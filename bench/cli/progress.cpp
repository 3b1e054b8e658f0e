#include "bench/cli/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

namespace mb::bench {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

JobContext jobContextFromEnvironment() {
  JobContext job;
  if (const char* stage = std::getenv("MB_JOB_STAGE")) job.stage = stage;
  if (const char* start = std::getenv("MB_JOB_START")) {
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end != start && *end == '\0' && std::isfinite(v) && v >= 0) job.start_epoch_s = v;
  }
  return job;
}

std::string formatJobPrefix(const JobContext& job, double now_epoch_s) {
  if (job.stage.empty()) return "";
  std::string text = "[" + job.stage;
  if (job.start_epoch_s >= 0 && now_epoch_s >= job.start_epoch_s)
    text += ", " + formatDuration(now_epoch_s - job.start_epoch_s) + " into the job";
  return text + "] ";
}

std::string Progress::format(const std::string& label, int64_t done, int64_t total, double elapsed_s,
                             int bar_width) {
  std::string text = label + " ";
  if (total > 0 && bar_width > 0) {
    int filled = static_cast<int>(std::min<int64_t>(bar_width, done * bar_width / total));
    text += "[" + std::string(filled, '#') + std::string(bar_width - filled, '.') + "] ";
  }
  text += std::to_string(done) + "/" + std::to_string(total);
  char buf[64];
  double rate = elapsed_s > 0 ? done / elapsed_s : 0;
  if (done > 0 && elapsed_s > 0) {
    std::snprintf(buf, sizeof buf, rate >= 10 ? " %.0f/s" : " %.2f/s", rate);
    text += buf;
    if (done < total) text += " ETA " + formatDuration((total - done) / rate);
  } else {
    text += " -/s";
  }
  if (done >= total) text += " in " + formatDuration(elapsed_s);
  return text;
}

Progress::Progress(std::string label, int64_t total, Mode mode, std::FILE* out)
    : label_(std::move(label)), job_(jobContextFromEnvironment()), total_(std::max<int64_t>(total, 0)), mode_(mode), out_(out) {
  if (mode_ == Mode::Auto) mode_ = (out_ && isatty(fileno(out_))) ? Mode::Tty : Mode::Lines;
  if (!out_) mode_ = Mode::Off;
  start_ = last_draw_ = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::Tty) draw(false);
  next_line_at_ = std::max<int64_t>(1, (total_ + 19) / 20);
}

Progress::~Progress() { finish(); }

int64_t Progress::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void Progress::advance(int64_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  done_ += n;
  if (mode_ == Mode::Tty) {
    auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ >= std::chrono::milliseconds(100) || done_ >= total_) draw(false);
  } else if (mode_ == Mode::Lines) {
    if (done_ >= next_line_at_ && done_ < total_) {
      draw(false);
      int64_t step = std::max<int64_t>(1, (total_ + 19) / 20);
      while (next_line_at_ <= done_) next_line_at_ += step;
    }
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (mode_ != Mode::Off) draw(true);
}

void Progress::draw(bool final_line) {
  auto now = std::chrono::steady_clock::now();
  last_draw_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  const double now_epoch_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::string text = formatJobPrefix(job_, now_epoch_s) + format(label_, done_, total_, elapsed);
  if (mode_ == Mode::Tty) {
    std::fprintf(out_, "\r%s\033[K%s", text.c_str(), final_line ? "\n" : "");
  } else {
    std::fprintf(out_, "%s\n", text.c_str());
  }
  std::fflush(out_);
}

}  // namespace mb::bench
