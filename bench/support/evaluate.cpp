#include "bench/support/evaluate.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cstring>
#include <stdexcept>

namespace mb::bench {

int64_t observationEmbedDim(const Encoder& encoder, const TaskInfo& info) {
  return encoder.embeddingSize() * static_cast<int64_t>(info.cameras.size());
}

Images toImages(const std::vector<cv::Mat>& frames) {
  Images im;
  if (frames.empty()) return im;
  im.count = static_cast<int64_t>(frames.size());
  im.height = frames[0].rows;
  im.width = frames[0].cols;
  im.pixels.resize(static_cast<size_t>(im.count * im.height * im.width * 3));
  for (size_t i = 0; i < frames.size(); ++i) {
    const cv::Mat& f = frames[i];
    if (f.type() != CV_8UC3 || f.rows != im.height || f.cols != im.width)
      throw std::invalid_argument("toImages: frame " + std::to_string(i) + " is not " + std::to_string(im.width) + "x" +
                                  std::to_string(im.height) + " RGB");
    uint8_t* dst = im.pixels.data() + i * im.height * im.width * 3;
    for (int r = 0; r < f.rows; ++r) std::memcpy(dst + r * im.width * 3, f.ptr<uint8_t>(r), im.width * 3);
  }
  return im;
}

EvalResult evaluatePolicy(std::vector<std::unique_ptr<Task>>& envs, const EvalSetup& setup,
                          const policy::BcPolicy& policy, const std::vector<uint64_t>& seeds,
                          const std::function<void()>& on_episode) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  if (envs.empty()) throw std::invalid_argument("evaluatePolicy: no environments");
  const TaskInfo info = envs[0]->info();
  if (policy.config().action_dim != info.action_dim)
    throw std::invalid_argument("evaluation: the policy gives " + std::to_string(policy.config().action_dim) +
                                " action values but '" + info.id + "' takes " + std::to_string(info.action_dim));
  const bool visual = setup.encoder != nullptr && setup.spec.frames > 0;
  const int64_t embed_dim = visual ? observationEmbedDim(*setup.encoder, info) : 0;
  const int64_t per_cam = visual ? setup.encoder->embeddingSize() : 0;

  struct Slot {
    int episode = -1;  // -1: idle
    bool fresh = false;
    Observation obs;
  };
  const size_t n_envs = std::min(envs.size(), seeds.size());
  std::vector<Slot> slots(n_envs);
  std::vector<policy::FrameHistory> history(n_envs, policy::FrameHistory(setup.spec, embed_dim));
  for (size_t e = 0; e < n_envs; ++e) envs[e]->setRenderOptions(setup.render, visual);

  EvalResult result;
  result.seeds = seeds;
  result.success.assign(seeds.size(), 0);
  size_t next = 0;
  auto startEpisode = [&](size_t e) {
    if (next >= seeds.size()) {
      slots[e].episode = -1;
      return;
    }
    slots[e].episode = static_cast<int>(next);
    slots[e].fresh = true;
    slots[e].obs = envs[e]->reset(seeds[next]);
    ++next;
  };
  for (size_t e = 0; e < n_envs; ++e) startEpisode(e);

