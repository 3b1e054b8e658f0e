// `bench render`: PNG images of every camera of a task after reset(seed), optionally after some
// steps of its scripted expert.

#include "bench/command.h"
#include "bench/cli/options.h"
#include "envs/tasks/registry.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mb::bench {
namespace {

struct RenderArgs {
  std::string task;
  ViewOptions view;
  uint64_t seed = 0;
  int expert_steps = 0;  ///< policy steps of the scripted expert to run after reset
  bool depth = false, segmentation = false;
  std::string out;
};

void writePng(const fs::path& path, const cv::Mat& image) {
  std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 3};
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image, params);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write '" + path.string() + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write '" + path.string() + "'");
  std::cout << path.string() << "\n";
}

/// Depth in meters -> 16-bit millimeters (saturating at 65535 mm; background is the far plane).
cv::Mat depthMillimeters(const cv::Mat& depth_m) {
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16UC1, 1000.0);  // rounds and saturates
  return mm;
}

/// (body, link) per pixel -> a color per pair (BGR for imwrite); background black.
cv::Mat colorizeSegmentation(const cv::Mat& seg) {
  cv::Mat out(seg.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int y = 0; y < seg.rows; ++y) {
    const cv::Vec2i* in = seg.ptr<cv::Vec2i>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < seg.cols; ++x) {
      if (in[x][0] < 0) continue;
      uint32_t h = static_cast<uint32_t>(in[x][0]) * 2654435761u ^ (static_cast<uint32_t>(in[x][1]) + 1u) * 40503u;
      h ^= h >> 15;
      h *= 2246822519u;
      h ^= h >> 13;
      // Keep colors bright enough to tell apart from the black background.
      o[x] = cv::Vec3b(64 + (h & 0xBF), 64 + ((h >> 8) & 0xBF), 64 + ((h >> 16) & 0xBF));
    }
  }
  return out;
}

void run(const RenderArgs& args) {
  RenderOptions options = args.view.renderOptions();
  if (args.out.empty()) throw std::invalid_argument("--out DIR is required");
  std::unique_ptr<Task> task = makeTask(args.task);
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (!fs::is_directory(args.out))
    throw std::runtime_error("cannot create output directory '" + args.out + "'" + (ec ? ": " + ec.message() : ""));
  // Rendering only at the end: the expert's steps run with rendering off (the state is the same).
  task->setRenderOptions(options, false);
  task->reset(args.seed);
  for (int k = 0; k < args.expert_steps; ++k) {
    const StepResult r = task->step(task->expertAction());
    if (r.terminated || r.truncated) {
      std::cout << args.task << ": the episode of seed " << args.seed << " ended after " << k + 1
                << " expert steps; rendering that state\n";
      break;
    }
  }
  task->setRenderOptions(options, true);
  const std::string suffix = "_" + viewName(options.view) + (options.marker ? "_marker" : "");
  for (const std::string& camera : task->info().cameras) {
    const std::string stem = fileStem(args.task) + "_" + camera + suffix;
    cv::Mat rgb = task->render(camera);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    writePng(fs::path(args.out) / (stem + ".png"), bgr);
    if (args.depth) {
      cv::Mat depth = task->renderer().depth(task->world(), task->camera(camera), options);
      writePng(fs::path(args.out) / (stem + "_depth.png"), depthMillimeters(depth));
    }
    if (args.segmentation) {
      cv::Mat seg = task->renderer().segmentation(task->world(), task->camera(camera), options);
      writePng(fs::path(args.out) / (stem + "_segmentation.png"), colorizeSegmentation(seg));
    }
  }
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render every camera of a task after reset(seed), or after N expert steps, to PNG files");
  cmd->add_option("--task", args->task, "task id, e.g. metaworld/drawer-close (see `bench tasks`)")->required();
  args->view.addTo(*cmd);
  cmd->add_option("--seed", args->seed, "episode seed passed to reset()")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--expert-steps", args->expert_steps,
                  "policy steps of the task's scripted expert to run after reset before rendering (stops early "
                  "when the episode ends)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--depth", args->depth, "also write the depth image as 16-bit PNG in millimeters (<stem>_depth.png)");
  cmd->add_flag("--segmentation", args->segmentation,
                "also write the segmentation, one color per (body, link), background black (<stem>_segmentation.png)");
  cmd->add_option("--out", args->out, "output directory (created if missing)")->required();
  cmd->footer(
      "Files: DIR/<task with / replaced by _>_<camera>_<view>[_marker].png, e.g.\n"
      "  metaworld_drawer-close_corner_full.png");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
