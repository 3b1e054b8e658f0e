// The only libtorch translation unit of the policy library.

#include "policy/bc_policy.h"

#include "common/input_file.h"
#include "common/temp_file.h"

#include "encoder/cpu_threads.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <stdexcept>
#include <thread>

namespace mb::policy {

std::string to_string(Head h) { return h == Head::protocol ? "protocol" : "r3m"; }

Head parseHead(const std::string& s) {
  if (s == "protocol") return Head::protocol;
  if (s == "r3m") return Head::r3m;
  throw std::invalid_argument("unknown policy head '" + s + "' (expected protocol or r3m)");
}

namespace {

// Widths of the hidden layers of each head, input side first.
std::vector<int64_t> hiddenSizes(Head head) {
  return head == Head::protocol ? std::vector<int64_t>{512, 256, 128} : std::vector<int64_t>{256, 256};
}

constexpr int64_t kFormatMagic = 0x6D62706F6C696379;  // "mbpolicy"

// A head's parameters and buffers, kept as a module so that save/load see named tensors. The
// computation is forward() and backward() below.
struct NetImpl : torch::nn::Module {
  explicit NetImpl(const PolicyConfig& c) {
    const int64_t d = c.input_dim;
    in_mean = register_buffer("in_mean", torch::zeros({d}));
    in_std = register_buffer("in_std", torch::ones({d}));
    if (c.head == Head::protocol)
      ln = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
    else
      bn = register_module("norm", torch::nn::BatchNorm1d(d));
    int64_t in = d;
    for (int64_t h : hiddenSizes(c.head)) {
      layers.push_back(torch::nn::Linear(in, h));
      mlp->push_back(layers.back());
      mlp->push_back(torch::nn::ReLU());
      in = h;
    }
    layers.push_back(torch::nn::Linear(in, c.action_dim));
    mlp->push_back(layers.back());
    register_module("mlp", mlp);
    torch::NoGradGuard guard;
    for (auto& lin : layers) {
      torch::nn::init::orthogonal_(lin->weight);
      torch::nn::init::zeros_(lin->bias);
    }
  }
  torch::Tensor in_mean, in_std;
  torch::nn::LayerNorm ln{nullptr};
  torch::nn::BatchNorm1d bn{nullptr};
  torch::nn::Sequential mlp;
  std::vector<torch::nn::Linear> layers;  ///< the Linear layers of `mlp`, input first
};
TORCH_MODULE(Net);

constexpr double kNormEps = 1e-5;      // LayerNorm's and BatchNorm1d's epsilon
constexpr double kBnMomentum = 0.1;    // BatchNorm1d's running-statistics momentum
constexpr double kBeta1 = 0.9, kBeta2 = 0.999, kAdamEps = 1e-8;  // Adam's defaults

// What a forward pass keeps for the backward pass.
struct Activations {
  torch::Tensor normed;              // input after standardization and normalization, before the affine
  std::vector<torch::Tensor> input;  // input of each Linear layer (after the affine, then after each ReLU)
};

// The head on x (rows x input_dim): standardization, LayerNorm or BatchNorm1d (batch statistics
// when `training`, which also updates the running ones), the MLP, tanh. The operations are written
// out (rather than run through the modules and autograd) so that training can run its own
// backward pass, one head per thread. `keep` receives what backward() needs. No grad mode.
torch::Tensor forward(NetImpl& n, const torch::Tensor& x, bool training, Activations* keep) {
  torch::Tensor z = (x - n.in_mean) / n.in_std, normed, weight, bias;
  if (n.ln) {
    const torch::Tensor centered = z - z.mean(1, /*keepdim=*/true);
    normed = centered * torch::rsqrt(centered.pow(2).mean(1, /*keepdim=*/true) + kNormEps);
    weight = n.ln->weight;
    bias = n.ln->bias;
  } else {
    torch::Tensor mean, var;
    if (training) {
      mean = z.mean(0);
      var = (z - mean).pow(2).mean(0);
      const double rows = static_cast<double>(z.size(0));
      n.bn->running_mean.mul_(1 - kBnMomentum).add_(mean, kBnMomentum);
      n.bn->running_var.mul_(1 - kBnMomentum).add_(var, kBnMomentum * rows / std::max(1.0, rows - 1));
      n.bn->num_batches_tracked.add_(1);
    } else {
      mean = n.bn->running_mean;
      var = n.bn->running_var;
    }
    normed = (z - mean) * torch::rsqrt(var + kNormEps);
    weight = n.bn->weight;
    bias = n.bn->bias;
  }
  torch::Tensor h = normed * weight + bias;
  if (keep) {
    keep->normed = normed;
    keep->input.clear();
  }
  for (size_t i = 0; i < n.layers.size(); ++i) {
    if (keep) keep->input.push_back(h);
    h = torch::addmm(n.layers[i]->bias, h, n.layers[i]->weight.t());
    h = i + 1 < n.layers.size() ? torch::relu(h) : torch::tanh(h);
  }
  return h;
}

// The parameters of a head in a fixed order: the norm's weight and bias, then each Linear's weight
// and bias.
std::vector<torch::Tensor> parameterList(NetImpl& n) {
  std::vector<torch::Tensor> p;
  if (n.ln) {
    p = {n.ln->weight, n.ln->bias};
  } else {
    p = {n.bn->weight, n.bn->bias};
  }
  for (auto& l : n.layers) {
    p.push_back(l->weight);
    p.push_back(l->bias);
  }
  return p;
}

// Gradients of the mean squared error between out (= forward(x)) and y, in parameterList order.
std::vector<torch::Tensor> backward(NetImpl& n, const Activations& act, const torch::Tensor& out,
                                    const torch::Tensor& y) {
  const size_t layers = n.layers.size();
  std::vector<torch::Tensor> grads(2 + 2 * layers);
  torch::Tensor d = (out - y) * (2.0 / static_cast<double>(out.numel())) * (1 - out * out);  // through tanh
  for (size_t i = layers; i-- > 0;) {
    grads[2 + 2 * i] = d.t().mm(act.input[i]);
    grads[3 + 2 * i] = d.sum(0);
    d = d.mm(n.layers[i]->weight);
    if (i > 0) d = d * (act.input[i] > 0);  // through the ReLU whose output fed layer i
  }
  grads[0] = (d * act.normed).sum(0);
  grads[1] = d.sum(0);
  return grads;
}

// One head's training: its module, data rows, sampler and Adam moments (PyTorch's Adam, no
// weight decay).
struct HeadTraining {
  NetImpl* net = nullptr;
  std::vector<int64_t> offset, length;  // rows of each demonstration in the shared tables
  std::mt19937_64 rng;
  std::vector<torch::Tensor> params, m, v;
  int64_t adam_steps = 0;
  double first_sum = 0, last_sum = 0;
  std::string error;

