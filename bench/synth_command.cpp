// `bench synth`: synthetic egocentric clips (a floating hand manipulating objects, rendered with
// the hand removed) written as a clip dataset.

#include "bench/command.h"
#include "bench/cli/progress.h"
#include "encoder/datasets/clip_dataset.h"
#include "envs/synth/synth_clip.h"

#include <atomic>
#include <condition_variable>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

namespace mb::bench {
namespace {

struct SynthArgs {
  int clips = 64;
  uint64_t seed = 0;
  int threads = 0;
  std::string out;
  SynthOptions options;
};

void synth(const SynthArgs& a) {
  if (a.clips <= 0) throw std::invalid_argument("--clips must be positive");
  ClipDataset dataset = ClipDataset::create(a.out, synthKeypoints(), synthVerbs());
  const int threads = std::max(1, std::min(a.clips, a.threads > 0 ? a.threads : int(std::thread::hardware_concurrency())));
  // Clip i has seed + i and verb i mod 8; clips are made in parallel and written in order.
  std::vector<std::unique_ptr<Clip>> made(a.clips);
  std::atomic<int> next{0};
  std::mutex mutex;
  std::condition_variable ready;
  std::string error;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (int i = next++; i < a.clips; i = next++) {
        try {
          auto clip = std::make_unique<Clip>(
              makeSynthClip(a.seed + i, i % static_cast<int>(synthVerbs().size()), a.options));
          std::lock_guard<std::mutex> lock(mutex);
          made[i] = std::move(clip);
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(mutex);
          if (error.empty()) error = e.what();
          next = a.clips;
        }
        ready.notify_all();
      }
    });
  Progress progress("synth", a.clips);
  for (int i = 0; i < a.clips; ++i) {
    std::unique_ptr<Clip> clip;
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait(lock, [&] { return made[i] || !error.empty(); });
      if (!error.empty()) break;
      clip = std::move(made[i]);
    }
    try {
      dataset.write(*clip);
    } catch (const std::exception& e) {  // stop the workers and join them (leaving them joinable aborted)
      std::lock_guard<std::mutex> lock(mutex);
      error = e.what();
      next = a.clips;
      break;
    }
    progress.advance();
  }
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  progress.finish();
  std::cout << "wrote " << a.clips << " clips (" << a.options.frames << " frames of " << a.options.size << "x"
            << a.options.size << ", K = " << synthKeypoints() << ") to " << a.out << "\n";
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth", "Synthetic egocentric clips: a floating hand manipulating objects (docs/clips.md)");
  cmd->add_option("--clips", a->clips, "number of clips (verbs cycle through open, close, push, pick, place, pour, turn, slide)")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the first clip (clip i uses seed + i)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--frames", a->options.frames, "frames per clip")->capture_default_str()->check(CLI::Range(2, 1000));
  cmd->add_option("--size", a->options.size, "square image side, pixels")->capture_default_str()->check(CLI::Range(8, 1024));
  cmd->add_flag("--draw-hand", a->options.draw_hand, "also store the frames with the hand drawn");
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_option("--out", a->out, "clip dataset folder to write")->required();
  cmd->callback([a]() { synth(*a); });
});

}  // namespace
}  // namespace mb::bench
