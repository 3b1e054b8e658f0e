#include "encoder/pretrain/networks.h"

namespace mb::pretraining {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

torch::nn::Sequential mlp(const std::vector<int64_t>& widths, bool batchnorm, bool last_bias) {
  nn::Sequential s;
  for (std::size_t i = 0; i + 1 < widths.size(); ++i) {
    const bool last = i + 2 == widths.size();
    s->push_back(nn::Linear(nn::LinearOptions(widths[i], widths[i + 1]).bias(!last || last_bias)));
    if (!last) {
      if (batchnorm) s->push_back(nn::BatchNorm1d(widths[i + 1]));
      s->push_back(nn::ReLU());
    }
  }
  return s;
}

NetImpl::NetImpl(const RunSettings& c) {
  const ResNetArch arch = resnetArch(c.depth);
  const int64_t d = arch.featureDim();
  torch::manual_seed(c.seed);
  backbone = register_module("backbone", ResNet(arch));
  backbone->initRandom(c.seed);
  switch (c.objective) {
    case Objective::motion:
      head = register_module("head", mlp({2 * d, c.head_hidden, c.head_hidden, 3 * int64_t(c.keypoints)}, false, true));
      target_sum = register_buffer("target_sum", torch::zeros({c.keypoints, 3}, torch::kFloat64));
      target_count = register_buffer("target_count", torch::zeros({1}, torch::kFloat64));
      break;
    case Objective::action: head = register_module("head", mlp({d, c.verbs}, false, true)); break;
    case Objective::mocov2: {
      head = register_module("head", mlp({d, d, c.moco_dim}, false, true));
      key_backbone = register_module("key_backbone", ResNet(arch));
      key_head = register_module("key_head", mlp({d, d, c.moco_dim}, false, true));
      torch::NoGradGuard no_grad;
      const auto key_tensors = namedTensors(*key_backbone);
      for (auto& [k, t] : namedTensors(*backbone)) key_tensors.at(k).copy_(t);
      auto src = head->parameters(), dst = key_head->parameters();
      for (std::size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
      for (auto& p : key_backbone->parameters()) p.set_requires_grad(false);
      for (auto& p : key_head->parameters()) p.set_requires_grad(false);
      queue = register_buffer("queue", F::normalize(torch::randn({c.moco_dim, c.moco_queue}), F::NormalizeFuncOptions().dim(0)));
      queue_ptr = register_buffer("queue_ptr", torch::zeros({1}, torch::kInt64));
      break;
    }
    case Objective::vicreg:
      head = register_module("head", mlp({d, c.vicreg_expander, c.vicreg_expander, c.vicreg_expander}, true, false));
      break;
    case Objective::vip: head = register_module("head", mlp({d, 1024}, false, true)); break;
    case Objective::r3m: break;
  }
}

std::vector<torch::Tensor> NetImpl::trainable() {
  std::vector<torch::Tensor> p = backbone->parameters();
  if (head) {
    auto h = head->parameters();
    p.insert(p.end(), h.begin(), h.end());
  }
  return p;
}

torch::Tensor safeNorm(const torch::Tensor& x) { return torch::sqrt(x.pow(2).sum(-1) + 1e-12); }

}  // namespace mb::pretraining