  void step(const torch::Tensor& x, const torch::Tensor& y, const PolicyConfig& c, int64_t step, int64_t window) {
    torch::Tensor index = torch::empty({c.batch}, torch::kLong);
    int64_t* idx = index.data_ptr<int64_t>();
    const auto n_demos = static_cast<uint64_t>(offset.size());
    for (int b = 0; b < c.batch; ++b) {
      const uint64_t k = rng() % n_demos;
      idx[b] = offset[k] + static_cast<int64_t>(rng() % static_cast<uint64_t>(length[k]));
    }
    Activations act;
    const torch::Tensor yb = y.index_select(0, index);
    const torch::Tensor out = forward(*net, x.index_select(0, index), true, &act);
    const double loss = (out - yb).pow(2).mean().item<double>();
    if (!std::isfinite(loss)) {
      error = "policy: training loss became " + std::to_string(loss) + " at step " + std::to_string(step);
      return;
    }
    if (step < window) first_sum += loss;
    if (step >= c.steps - window) last_sum += loss;
    const std::vector<torch::Tensor> grads = backward(*net, act, out, yb);
    ++adam_steps;
    const double bc1 = 1 - std::pow(kBeta1, static_cast<double>(adam_steps));
    const double bc2 = 1 - std::pow(kBeta2, static_cast<double>(adam_steps));
    for (size_t i = 0; i < params.size(); ++i) {
      m[i].mul_(kBeta1).add_(grads[i], 1 - kBeta1);
      v[i].mul_(kBeta2).addcmul_(grads[i], grads[i], 1 - kBeta2);
      params[i].addcdiv_(m[i], (v[i].sqrt() / std::sqrt(bc2)).add_(kAdamEps), -c.lr / bc1);
    }
  }
};

void checkConfig(const PolicyConfig& c) {
  if (c.input_dim < 1 || c.action_dim < 1)
    throw std::invalid_argument("policy: input_dim and action_dim must be positive, got " + std::to_string(c.input_dim) +
                                " and " + std::to_string(c.action_dim));
  if (c.batch < 1) throw std::invalid_argument("policy: batch must be positive, got " + std::to_string(c.batch));
  if (c.steps < 1) throw std::invalid_argument("policy: steps must be positive, got " + std::to_string(c.steps));
  if (!(c.lr > 0) || !std::isfinite(c.lr)) throw std::invalid_argument("policy: lr must be positive and finite");
  if (c.threads < 1) throw std::invalid_argument("policy: threads must be positive, got " + std::to_string(c.threads));
}

}  // namespace

double trainGflopPerStep(const PolicyConfig& c) {
  double macs = 0;
  int64_t in = c.input_dim;
  for (int64_t h : hiddenSizes(c.head)) {
    macs += double(in + 1) * h;
    in = h;
  }
  macs += double(in + 1) * c.action_dim;
  return 3.0 * 2.0 * macs * c.batch / 1e9;
}

struct BcPolicy::Impl {
  Net net{nullptr};
};

BcPolicy::BcPolicy(const PolicyConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  checkConfig(config_);
  setCpuThreads(1);  // initialization on one thread: the weights never depend on `threads`
  torch::manual_seed(config_.seed);
  impl_->net = Net(config_);
}

BcPolicy::~BcPolicy() = default;

TrainStats BcPolicy::train(const std::vector<DemoData>& demos, const std::function<void(int64_t)>& on_step,
                           int64_t every) {
  return trainTogether({{this, &demos}}, on_step, every)[0];
}

std::vector<TrainStats> trainTogether(const std::vector<TrainJob>& jobs, const std::function<void(int64_t)>& on_step,
                                      int64_t every) {
  if (every < 1) throw std::invalid_argument("policy: callback interval must be at least 1, got " + std::to_string(every));
  if (jobs.empty()) throw std::invalid_argument("policy: no policies to train");
  const PolicyConfig& c0 = jobs[0].policy->config();
  for (size_t h = 0; h < jobs.size(); ++h) {
    const PolicyConfig& c = jobs[h].policy->config();
    if (c.head != c0.head || c.input_dim != c0.input_dim || c.action_dim != c0.action_dim || c.lr != c0.lr ||
        c.batch != c0.batch || c.steps != c0.steps || c.threads != c0.threads)
      throw std::invalid_argument("policy: policies trained together must share head, sizes, lr, batch, steps and "
                                  "threads; policy " + std::to_string(h) + " differs from policy 0");
    for (size_t g = 0; g < h; ++g)
      if (jobs[g].policy == jobs[h].policy) throw std::invalid_argument("policy: a policy is listed twice");
  }
  const int64_t d = c0.input_dim, a = c0.action_dim;
  std::vector<HeadTraining> heads(jobs.size());
  // All heads' rows in one table; head h samples its own demonstrations' rows.
  std::vector<int64_t> first(jobs.size() + 1, 0);
  int64_t total = 0;
  for (size_t h = 0; h < jobs.size(); ++h) {
    const std::vector<DemoData>& demos = *jobs[h].demos;
    if (demos.empty()) throw std::invalid_argument("policy: no demonstrations to train on");
    first[h] = total;
    for (size_t k = 0; k < demos.size(); ++k) {
      const auto& demo = demos[k];
      if (demo.steps < 1 || static_cast<int64_t>(demo.inputs.size()) != demo.steps * d ||
          static_cast<int64_t>(demo.actions.size()) != demo.steps * a)
        throw std::invalid_argument("policy: demonstration " + std::to_string(k) + " has " +
                                    std::to_string(demo.steps) + " steps but " + std::to_string(demo.inputs.size()) +
                                    " input and " + std::to_string(demo.actions.size()) +
                                    " action values (input_dim " + std::to_string(d) + ", action_dim " +
                                    std::to_string(a) + ")");
      heads[h].offset.push_back(total);
      heads[h].length.push_back(demo.steps);
      total += demo.steps;
    }
  }
  first[jobs.size()] = total;
  torch::NoGradGuard no_grad;
  torch::Tensor x = torch::empty({total, d}), y = torch::empty({total, a});
  for (size_t h = 0; h < jobs.size(); ++h)
    for (size_t k = 0; k < jobs[h].demos->size(); ++k) {
      const DemoData& demo = (*jobs[h].demos)[k];
      std::copy(demo.inputs.begin(), demo.inputs.end(), x.data_ptr<float>() + heads[h].offset[k] * d);
      std::copy(demo.actions.begin(), demo.actions.end(), y.data_ptr<float>() + heads[h].offset[k] * a);
    }
  for (size_t h = 0; h < jobs.size(); ++h) {
    HeadTraining& t = heads[h];
    t.net = jobs[h].policy->impl_->net.get();
    t.rng.seed(jobs[h].policy->config().seed);
    if (jobs[h].policy->config().standardize) {
      const torch::Tensor rows = x.slice(0, first[h], first[h + 1]);
      t.net->in_mean.copy_(rows.mean(0));
      // Features (nearly) constant over the demonstrations are only centered: dividing by a tiny std
      // would turn the smallest deviation at evaluation into a huge input.
      torch::Tensor sd = rows.std(0, /*unbiased=*/false);
      t.net->in_std.copy_(torch::where(sd < 1e-3, torch::ones_like(sd), sd));
    }
    t.net->train();
    t.params = parameterList(*t.net);
    for (const auto& p : t.params) {
      t.m.push_back(torch::zeros_like(p));
      t.v.push_back(torch::zeros_like(p));
    }
  }
  // Heads run on `threads` threads, each head on one thread from start to end of a stretch of
  // steps, with a single-threaded BLAS: a head's numbers do not depend on the thread count or on
  // the heads beside it.
  const int workers = std::max(1, std::min<int>(c0.threads, static_cast<int>(jobs.size())));
  const int64_t window = std::min<int64_t>(100, c0.steps);
  auto runStretch = [&](int64_t from, int64_t to) {
    setCpuThreads(1);  // OpenBLAS single-threaded (a global setting), before any worker starts
    auto work = [&](int w) {
      setCpuThreads(1);
      torch::NoGradGuard guard;  // grad mode is per thread
      for (size_t h = static_cast<size_t>(w); h < heads.size(); h += static_cast<size_t>(workers))
        for (int64_t s = from; s < to && heads[h].error.empty(); ++s) heads[h].step(x, y, c0, s, window);
    };
    if (workers == 1) {
      work(0);
    } else {
      std::vector<std::thread> pool;
      std::vector<std::exception_ptr> failures(static_cast<size_t>(workers));
      for (int w = 0; w < workers; ++w)
        pool.emplace_back([&, w] {
          try {
            work(w);
          } catch (...) {
            failures[static_cast<size_t>(w)] = std::current_exception();
          }
        });
      for (auto& t : pool) t.join();
      for (auto& f : failures)
        if (f) std::rethrow_exception(f);
    }
    for (size_t h = 0; h < heads.size(); ++h)
      if (!heads[h].error.empty())
        throw std::runtime_error(heads[h].error + (heads.size() > 1 ? " (policy " + std::to_string(h) + ")" : ""));
  };
  const int64_t stretch = on_step ? every : c0.steps;
  for (int64_t from = 0; from < c0.steps; from += stretch) {
    const int64_t to = std::min(c0.steps, from + stretch);
    runStretch(from, to);
    if (on_step) {
      on_step(to);
      for (auto& t : heads) t.net->train();  // act() switched to evaluation mode
    }
  }
  std::vector<TrainStats> stats(jobs.size());
  for (size_t h = 0; h < jobs.size(); ++h) {
    heads[h].net->eval();
    stats[h].steps = c0.steps;
    stats[h].first_loss = heads[h].first_sum / window;
    stats[h].final_loss = heads[h].last_sum / window;
  }
  return stats;
}

double backwardCheck(const PolicyConfig& config, int64_t rows) {
  checkConfig(config);
  torch::manual_seed(config.seed);
  NetImpl net(config);
  const torch::Tensor x = torch::randn({rows, config.input_dim}) * 2 + 0.5;
  const torch::Tensor y = torch::rand({rows, config.action_dim}) * 1.8 - 0.9;
  std::vector<torch::Tensor> ours;
  {
    torch::NoGradGuard guard;
    // Move the parameters off their initial values (zero biases, unit norm weights) so every term counts.
    for (auto& p : parameterList(net)) p.add_(torch::randn_like(p) * 0.1);
    Activations act;
    const torch::Tensor out = forward(net, x, true, &act);
    ours = backward(net, act, out, y);
  }
  const std::vector<torch::Tensor> params = parameterList(net);
  const torch::Tensor loss = (forward(net, x, true, nullptr) - y).pow(2).mean();
  const std::vector<torch::Tensor> reference = torch::autograd::grad({loss}, params);
  double worst = 0;
  for (size_t i = 0; i < params.size(); ++i) {
    const double scale = reference[i].abs().max().item<double>() + 1e-12;
    worst = std::max(worst, (ours[i] - reference[i]).abs().max().item<double>() / scale);
  }
  return worst;
}

std::vector<float> BcPolicy::act(const float* inputs, int64_t rows) const {
  std::vector<float> out(static_cast<size_t>(rows * config_.action_dim));
  if (rows == 0) return out;
  setCpuThreads(1);  // rows are few (one per environment): one thread, numbers independent of `threads`
  torch::NoGradGuard guard;
  impl_->net->eval();
  const torch::Tensor x = torch::from_blob(const_cast<float*>(inputs), {rows, config_.input_dim}, torch::kFloat);
  const torch::Tensor y = forward(*impl_->net, x, false, nullptr).contiguous();
  std::copy(y.data_ptr<float>(), y.data_ptr<float>() + y.numel(), out.begin());
  return out;
}

void BcPolicy::save(const std::string& path) const {
  torch::serialize::OutputArchive archive;
  archive.write("format", torch::tensor(kFormatMagic, torch::kLong));
  archive.write("config", torch::tensor(std::vector<int64_t>{static_cast<int64_t>(config_.head), config_.input_dim,
                                                             config_.action_dim, config_.standardize ? 1 : 0,
                                                             config_.batch, config_.steps,
                                                             static_cast<int64_t>(config_.seed), config_.threads},
                                        torch::kLong));
  archive.write("lr", torch::tensor(config_.lr, torch::kDouble));
  torch::serialize::OutputArchive weights;
  impl_->net->save(weights);
  archive.write("net", weights);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  TempFile tmp(path);  // removed unless renamed
  try {
    archive.save_to(tmp.path());
  } catch (const std::exception& e) {
    throw std::runtime_error("policy: cannot write " + path + ": " + e.what());
  }
  tmp.commit();
}

std::unique_ptr<BcPolicy> BcPolicy::load(const std::string& path) {
  requireRegularFile(path, "policy");  // "policy PATH: no such file", "... is a folder, not a file"
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor format, config, lr;
    archive.read("format", format);
    if (format.numel() != 1 || format.item<int64_t>() != kFormatMagic)
      throw std::runtime_error("not a motionbench policy file");
    archive.read("config", config);
    archive.read("lr", lr);
    if (config.numel() != 8) throw std::runtime_error("bad config record");
    const auto* c = config.data_ptr<int64_t>();
    if (c[0] != 0 && c[0] != 1) throw std::runtime_error("bad head");
    PolicyConfig pc;
    pc.head = static_cast<Head>(c[0]);
    pc.input_dim = c[1];
    pc.action_dim = c[2];
    pc.standardize = c[3] != 0;
    pc.batch = static_cast<int>(c[4]);
    pc.steps = c[5];
    pc.seed = static_cast<uint64_t>(c[6]);
    pc.threads = static_cast<int>(c[7]);
    pc.lr = lr.item<double>();
    auto policy = std::make_unique<BcPolicy>(pc);
    torch::serialize::InputArchive weights;
    archive.read("net", weights);
    policy->impl_->net->load(weights);
    policy->impl_->net->eval();
    return policy;
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw std::runtime_error("policy: cannot read " + path + ": " + what);
  }
}

}  // namespace mb::policy
