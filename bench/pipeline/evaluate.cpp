#include "bench/pipeline/evaluate.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cstring>
#include <stdexcept>

namespace mb::bench {

policy::CameraLayout cameraLayout(const Encoder& encoder, const TaskInfo& info) {
  return {static_cast<int64_t>(info.cameras.size()), encoder.embeddingSize()};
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

std::vector<float> stepEmbeddings(Encoder& encoder, const TaskInfo& info,
                                  const std::vector<const Observation*>& observations,
                                  const std::function<void(const Images&)>& on_batch, EvalResult* result) {
  using clock = std::chrono::steady_clock;
  const policy::CameraLayout layout = cameraLayout(encoder, info);
  const int64_t n = static_cast<int64_t>(observations.size());
  std::vector<float> embeddings(static_cast<size_t>(n * layout.embedDim()), 0.f);
  for (size_t c = 0; c < info.cameras.size(); ++c) {
    std::vector<cv::Mat> frames;
    for (const Observation* obs : observations) {
      auto it = obs->images.find(info.cameras[c]);
      if (it == obs->images.end() || it->second.empty())
        throw std::runtime_error("evaluation: task '" + info.id + "' returned no image of camera " + info.cameras[c]);
      frames.push_back(it->second);
    }
    const Images batch = toImages(frames);
    if (on_batch) on_batch(batch);
    const auto t0 = clock::now();
    const Features f = encoder.encode(batch.view());
    if (result) {
      result->encode_seconds += std::chrono::duration<double>(clock::now() - t0).count();
      result->encoded_frames += n;
    }
    layout.place(static_cast<int64_t>(c), f.values.data(), n, embeddings.data());
  }
  return embeddings;
}

std::vector<uint64_t> evaluationSeeds(uint64_t eval_seed, int run_seed, int episodes) {
  std::vector<uint64_t> seeds;
  for (int e = 0; e < episodes; ++e)
    seeds.push_back(eval_seed + static_cast<uint64_t>(run_seed) * 100000 + static_cast<uint64_t>(e));
  return seeds;
}

size_t bestEvaluation(const std::vector<Evaluation>& evaluations) {
  if (evaluations.empty()) throw std::invalid_argument("bestEvaluation: no evaluations");
  size_t best = evaluations.size() - 1;
  for (size_t i = 0; i < evaluations.size(); ++i)
    if (evaluations[i].result.successes > evaluations[best].result.successes) best = i;
  return best;
}

EvalInputs::EvalInputs(const EvalSetup& setup, const TaskInfo& info, size_t envs)
    : setup_(setup),
      info_(info),
      visual_(setup.encoder != nullptr && setup.spec.frames > 0),
      embed_dim_(visual_ ? cameraLayout(*setup.encoder, info).embedDim() : 0),
      history_(envs, policy::FrameHistory(setup.spec, embed_dim_)) {}

std::vector<float> EvalInputs::rows(const std::vector<size_t>& envs, const std::vector<const Observation*>& observations,
                                    const std::vector<bool>& fresh, EvalResult* result) {
  const int64_t n = static_cast<int64_t>(envs.size());
  if (observations.size() != envs.size() || fresh.size() != envs.size())
    throw std::invalid_argument("evaluation inputs: envs, observations and fresh differ in length");
  std::vector<float> embeddings;
  if (visual_) embeddings = stepEmbeddings(*setup_.encoder, info_, observations, setup_.on_batch, result);
  std::vector<float> rows;
  int64_t input_dim = 0;
  for (int64_t i = 0; i < n; ++i) {
    const Observation& obs = *observations[i];
    const float* emb = visual_ ? embeddings.data() + i * embed_dim_ : nullptr;
    policy::FrameHistory& h = history_.at(envs[i]);
    if (fresh[i]) h.reset(emb); else h.push(emb);
    const std::vector<float> state(obs.object_state.data(), obs.object_state.data() + obs.object_state.size());
    const std::vector<float> proprio(obs.proprio.data(), obs.proprio.data() + obs.proprio.size());
    if (i == 0) {
      input_dim = setup_.spec.inputDim(embed_dim_, static_cast<int64_t>(state.size()), static_cast<int64_t>(proprio.size()));
      rows.assign(static_cast<size_t>(n * input_dim), 0.f);
    }
    h.compose(state.data(), static_cast<int64_t>(state.size()), proprio.data(), static_cast<int64_t>(proprio.size()),
              rows.data() + i * input_dim);
  }
  return rows;
}

namespace {

// Steps env active[i] with action row i of `actions` (n x action_dim), each env on one thread of
// `threads` (envs and their renderers are independent); results in the order of `active`.
std::vector<StepResult> stepEnvs(std::vector<std::unique_ptr<Task>>& envs, const std::vector<size_t>& active,
                                 const std::vector<float>& actions, int64_t action_dim, int threads) {
  const int64_t n = static_cast<int64_t>(active.size());
  std::vector<StepResult> stepped(static_cast<size_t>(n));
  auto stepRange = [&](int64_t first, int64_t stride) {
    for (int64_t i = first; i < n; i += stride) {
      Eigen::VectorXd action(action_dim);
      for (int64_t j = 0; j < action_dim; ++j) action[j] = actions[i * action_dim + j];
      stepped[static_cast<size_t>(i)] = envs[active[i]]->step(action);
    }
  };
  const int64_t workers = std::clamp<int64_t>(threads, 1, n);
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
  return stepped;
}

// One env's episode in progress.
struct Slot {
  int episode = -1;  // -1: idle
  bool fresh = false;
  Observation obs;
};

}  // namespace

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
  const size_t n_envs = std::min(envs.size(), seeds.size());
  std::vector<Slot> slots(n_envs);
  EvalInputs inputs(setup, info, n_envs);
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
  for (;;) {
    active.clear();
    for (size_t e = 0; e < n_envs; ++e)
      if (slots[e].episode >= 0) active.push_back(e);
    if (active.empty()) break;
    std::vector<const Observation*> observations;
    std::vector<bool> fresh;
    for (size_t e : active) {
      observations.push_back(&slots[e].obs);
      fresh.push_back(slots[e].fresh);
      slots[e].fresh = false;
    }
    const std::vector<float> rows = inputs.rows(active, observations, fresh, &result);
    const int64_t n = static_cast<int64_t>(active.size());
    if (static_cast<int64_t>(rows.size()) != n * policy.config().input_dim)
      throw std::runtime_error("evaluation: task '" + info.id + "' gives inputs of " +
                               std::to_string(static_cast<int64_t>(rows.size()) / n) + " values but the policy takes " +
                               std::to_string(policy.config().input_dim));
    const std::vector<float> actions = policy.act(rows.data(), n);
    // The results are taken in env order, so episodes start on the same envs for any thread count.
    std::vector<StepResult> stepped = stepEnvs(envs, active, actions, policy.config().action_dim, setup.sim_threads);
    for (size_t i = 0; i < active.size(); ++i) {
      const size_t e = active[i];
      StepResult& r = stepped[i];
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
