// `bench video`: one expert episode as an MP4 file.

#include "bench/command.h"

#include "common/temp_file.h"
#include "bench/cli/options.h"
#include "envs/tasks/registry.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mb::bench {
namespace {

struct VideoArgs {
  std::string task, policy = "expert", camera, out;
  ViewOptions view;
  uint64_t seed = 0;
};


void run(const VideoArgs& args) {
  RenderOptions options = args.view.renderOptions();
  if (args.policy != "expert") throw std::invalid_argument("unknown policy '" + args.policy + "' (available: expert)");
  fs::path out(args.out);
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext != ".mp4") throw std::invalid_argument("--out must name a .mp4 file, got '" + args.out + "'");
  std::unique_ptr<Task> task = makeTask(args.task);
  const TaskInfo& info = task->info();
  std::string camera = args.camera.empty() ? info.cameras.at(0) : args.camera;
  bool known = false;
  std::string names;
  for (const Camera& c : task->cameras()) {
    known = known || c.name == camera;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  if (!known) throw std::invalid_argument("task '" + info.id + "' has no camera '" + camera + "' (cameras: " + names + ")");
  if (info.env_step_seconds <= 0 || info.action_repeat < 1)
    throw std::runtime_error("task '" + info.id + "' reports no env step duration; cannot choose a frame rate");
  const double fps = 1.0 / (info.env_step_seconds * info.action_repeat);

  std::error_code ec;
  if (out.has_parent_path() && !fs::exists(out.parent_path(), ec)) fs::create_directories(out.parent_path(), ec);
  // out/name.mp4 -> out/name.mp4.tmp.<pid>.<n>.mp4, created exclusively (the container is chosen
  // from the extension); removed unless the video is complete.
  const std::string tmp = createTempFile(out.string(), out.extension().string());
  struct Cleanup {
    std::string path;
    bool keep = false;
    ~Cleanup() {
      if (!keep) std::remove(path.c_str());
    }
  } cleanup{tmp};
  const int fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  const cv::Size size(options.width, options.height);
  cv::VideoWriter writer;
  // FFmpeg writes MP4; other backends (GStreamer) only as a fallback.
  if (!writer.open(tmp, cv::CAP_FFMPEG, fourcc, fps, size, true)) writer.open(tmp, fourcc, fps, size, true);
  if (!writer.isOpened())
    throw std::runtime_error("cannot open video file '" + tmp + "' for writing (mp4v, " + std::to_string(options.width) +
                             "x" + std::to_string(options.height) + "): check that the directory is writable");

  // An observation camera comes with each observation; any other camera is rendered on demand.
  const bool observed = std::find(info.cameras.begin(), info.cameras.end(), camera) != info.cameras.end();
  task->setRenderOptions(options, observed);
  auto frame = [&](const Observation& obs) {
    cv::Mat rgb = observed ? obs.images.at(camera) : task->render(camera);
    if (rgb.size() != cv::Size(options.width, options.height) || rgb.type() != CV_8UC3)
      throw std::runtime_error("camera '" + camera + "' gave an image of the wrong size or type");
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    writer.write(bgr);
  };
  frame(task->reset(args.seed));
  int steps = 0;
  bool done = false;
  while (!done) {
    StepResult r = task->step(task->expertAction());
    ++steps;
    frame(r.observation);
    done = r.terminated || r.truncated;
    if (!done && steps > 2 * task->maxPolicySteps() + 10) throw std::runtime_error("task '" + info.id + "' never ended its episode");
  }
  writer.release();
  fs::rename(tmp, out, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + args.out + "': " + ec.message());
  cleanup.keep = true;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.3g", fps);
  std::cout << args.out << ": " << steps + 1 << " frames at " << rate << " fps, camera " << camera << ", seed "
            << args.seed << ", episode " << (task->episodeSuccess() ? "succeeded" : "failed") << " after " << steps
            << " policy steps\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<VideoArgs>();
  auto* cmd = app.add_subcommand("video", "Record one episode of a policy as an MP4 video");
  cmd->add_option("--task", args->task, "task id (see `bench tasks`)")->required();
  cmd->add_option("--policy", args->policy, "policy to run: expert (the task's scripted expert)")->capture_default_str();
  args->view.addTo(*cmd);
  cmd->add_option("--seed", args->seed, "episode seed passed to reset()")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--camera", args->camera, "camera to film (default: the task's first observation camera)");
  cmd->add_option("--out", args->out, "output .mp4 file (written to NAME.tmp.<pid>.<n>.mp4, renamed when complete)")->required();
  cmd->footer("One frame after reset and one after each policy step, at 1 / (env step seconds * action repeat) fps,\n"
              "codec mp4v.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
