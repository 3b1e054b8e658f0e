// The only libtorch translation unit of the policy library.

#include "policy/bc_policy.h"

#include "encoder/cpu_threads.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace mb::policy {

std::string to_string(Head h) { return h == Head::protocol ? "protocol" : "r3m"; }

Head parseHead(const std::string& s) {
  if (s == "protocol") return Head::protocol;
  if (s == "r3m") return Head::r3m;
  throw std::invalid_argument("unknown policy head '" + s + "' (expected protocol or r3m)");
}

namespace {

constexpr int64_t kFormatMagic = 0x6D62706F6C696379;  // "mbpolicy"

struct NetImpl : torch::nn::Module {
  explicit NetImpl(const PolicyConfig& c) {
    const int64_t d = c.input_dim;
    in_mean = register_buffer("in_mean", torch::zeros({d}));
    in_std = register_buffer("in_std", torch::ones({d}));
    if (c.head == Head::protocol)
      ln = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d})));
    else
      bn = register_module("norm", torch::nn::BatchNorm1d(d));
    const std::vector<int64_t> hidden = c.head == Head::protocol ? std::vector<int64_t>{512, 256, 128}
                                                                  : std::vector<int64_t>{256, 256};
    int64_t in = d;
    for (int64_t h : hidden) {
      mlp->push_back(torch::nn::Linear(in, h));
      mlp->push_back(torch::nn::ReLU());
      in = h;
    }
    mlp->push_back(torch::nn::Linear(in, c.action_dim));
    register_module("mlp", mlp);
    torch::NoGradGuard guard;
    for (auto& m : mlp->modules(false)) {
      if (auto* lin = m->as<torch::nn::Linear>()) {
        torch::nn::init::orthogonal_(lin->weight);
        torch::nn::init::zeros_(lin->bias);
      }
    }
  }
  torch::Tensor forward(torch::Tensor x) {
    x = (x - in_mean) / in_std;
    x = ln ? ln->forward(x) : bn->forward(x);
    return torch::tanh(mlp->forward(x));
  }
  torch::Tensor in_mean, in_std;
  torch::nn::LayerNorm ln{nullptr};
  torch::nn::BatchNorm1d bn{nullptr};
  torch::nn::Sequential mlp;
};
TORCH_MODULE(Net);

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

struct BcPolicy::Impl {
  Net net{nullptr};
};

BcPolicy::BcPolicy(const PolicyConfig& config) : config_(config), impl_(std::make_unique<Impl>()) {
  checkConfig(config_);
  setCpuThreads(config_.threads);
  torch::manual_seed(config_.seed);
  impl_->net = Net(config_);
}

BcPolicy::~BcPolicy() = default;

TrainStats BcPolicy::train(const std::vector<DemoData>& demos, const std::function<void(int64_t)>& on_step,
                           int64_t every) {
  if (every < 1) throw std::invalid_argument("policy: callback interval must be at least 1, got " + std::to_string(every));
  if (demos.empty()) throw std::invalid_argument("policy: no demonstrations to train on");
  const int64_t d = config_.input_dim, a = config_.action_dim;
  int64_t total = 0;
  std::vector<int64_t> offset, length;
  for (size_t k = 0; k < demos.size(); ++k) {
    const auto& demo = demos[k];
    if (demo.steps < 1 || static_cast<int64_t>(demo.inputs.size()) != demo.steps * d ||
        static_cast<int64_t>(demo.actions.size()) != demo.steps * a)
      throw std::invalid_argument("policy: demonstration " + std::to_string(k) + " has " + std::to_string(demo.steps) +
                                  " steps but " + std::to_string(demo.inputs.size()) + " input and " +
                                  std::to_string(demo.actions.size()) + " action values (input_dim " +
                                  std::to_string(d) + ", action_dim " + std::to_string(a) + ")");
    offset.push_back(total);
    length.push_back(demo.steps);
    total += demo.steps;
  }
  torch::Tensor x = torch::empty({total, d}), y = torch::empty({total, a});
  for (size_t k = 0; k < demos.size(); ++k) {
    std::copy(demos[k].inputs.begin(), demos[k].inputs.end(), x.data_ptr<float>() + offset[k] * d);
    std::copy(demos[k].actions.begin(), demos[k].actions.end(), y.data_ptr<float>() + offset[k] * a);
  }
  setCpuThreads(config_.threads);
  torch::manual_seed(config_.seed);
  auto& net = impl_->net;
  if (config_.standardize) {
    torch::NoGradGuard guard;
    net->in_mean.copy_(x.mean(0));
    // Features (nearly) constant over the demonstrations are only centered: dividing by a tiny std
    // would turn the smallest deviation at evaluation into a huge input.
    torch::Tensor sd = x.std(0, /*unbiased=*/false);
    net->in_std.copy_(torch::where(sd < 1e-3, torch::ones_like(sd), sd));
  }
  net->train();
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(config_.lr));
  std::mt19937_64 rng(config_.seed);
  const auto n_demos = static_cast<uint64_t>(demos.size());
  torch::Tensor index = torch::empty({config_.batch}, torch::kLong);
  TrainStats stats;
  stats.steps = config_.steps;
  const int64_t window = std::min<int64_t>(100, config_.steps);
  double first = 0, last = 0;
  for (int64_t step = 0; step < config_.steps; ++step) {
    int64_t* idx = index.data_ptr<int64_t>();
    for (int b = 0; b < config_.batch; ++b) {
      const uint64_t k = rng() % n_demos;
      idx[b] = offset[k] + static_cast<int64_t>(rng() % static_cast<uint64_t>(length[k]));
    }
    opt.zero_grad();
    torch::Tensor loss = torch::mse_loss(net->forward(x.index_select(0, index)), y.index_select(0, index));
    loss.backward();
    opt.step();
    const double l = loss.item<double>();
    if (!std::isfinite(l)) throw std::runtime_error("policy: training loss became " + std::to_string(l) + " at step " + std::to_string(step));
    if (step < window) first += l;
    if (step >= config_.steps - window) last += l;
    if (on_step && ((step + 1) % every == 0 || step + 1 == config_.steps)) {
      on_step(step + 1);
      net->train();  // act() switched to evaluation mode
      setCpuThreads(config_.threads);
    }
  }
  net->eval();
  stats.first_loss = first / window;
  stats.final_loss = last / window;
  return stats;
}

std::vector<float> BcPolicy::act(const float* inputs, int64_t rows) const {
  std::vector<float> out(static_cast<size_t>(rows * config_.action_dim));
  if (rows == 0) return out;
  setCpuThreads(config_.threads);
  torch::NoGradGuard guard;
  impl_->net->eval();
  torch::Tensor x = torch::from_blob(const_cast<float*>(inputs), {rows, config_.input_dim}, torch::kFloat);
  torch::Tensor y = impl_->net->forward(x).contiguous();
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
  const std::string tmp = path + ".tmp";
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  try {
    archive.save_to(tmp);
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("policy: cannot write " + path + ": " + e.what());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("policy: cannot rename " + tmp + " to " + path + ": " + ec.message());
}

std::unique_ptr<BcPolicy> BcPolicy::load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("policy: no such file " + path);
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