  std::vector<size_t> active;
  std::vector<float> rows, embeddings, state, proprio;
  for (;;) {
    active.clear();
    for (size_t e = 0; e < n_envs; ++e)
      if (slots[e].episode >= 0) active.push_back(e);
    if (active.empty()) break;
    const int64_t n = static_cast<int64_t>(active.size());

    // One encoder batch per camera over all running envs.
    if (visual) {
      embeddings.assign(static_cast<size_t>(n * embed_dim), 0.f);
      for (size_t c = 0; c < info.cameras.size(); ++c) {
        std::vector<cv::Mat> frames;
        for (size_t e : active) {
          auto it = slots[e].obs.images.find(info.cameras[c]);
          if (it == slots[e].obs.images.end() || it->second.empty())
            throw std::runtime_error("evaluation: task '" + info.id + "' returned no image of camera " + info.cameras[c]);
          frames.push_back(it->second);
        }
        const Images batch = toImages(frames);
        if (setup.on_batch) setup.on_batch(batch);
        const auto t0 = clock::now();
        const Features f = setup.encoder->encode(batch.view());
        result.encode_seconds += std::chrono::duration<double>(clock::now() - t0).count();
        result.encoded_frames += n;
        for (int64_t i = 0; i < n; ++i)
          std::memcpy(embeddings.data() + i * embed_dim + c * per_cam, f.row(i), per_cam * sizeof(float));
      }
    }

    int64_t input_dim = 0;
    for (int64_t i = 0; i < n; ++i) {
      Slot& s = slots[active[i]];
      const float* emb = visual ? embeddings.data() + i * embed_dim : nullptr;
      auto& h = history[active[i]];
      if (s.fresh) h.reset(emb); else h.push(emb);
      s.fresh = false;
      state.assign(s.obs.object_state.data(), s.obs.object_state.data() + s.obs.object_state.size());
      proprio.assign(s.obs.proprio.data(), s.obs.proprio.data() + s.obs.proprio.size());
      if (i == 0) {
        input_dim = setup.spec.inputDim(embed_dim, static_cast<int64_t>(state.size()), static_cast<int64_t>(proprio.size()));
        if (input_dim != policy.config().input_dim)
          throw std::runtime_error("evaluation: task '" + info.id + "' gives inputs of " + std::to_string(input_dim) +
                                   " values but the policy takes " + std::to_string(policy.config().input_dim));
        rows.assign(static_cast<size_t>(n * input_dim), 0.f);
      }
      h.compose(state.data(), static_cast<int64_t>(state.size()), proprio.data(), static_cast<int64_t>(proprio.size()),
                rows.data() + i * input_dim);
    }

    const std::vector<float> actions = policy.act(rows.data(), n);
    const int64_t a = policy.config().action_dim;
    // Step the running envs, each on one thread (envs and their renderers are independent); the
    // results are then taken in env order, so episodes start on the same envs for any count.
    std::vector<StepResult> stepped(static_cast<size_t>(n));
    auto stepRange = [&](int64_t first, int64_t stride) {
      for (int64_t i = first; i < n; i += stride) {
        Eigen::VectorXd action(a);
        for (int64_t j = 0; j < a; ++j) action[j] = actions[i * a + j];
        stepped[static_cast<size_t>(i)] = envs[active[i]]->step(action);
      }
    };
    const int64_t workers = std::clamp<int64_t>(setup.sim_threads, 1, n);
    {
      std::vector<std::thread> pool;
      std::vector<std::exception_ptr> errors(static_cast<size_t>(workers));
      for (int64_t t = 1; t < workers; ++t)
        pool.emplace_back([&, t] {
          try {
            stepRange(t, workers);
          } catch (...) {
            errors[static_cast<size_t>(t)] = std::current_exception();
          }
        });
      try {
        stepRange(0, workers);
      } catch (...) {
        errors[0] = std::current_exception();
      }
      for (auto& th : pool) th.join();
      for (auto& err : errors)
        if (err) std::rethrow_exception(err);
    }
    for (int64_t i = 0; i < n; ++i) {
      const size_t e = active[i];
      StepResult& r = stepped[static_cast<size_t>(i)];
      ++result.policy_steps;
      if (r.terminated || r.truncated) {
        const int ep = slots[e].episode;
        result.success[ep] = envs[e]->episodeSuccess() ? 1 : 0;
        result.successes += result.success[ep];
        if (on_episode) on_episode();
        startEpisode(e);
      } else {
        slots[e].obs = std::move(r.observation);
      }
    }
  }
  result.seconds = std::chrono::duration<double>(clock::now() - start).count();
  return result;
}

}  // namespace mb::bench
