#include "encoder/resnet.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mb {
namespace {

namespace nn = torch::nn;

nn::Conv2d conv(std::int64_t in, std::int64_t out, std::int64_t k, std::int64_t stride, std::int64_t pad) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, k).stride(stride).padding(pad).bias(false));
}

std::string shape_str(const torch::Tensor& t) {
  std::ostringstream s;
  s << t.sizes();
  return s.str();
}

}  // namespace

ResNetArch resnetArch(int depth) {
  switch (depth) {
    case 18: return {18, false, {2, 2, 2, 2}};
    case 34: return {34, false, {3, 4, 6, 3}};
    case 50: return {50, true, {3, 4, 6, 3}};
    case 101: return {101, true, {3, 4, 23, 3}};
    case 152: return {152, true, {3, 8, 36, 3}};
  }
  throw std::invalid_argument("unknown ResNet depth " + std::to_string(depth) + " (known: 18, 34, 50, 101, 152)");
}

ResNetBlockImpl::ResNetBlockImpl(bool bottleneck_, std::int64_t in, std::int64_t planes, std::int64_t stride_)
    : bottleneck(bottleneck_), stride(stride_) {
  const std::int64_t out = bottleneck ? planes * 4 : planes;
  if (bottleneck) {
    conv1 = register_module("conv1", conv(in, planes, 1, 1, 0));
    bn1 = register_module("bn1", nn::BatchNorm2d(planes));
    conv2 = register_module("conv2", conv(planes, planes, 3, stride, 1));
    bn2 = register_module("bn2", nn::BatchNorm2d(planes));
    conv3 = register_module("conv3", conv(planes, out, 1, 1, 0));
    bn3 = register_module("bn3", nn::BatchNorm2d(out));
  } else {
    conv1 = register_module("conv1", conv(in, planes, 3, stride, 1));
    bn1 = register_module("bn1", nn::BatchNorm2d(planes));
    conv2 = register_module("conv2", conv(planes, planes, 3, 1, 1));
    bn2 = register_module("bn2", nn::BatchNorm2d(planes));
  }
  if (stride != 1 || in != out) {
    downsample = register_module("downsample", nn::Sequential(conv(in, out, 1, stride, 0), nn::BatchNorm2d(out)));
  }
}

torch::Tensor ResNetBlockImpl::forward(torch::Tensor x) {
  torch::Tensor y = torch::relu(bn1(conv1(x)));
  if (bottleneck) {
    y = torch::relu(bn2(conv2(y)));
    y = bn3(conv3(y));
  } else {
    y = bn2(conv2(y));
  }
  const torch::Tensor shortcut = downsample ? downsample->forward(x) : x;
  return torch::relu(y + shortcut);
}

ResNetImpl::ResNetImpl(const ResNetArch& arch_) : arch(arch_) {
  conv1 = register_module("conv1", conv(3, 64, 7, 2, 3));
  bn1 = register_module("bn1", nn::BatchNorm2d(64));
  std::int64_t in = 64;
  for (std::size_t i = 0; i < arch.blocks.size(); ++i) {
    const std::int64_t planes = 64 << i;
    nn::Sequential layer;
    for (int b = 0; b < arch.blocks[i]; ++b) {
      layer->push_back(ResNetBlock(arch.bottleneck, in, planes, (b == 0 && i > 0) ? 2 : 1));
      in = arch.bottleneck ? planes * 4 : planes;
    }
    layers.push_back(register_module("layer" + std::to_string(i + 1), layer));
  }
}

torch::Tensor ResNetImpl::forward(torch::Tensor x) {
  x = torch::relu(bn1(conv1(x)));
  x = torch::max_pool2d(x, 3, 2, 1);
  for (auto& layer : layers) x = layer->forward(x);
  return x.mean({2, 3});
}

