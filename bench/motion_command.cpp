// `bench motion`: the study's Figure 7 for one task: the motion encoder's predicted frame-to-frame
// motion along an expert rollout, plotted over time beside the true end-effector motion.

#include "bench/command.h"

#include "common/temp_file.h"
#include "bench/cli/options.h"
#include "encoder/pretrain/pretrain.h"
#include "envs/tasks/registry.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace mb::bench {
namespace {

struct MotionArgs {
  std::string task, encoder, out, camera;
  std::string view = "full";
  bool mark = false;
  int size = 224;
  uint64_t seed = 0;
  int threads = 1;
};

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void motion(const MotionArgs& a) {
  const std::string prefix = "motion=";
  if (a.encoder.rfind(prefix, 0) != 0)
    throw std::invalid_argument("--encoder must be motion=CKPT (a checkpoint written by bench pretrain --objective motion)");
  const std::string ckpt = a.encoder.substr(prefix.size());
  const std::string state = ckpt + ".state";
  if (!fs::is_regular_file(state))
    throw std::runtime_error(state + ": not found: the motion head is kept in the .state file bench pretrain writes "
                             "beside the checkpoint");
  std::unique_ptr<Task> task = makeTask(a.task);
  RenderOptions opts;
  opts.view = parseView(a.view);
  opts.marker = a.mark;
  opts.width = opts.height = a.size;
  task->setRenderOptions(opts, false);
  const std::string cam = a.camera.empty() ? task->info().cameras.front() : a.camera;
  const Camera& camera = task->camera(cam);
  // World to OpenCV camera axes (x right, y down, z forward), as the motion targets are expressed.
  const Eigen::Matrix3d to_camera = Eigen::Vector3d(1, -1, -1).asDiagonal() * camera.view().linear();

  task->reset(a.seed);
  std::vector<std::uint8_t> frames;
  std::vector<Eigen::Vector3d> tcp;
  auto record = [&] {
    const cv::Mat img = task->render(cam);
    frames.insert(frames.end(), img.datastart, img.dataend);
    tcp.push_back(task->markerPoints().front());
  };
  record();
  for (int t = 0; t < task->maxPolicySteps(); ++t) {
    const StepResult r = task->step(task->expertAction());
    record();
    if (r.terminated || r.truncated) break;
  }
  const int n = static_cast<int>(tcp.size());
  const std::vector<float> predicted = predictMotion(state, frames.data(), n, a.size, a.size, a.threads);
  const int k = static_cast<int>(predicted.size() / (3 * (n - 1)));

  const std::string csv = fs::path(a.out).replace_extension(".csv").string();
  {
    TempFile csv_tmp(csv);
    std::ofstream out(csv_tmp.path());
    out << "step,pred_x_mm,pred_y_mm,pred_z_mm,true_x_mm,true_y_mm,true_z_mm\n";
    for (int t = 0; t + 1 < n; ++t) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int j = 0; j < k; ++j)
        for (int c = 0; c < 3; ++c) p[c] += predicted[(size_t(t) * k + j) * 3 + c] / k;
      const Eigen::Vector3d truth = to_camera * (tcp[t + 1] - tcp[t]);
      out << t + 1 << "," << 1000 * p.x() << "," << 1000 * p.y() << "," << 1000 * p.z() << "," << 1000 * truth.x() << ","
          << 1000 * truth.y() << "," << 1000 * truth.z() << "\n";
    }
    out.close();
    if (!out) throw std::runtime_error(csv + ": cannot write");
    csv_tmp.commit();
  }

  const std::string tmp = createTempFile(a.out, ".png");
  std::string script = "set terminal png size 900,750\nset output " + quoted(tmp) +
                       "\nset datafile separator ','\nset multiplot layout 3,1 title " +
                       quoted(a.task + ": predicted (mean of the K hand points) vs true end-effector motion per step") +
                       " noenhanced\nset grid\nset key outside right\n";
  const char* axes[3] = {"x (right)", "y (down)", "z (forward)"};
  for (int c = 0; c < 3; ++c) {
    script += std::string("set ylabel '") + axes[c] + ", mm'\n" + (c == 2 ? "set xlabel 'policy step'\n" : "") + "plot " +
              quoted(csv) + " every ::1 using 1:" + std::to_string(2 + c) + " with linespoints lw 2 title 'predicted', '' every ::1 using 1:" +
              std::to_string(5 + c) + " with lines lw 2 dt 2 title 'true'\n";
  }
  script += "unset multiplot\n";
  FILE* gp = popen("gnuplot 2>&1", "w");
  if (!gp) throw std::runtime_error("cannot start gnuplot (install gnuplot-nox: tools/setup)");
  std::fwrite(script.data(), 1, script.size(), gp);
  const int status = pclose(gp);
  if (status != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("gnuplot failed writing " + a.out + " (install gnuplot-nox: tools/setup)");
  }
  fs::rename(tmp, a.out);
  std::cout << a.task << ": " << n - 1 << " steps; plot " << a.out << ", values " << csv << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<MotionArgs>();
  CLI::App* cmd = app.add_subcommand("motion", "Figure 7: predicted frame-to-frame motion of a motion encoder along an expert rollout");
  cmd->add_option("--task", a->task, "task id")->required();
  cmd->add_option("--encoder", a->encoder, "motion=CKPT, a checkpoint of bench pretrain --objective motion (its .state holds the head)")
      ->required();
  cmd->add_option("--view", a->view, "full or no-robot")->capture_default_str();
  cmd->add_flag("--mark", a->mark, "draw the red end-effector marker");
  cmd->add_option("--size", a->size, "image size (pixels)")->capture_default_str()->check(CLI::Range(8, 1024));
  cmd->add_option("--seed", a->seed, "episode seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--camera", a->camera, "camera (default: the task's first)");
  cmd->add_option("--threads", a->threads, "threads of the forward pass")->capture_default_str();
  cmd->add_option("--out", a->out, "PNG to write (values go to the .csv beside it)")->required();
  cmd->callback([a]() { motion(*a); });
});

}  // namespace
}  // namespace mb::bench