void ResNetImpl::initRandom(std::uint64_t seed) {
  torch::NoGradGuard no_grad;
  auto gen = at::detail::createCPUGenerator(seed);
  for (auto& m : modules(/*include_self=*/false)) {
    if (auto* c = m->as<nn::Conv2d>()) {
      const auto& w = c->weight;
      const double fan_out = static_cast<double>(w.size(0) * w.size(2) * w.size(3));
      w.normal_(0.0, std::sqrt(2.0 / fan_out), gen);
    } else if (auto* bn = m->as<nn::BatchNorm2d>()) {
      bn->weight.fill_(1.0);
      bn->bias.zero_();
      bn->running_mean.zero_();
      bn->running_var.fill_(1.0);
    }
  }
}

std::map<std::string, torch::Tensor> namedTensors(const torch::nn::Module& module) {
  std::map<std::string, torch::Tensor> out;
  for (const auto& p : module.named_parameters(true)) out[p.key()] = p.value();
  for (const auto& b : module.named_buffers(true)) out[b.key()] = b.value();
  return out;
}

static bool optional_key(const std::string& key) {
  const std::string suffix = "num_batches_tracked";
  return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void loadStrict(torch::nn::Module& module, const std::map<std::string, torch::Tensor>& state,
                 const std::string& source) {
  auto own = namedTensors(module);
  std::vector<std::string> missing, unexpected;
  for (const auto& [key, value] : own) {
    if (!state.count(key) && !optional_key(key)) missing.push_back(key);
  }
  for (const auto& [key, value] : state) {
    if (!own.count(key)) unexpected.push_back(key);
  }
  auto list = [](const std::vector<std::string>& keys) {
    std::string s;
    for (std::size_t i = 0; i < keys.size() && i < 8; ++i) s += (i ? ", " : "") + keys[i];
    if (keys.size() > 8) s += ", ... (" + std::to_string(keys.size()) + " in all)";
    return s;
  };
  if (!missing.empty()) throw std::runtime_error(source + ": missing key(s): " + list(missing));
  if (!unexpected.empty()) throw std::runtime_error(source + ": unexpected key(s): " + list(unexpected));
  torch::NoGradGuard no_grad;
  for (const auto& [key, value] : state) {
    torch::Tensor& dst = own.at(key);
    if (!value.defined()) throw std::runtime_error(source + ": key " + key + " holds no tensor");
    if (dst.sizes() != value.sizes()) {
      throw std::runtime_error(source + ": shape mismatch for " + key + ": checkpoint has " + shape_str(value) +
                               ", the model expects " + shape_str(dst));
    }
    if (!value.is_floating_point() && dst.is_floating_point()) {
      throw std::runtime_error(source + ": key " + key + " has dtype " + std::string(c10::toString(value.scalar_type())) +
                               ", expected a floating-point tensor");
    }
    dst.copy_(value);
  }
}

ResNetArch inferResnetArch(const std::map<std::string, torch::Tensor>& state, const std::string& source) {
  if (!state.count("conv1.weight")) {
    throw std::runtime_error(source + ": not a ResNet backbone (no conv1.weight among " + std::to_string(state.size()) +
                             " keys" + (state.empty() ? "" : ", first: " + state.begin()->first) + ")");
  }
  const bool bottleneck = state.count("layer1.0.conv3.weight") > 0;
  std::vector<int> blocks;
  for (int layer = 1; layer <= 4; ++layer) {
    int n = 0;
    while (state.count("layer" + std::to_string(layer) + "." + std::to_string(n) + ".conv1.weight")) ++n;
    blocks.push_back(n);
  }
  for (int depth : {18, 34, 50, 101, 152}) {
    ResNetArch a = resnetArch(depth);
    if (a.bottleneck == bottleneck && a.blocks == blocks) return a;
  }
  std::string b;
  for (int n : blocks) b += (b.empty() ? "" : ",") + std::to_string(n);
  throw std::runtime_error(source + ": unknown ResNet layout (" + std::string(bottleneck ? "Bottleneck" : "BasicBlock") +
                           " blocks per layer " + b + ")");
}

}  // namespace mb
