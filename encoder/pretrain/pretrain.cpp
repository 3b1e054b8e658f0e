// Pretraining loop and objectives (motion, action, MoCo v2, VICReg, VIP, R3M) over clip datasets,
// resumable state files and export of the trained backbone as a project encoder checkpoint.

#include "encoder/pretrain/pretrain.h"

#include "encoder/cpu_threads.h"
#include "encoder/datasets/clip_dataset.h"
#include "encoder/imagenet_normalization.h"
#include "encoder/encoder.h"
#include "encoder/resnet.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mb {

namespace {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

const char* kObjectiveNames[] = {"motion", "action", "mocov2", "vicreg", "vip", "r3m"};

// First line of a libtorch error (they carry a C++ backtrace).
std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

Objective parseObjective(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kObjectiveNames[i]) return static_cast<Objective>(i);
  throw std::invalid_argument("unknown objective '" + name + "' (known: motion, action, mocov2, vicreg, vip, r3m)");
}

std::string to_string(Objective objective) { return kObjectiveNames[static_cast<int>(objective)]; }

ObjectiveDefaults objectiveDefaults(Objective objective) {
  switch (objective) {
    case Objective::motion: return {"adam", 1e-4, 0, 32};
    case Objective::action: return {"adam", 1e-4, 0, 32};
    // MoCo v2: SGD 0.03 for batch 256 with weight decay 1e-4, scaled linearly to batch 64.
    case Objective::mocov2: return {"sgd", 0.03 * 64 / 256, 1e-4, 64};
    // VICReg: LARS with base lr 0.2 per 256 samples (published batch 2048), weight decay 1e-6.
    case Objective::vicreg: return {"lars", 0.2 * 64 / 256, 1e-6, 64};
    case Objective::vip: return {"adam", 1e-4, 0, 32};
    case Objective::r3m: return {"adam", 1e-4, 0, 16};
  }
  return {};
}

namespace {

// ---------------------------------------------------------------------------------------------
// Data

struct LoadedClip {
  std::string id;
  torch::Tensor frames;  // N x 3 x S x S uint8
  torch::Tensor points;  // N x K x 3 float (NaN without a hand)
  std::vector<int> contact;  // indices of contact frames
  int verb = 0;
  int count = 0;
};

struct Data {
  std::vector<LoadedClip> clips;
  std::vector<int> usable;  // clips the objective can sample from
  int keypoints = 0, verbs = 0;
};

// Draws a red disc at every projected hand point of every frame (+Mark).
void drawMarks(std::vector<std::uint8_t>& rgb, const Clip& c) {
  const int r = std::max(1, static_cast<int>(std::lround(std::min(c.height, c.width) / 64.0)));
  for (int f = 0; f < c.frames; ++f) {
    std::uint8_t* img = rgb.data() + static_cast<std::size_t>(f) * c.height * c.width * 3;
    for (int k = 0; k < c.keypoints; ++k) {
      const float* p = &c.points[(static_cast<std::size_t>(f) * c.keypoints + k) * 3];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[2] <= 1e-6f) continue;
      const double u = c.fx * p[0] / p[2] + c.cx, v = c.fy * p[1] / p[2] + c.cy;
      const int cu = static_cast<int>(std::floor(u)), cv = static_cast<int>(std::floor(v));
      for (int y = cv - r; y <= cv + r; ++y)
        for (int x = cu - r; x <= cu + r; ++x) {
          if (x < 0 || y < 0 || x >= c.width || y >= c.height || (x - cu) * (x - cu) + (y - cv) * (y - cv) > r * r) continue;
          std::uint8_t* px = img + (static_cast<std::size_t>(y) * c.width + x) * 3;
          px[0] = 255, px[1] = 0, px[2] = 0;
        }
    }
  }
}

// N x H x W x 3 uint8 -> N x 3 x S x S uint8 (area filter when shrinking, bilinear when growing).
torch::Tensor toSquare(const std::vector<std::uint8_t>& rgb, int n, int h, int w, int size) {
  torch::Tensor t = torch::from_blob(const_cast<std::uint8_t*>(rgb.data()), {n, h, w, 3}, torch::kUInt8)
                        .permute({0, 3, 1, 2})
                        .contiguous();
  if (h == size && w == size) return t.clone();
  torch::Tensor f = t.to(torch::kFloat32);
  if (h >= size && w >= size) {
    f = F::interpolate(f, F::InterpolateFuncOptions().size(std::vector<int64_t>{size, size}).mode(torch::kArea));
  } else {
    f = F::interpolate(f, F::InterpolateFuncOptions()
                              .size(std::vector<int64_t>{size, size})
                              .mode(torch::kBilinear)
                              .align_corners(false));
  }
  return f.round().clamp(0, 255).to(torch::kUInt8);
}

Data loadData(const std::string& dir, Objective objective, bool mark, int size) {
  if (dir.empty()) throw std::runtime_error("no clip dataset given (--data)");
  const ClipDataset ds = ClipDataset::open(dir);
  const ClipDatasetIndex& index = ds.index();
  if (index.clips.empty()) throw std::runtime_error("clip dataset " + dir + " has no clips");
  Data data;
  data.keypoints = index.keypoints;
  data.verbs = static_cast<int>(index.verbs.size());
  for (const std::string& id : index.clips) {
    const Clip c = ds.read(id);
    std::vector<std::uint8_t> rgb = c.rgb_no_hand.empty() ? c.rgb : c.rgb_no_hand;
    if (mark) drawMarks(rgb, c);
    LoadedClip l;
    l.id = id;
    l.count = c.frames;
    l.verb = c.verb_class;
    if (l.verb >= data.verbs) throw std::runtime_error(dir + "/clips/" + id + ".h5: verb class out of range");
    l.frames = toSquare(rgb, c.frames, c.height, c.width, size);
    l.points = torch::from_blob(const_cast<float*>(c.points.data()), {c.frames, c.keypoints, 3}, torch::kFloat32).clone();
    for (int f = 0; f < c.frames; ++f)
      if (c.contact[f]) l.contact.push_back(f);
    const bool ok = objective == Objective::motion ? l.contact.size() >= 2
                    : objective == Objective::vip  ? l.count >= 2
                    : objective == Objective::r3m  ? l.count >= 3
                                                   : l.count >= 1;
    if (ok) data.usable.push_back(static_cast<int>(data.clips.size()));
    data.clips.push_back(std::move(l));
  }
  if (data.usable.empty()) {
    const char* need = objective == Objective::motion ? "two contact frames"
                       : objective == Objective::vip  ? "two frames"
                       : objective == Objective::r3m  ? "three frames"
                                                      : "a frame";
    throw std::runtime_error("clip dataset " + dir + ": no clip has " + need + " (needed by objective " +
                             to_string(objective) + ")");
  }
  return data;
}

// uint8 N x 3 x S x S -> normalized float.
torch::Tensor normalize(const torch::Tensor& u8) {
  const torch::Tensor mean = torch::tensor({kImageNetMean[0], kImageNetMean[1], kImageNetMean[2]}).view({1, 3, 1, 1});
  const torch::Tensor std = torch::tensor({kImageNetStd[0], kImageNetStd[1], kImageNetStd[2]}).view({1, 3, 1, 1});
  return (u8.to(torch::kFloat32).div(255.0) - mean) / std;
}

// ---------------------------------------------------------------------------------------------
// Augmentation (torch ops; parameters drawn from the run's std::mt19937_64)

struct AugSpec {
  double scale_min = 1, scale_max = 1;  // random resized crop area fraction
  double flip = 0;                      // horizontal flip probability
  double jitter = 0;                    // color jitter probability
  double brightness = 0, contrast = 0, saturation = 0, hue = 0;
  double gray = 0;  // grayscale probability
  bool any() const { return scale_min < 1 || flip > 0 || jitter > 0 || gray > 0; }
};

AugSpec augSpec(Objective o) {
  AugSpec a;
  switch (o) {
    case Objective::motion: break;
    case Objective::action: a.scale_min = 0.6; break;
    case Objective::mocov2: a = {0.2, 1, 0.5, 0.8, 0.4, 0.4, 0.4, 0.1, 0.2}; break;
    case Objective::vicreg: a = {0.08, 1, 0.5, 0.8, 0.4, 0.4, 0.2, 0.1, 0.2}; break;
    case Objective::vip:
    case Objective::r3m: a.scale_min = 0.2; break;
  }
  return a;
}

double uniform(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
bool chance(std::mt19937_64& rng, double p) { return p > 0 && uniform(rng, 0, 1) < p; }

torch::Tensor grayOf(const torch::Tensor& x) {  // B x 3 x H x W -> B x 1 x H x W
  return x.select(1, 0).unsqueeze(1) * 0.299 + x.select(1, 1).unsqueeze(1) * 0.587 + x.select(1, 2).unsqueeze(1) * 0.114;
}

// x: B x 3 x S x S in [0, 1]. Consecutive groups of `group` images share their parameters (the
// frames of one VIP/R3M sample get the same crop). Returns the augmented batch in [0, 1].
torch::Tensor augment(const torch::Tensor& x, const AugSpec& spec, std::mt19937_64& rng, int group = 1) {
  if (!spec.any()) return x;
  const int64_t b = x.size(0), samples = b / group;
  std::vector<float> theta(b * 6), bright(b, 1), contr(b, 1), sat(b, 1), hue(b, 0), gray(b, 0);
  for (int64_t s = 0; s < samples; ++s) {
    double w = 1, h = 1, cx = 0.5, cy = 0.5;
    if (spec.scale_min < 1 || spec.scale_max < 1) {
      const double area = uniform(rng, spec.scale_min, spec.scale_max);
      const double ratio = std::exp(uniform(rng, std::log(3.0 / 4), std::log(4.0 / 3)));
      w = std::min(1.0, std::sqrt(area * ratio));
      h = std::min(1.0, std::sqrt(area / ratio));
      cx = uniform(rng, w / 2, 1 - w / 2 + 1e-12);
      cy = uniform(rng, h / 2, 1 - h / 2 + 1e-12);
    }
    const double flip = chance(rng, spec.flip) ? -1 : 1;
    double br = 1, co = 1, sa = 1, hu = 0, gr = 0;
    if (chance(rng, spec.jitter)) {
      br = uniform(rng, 1 - spec.brightness, 1 + spec.brightness);
      co = uniform(rng, 1 - spec.contrast, 1 + spec.contrast);
      sa = uniform(rng, 1 - spec.saturation, 1 + spec.saturation);
      hu = uniform(rng, -spec.hue, spec.hue);
    }
    if (chance(rng, spec.gray)) gr = 1;
    for (int g = 0; g < group; ++g) {
      const int64_t i = s * group + g;
      float* t = &theta[i * 6];
      t[0] = static_cast<float>(w * flip), t[1] = 0, t[2] = static_cast<float>(2 * cx - 1);
      t[3] = 0, t[4] = static_cast<float>(h), t[5] = static_cast<float>(2 * cy - 1);
      bright[i] = float(br), contr[i] = float(co), sat[i] = float(sa), hue[i] = float(hu), gray[i] = float(gr);
    }
  }
  auto vec = [b](std::vector<float>& v) { return torch::from_blob(v.data(), {b, 1, 1, 1}, torch::kFloat32).clone(); };
  const torch::Tensor th = torch::from_blob(theta.data(), {b, 2, 3}, torch::kFloat32).clone();
  const torch::Tensor grid = F::affine_grid(th, {b, 3, x.size(2), x.size(3)}, false);
  torch::Tensor y = F::grid_sample(x, grid, F::GridSampleFuncOptions().mode(torch::kBilinear).padding_mode(torch::kReflection).align_corners(false));
  if (spec.jitter > 0) {
    y = (y * vec(bright)).clamp(0, 1);
    const torch::Tensor m = grayOf(y).mean({1, 2, 3}, true);
    y = ((y - m) * vec(contr) + m).clamp(0, 1);
    const torch::Tensor g = grayOf(y);
    y = ((y - g) * vec(sat) + g).clamp(0, 1);
    // Hue: rotate the chroma plane of YIQ by 2 pi h.
    const torch::Tensor to_yiq = torch::tensor({0.299f, 0.587f, 0.114f, 0.596f, -0.274f, -0.322f, 0.211f, -0.523f, 0.312f}).view({3, 3});
    const torch::Tensor from_yiq = torch::linalg_inv(to_yiq);
    const torch::Tensor ang = torch::from_blob(hue.data(), {b}, torch::kFloat32).clone() * (2 * M_PI);
    const torch::Tensor c = torch::cos(ang), s = torch::sin(ang), one = torch::ones({b}), zero = torch::zeros({b});
    const torch::Tensor rot = torch::stack({one, zero, zero, zero, c, -s, zero, s, c}, 1).view({b, 3, 3});
    const torch::Tensor mat = torch::matmul(torch::matmul(from_yiq, rot), to_yiq);  // b x 3 x 3
    y = torch::bmm(mat, y.flatten(2)).view_as(y).clamp(0, 1);
  }
  if (spec.gray > 0) {
    const torch::Tensor gm = vec(gray);
    y = y * (1 - gm) + grayOf(y).expand_as(y) * gm;
  }
  return y;
}

torch::Tensor normalizeFloat(const torch::Tensor& x01) {
  const torch::Tensor mean = torch::tensor({kImageNetMean[0], kImageNetMean[1], kImageNetMean[2]}).view({1, 3, 1, 1});
  const torch::Tensor std = torch::tensor({kImageNetStd[0], kImageNetStd[1], kImageNetStd[2]}).view({1, 3, 1, 1});
  return (x01 - mean) / std;
}

// ---------------------------------------------------------------------------------------------
// Settings of a run as written into its state (everything that changes the trajectory).

struct Config {
  Objective objective = Objective::motion;
  bool mark = false;
  int depth = 50, batch = 32, size = 224, keypoints = 0, verbs = 0, threads = 1;
  std::uint64_t seed = 0;
  std::string optimizer;
  double lr = 0, weight_decay = 0;
  int head_hidden = 512, moco_queue = 4096, moco_dim = 128, vicreg_expander = 2048;
  double moco_momentum = 0.999, moco_temperature = 0.2, vip_gamma = 0.98;

  std::string str() const {
    std::ostringstream s;
    s.precision(17);
    s << "objective=" << to_string(objective) << ";mark=" << mark << ";depth=" << depth << ";batch=" << batch
      << ";size=" << size << ";keypoints=" << keypoints << ";verbs=" << verbs << ";threads=" << threads
      << ";seed=" << seed << ";optimizer=" << optimizer << ";lr=" << lr << ";weight_decay=" << weight_decay
      << ";head_hidden=" << head_hidden << ";moco_queue=" << moco_queue << ";moco_dim=" << moco_dim
      << ";vicreg_expander=" << vicreg_expander << ";moco_momentum=" << moco_momentum
      << ";moco_temperature=" << moco_temperature << ";vip_gamma=" << vip_gamma;
    return s.str();
  }

  static Config parse(const std::string& text, const std::string& where) {
    std::map<std::string, std::string> kv;
    std::istringstream in(text);
    std::string item;
    while (std::getline(in, item, ';')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) throw std::runtime_error(where + ": malformed run settings '" + text + "'");
      kv[item.substr(0, eq)] = item.substr(eq + 1);
    }
    auto get = [&](const char* key) {
      auto it = kv.find(key);
      if (it == kv.end()) throw std::runtime_error(where + ": run settings lack '" + key + "'");
      return it->second;
    };
    Config c;
    try {
      c.objective = parseObjective(get("objective"));
      c.mark = get("mark") == "1";
      c.depth = std::stoi(get("depth"));
      c.batch = std::stoi(get("batch"));
      c.size = std::stoi(get("size"));
      c.keypoints = std::stoi(get("keypoints"));
      c.verbs = std::stoi(get("verbs"));
      c.threads = std::stoi(get("threads"));
      c.seed = std::stoull(get("seed"));
      c.optimizer = get("optimizer");
      c.lr = std::stod(get("lr"));
      c.weight_decay = std::stod(get("weight_decay"));
      c.head_hidden = std::stoi(get("head_hidden"));
      c.moco_queue = std::stoi(get("moco_queue"));
      c.moco_dim = std::stoi(get("moco_dim"));
      c.vicreg_expander = std::stoi(get("vicreg_expander"));
      c.moco_momentum = std::stod(get("moco_momentum"));
      c.moco_temperature = std::stod(get("moco_temperature"));
      c.vip_gamma = std::stod(get("vip_gamma"));
    } catch (const std::logic_error& e) {
      throw std::runtime_error(where + ": bad run settings (" + e.what() + ")");
    }
    return c;
  }
};

// ---------------------------------------------------------------------------------------------
// Networks

nn::Sequential mlp(const std::vector<int64_t>& widths, bool batchnorm, bool last_bias) {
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

// Every module and buffer of a run, registered so that one save/load covers them.
struct NetImpl : nn::Module {
  explicit NetImpl(const Config& c) {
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

  std::vector<torch::Tensor> trainable() {
    std::vector<torch::Tensor> p = backbone->parameters();
    if (head) {
      auto h = head->parameters();
      p.insert(p.end(), h.begin(), h.end());
    }
    return p;
  }

  ResNet backbone{nullptr}, key_backbone{nullptr};
  nn::Sequential head{nullptr}, key_head{nullptr};
  torch::Tensor queue, queue_ptr, target_sum, target_count;
};
TORCH_MODULE(Net);

torch::Tensor safeNorm(const torch::Tensor& x) { return torch::sqrt(x.pow(2).sum(-1) + 1e-12); }

// One training run: data, networks, optimizer, sampler and the objectives' losses.
class Trainer {
 public:
  Trainer(const Config& c, Data data) : c_(c), data_(std::move(data)), net_(c), aug_(augSpec(c.objective)) {
    rng_.seed(c.seed * 0x9E3779B97F4A7C15ull + 0x5eed);
    if (c.optimizer == "sgd") {
      opt_ = std::make_unique<torch::optim::SGD>(
          net_->trainable(), torch::optim::SGDOptions(c.lr).momentum(0.9).weight_decay(c.weight_decay));
    } else if (c.optimizer == "lars") {
      // LARS = SGD with momentum 0.9 over gradients that larsGradients() rescales per tensor.
      opt_ = std::make_unique<torch::optim::SGD>(net_->trainable(), torch::optim::SGDOptions(c.lr).momentum(0.9));
    } else {
      opt_ = std::make_unique<torch::optim::Adam>(net_->trainable(),
                                                  torch::optim::AdamOptions(c.lr).weight_decay(c.weight_decay));
    }
  }

  // The objective's loss on a freshly sampled batch (training mode BatchNorm).
  torch::Tensor loss() {
    net_->train();
    switch (c_.objective) {
      case Objective::motion: return motionLoss();
      case Objective::action: return actionLoss();
      case Objective::mocov2: return mocoLoss();
      case Objective::vicreg: return vicregLoss();
      case Objective::vip: return vipLoss();
      case Objective::r3m: return r3mLoss();
    }
    return {};
  }

  // Mean loss over `batches` batches drawn with `seed`; weights, buffers and the run's RNG are left
  // as they were (BatchNorm running statistics are restored afterwards).
  double evalLoss(int batches, std::uint64_t seed) {
    std::map<std::string, torch::Tensor> saved;
    for (auto& [k, t] : namedTensors(*net_)) saved[k] = t.clone();
    const std::mt19937_64 keep = rng_;
    rng_.seed(seed);
    evaluating_ = true;
    double sum = 0;
    {
      torch::NoGradGuard no_grad;
      for (int i = 0; i < batches; ++i) sum += loss().item<double>();
    }
    evaluating_ = false;
    rng_ = keep;
    torch::NoGradGuard no_grad;
    for (auto& [k, t] : namedTensors(*net_)) t.copy_(saved.at(k));
    return sum / batches;
  }

  // LARS (You et al. 2017, as VICReg uses it): for weight tensors (more than one dimension),
  // g <- (g + wd p) * eta ||p|| / ||g + wd p|| with eta 0.001 (1 when either norm is 0); biases and
  // BatchNorm parameters keep their plain gradient and get no weight decay.
  void larsGradients() {
    torch::NoGradGuard no_grad;
    constexpr double kEta = 0.001;
    for (auto& p : net_->trainable()) {
      if (!p.grad().defined() || p.dim() <= 1) continue;
      torch::Tensor g = p.grad();
      g.add_(p, c_.weight_decay);
      const double pn = p.norm().item<double>(), gn = g.norm().item<double>();
      if (pn > 0 && gn > 0) g.mul_(kEta * pn / gn);
    }
  }

  // One optimizer step; returns its loss.
  float step() {
    torch::Tensor loss = this->loss();
    opt_->zero_grad();
    loss.backward();
    if (c_.optimizer == "lars") larsGradients();
    opt_->step();
    if (pending_keys_.defined()) enqueue();
    return loss.item<float>();
  }

  void save(const std::string& path, int step, const std::vector<float>& losses) {
    torch::serialize::OutputArchive ar, model, optim;
    net_->save(model);
    opt_->save(optim);
    ar.write("model", model);
    ar.write("optimizer", optim);
    ar.write("config", c10::IValue(c_.str()));
    ar.write("step", c10::IValue(static_cast<int64_t>(step)));
    std::ostringstream rng;
    rng << rng_;
    ar.write("rng", c10::IValue(rng.str()));
    ar.write("losses", torch::tensor(losses.empty() ? std::vector<float>{} : losses, torch::kFloat32));
    const std::string tmp = path + ".tmp";
    try {
      ar.save_to(tmp);
    } catch (const c10::Error& e) {
      throw std::runtime_error("cannot write " + tmp + ": " + firstLine(e.what()));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }

  // Restores weights, optimizer, RNG and losses from `ar`; returns the step.
  int load(torch::serialize::InputArchive& ar, std::vector<float>& losses, const std::string& path) {
    try {
      torch::serialize::InputArchive model, optim;
      ar.read("model", model);
      net_->load(model);
      ar.read("optimizer", optim);
      opt_->load(optim);
      c10::IValue step, rng;
      ar.read("step", step);
      ar.read("rng", rng);
      std::istringstream in(rng.toStringRef());
      in >> rng_;
      if (!in) throw std::runtime_error("bad RNG state");
      torch::Tensor l;
      ar.read("losses", l);
      losses.assign(l.data_ptr<float>(), l.data_ptr<float>() + l.numel());
      if (static_cast<int64_t>(losses.size()) != step.toInt()) throw std::runtime_error("loss history does not match the step");
      return static_cast<int>(step.toInt());
    } catch (const c10::Error& e) {
      throw std::runtime_error("cannot read pretraining state " + path + ": " + firstLine(e.what()));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("cannot read pretraining state " + path + ": " + e.what());
    }
  }

  Net& net() { return net_; }
  const Data& data() const { return data_; }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  const LoadedClip& pickClip() { return data_.clips[data_.usable[pick(static_cast<int>(data_.usable.size()))]]; }

  torch::Tensor motionLoss() {
    std::vector<torch::Tensor> a, b, target;
    for (int i = 0; i < c_.batch; ++i) {
      const LoadedClip& clip = pickClip();
      const int n = pick(static_cast<int>(clip.contact.size()));
      int m = pick(static_cast<int>(clip.contact.size()) - 1);
      if (m >= n) ++m;
      const int fn = clip.contact[n], fm = clip.contact[m];
      a.push_back(clip.frames[fn]);
      b.push_back(clip.frames[fm]);
      target.push_back(clip.points[fm] - clip.points[fn]);
    }
    const torch::Tensor x = normalize(torch::stack(a).contiguous());
    const torch::Tensor y = normalize(torch::stack(b).contiguous());
    const torch::Tensor t = torch::stack(target);
    if (!evaluating_) {
      torch::NoGradGuard no_grad;
      net_->target_sum += t.sum(0).to(torch::kFloat64);
      net_->target_count += c_.batch;
    }
    const torch::Tensor q = net_->backbone->forward(torch::cat({x, y}));
    const torch::Tensor pair = torch::cat({q.slice(0, 0, c_.batch), q.slice(0, c_.batch)}, 1);
    const torch::Tensor pred = net_->head->forward(pair).view({c_.batch, c_.keypoints, 3});
    return F::mse_loss(pred, t);
  }

  torch::Tensor actionLoss() {
    std::vector<torch::Tensor> x;
    std::vector<int64_t> label;
    for (int i = 0; i < c_.batch; ++i) {
      const LoadedClip& clip = pickClip();
      x.push_back(clip.frames[pick(clip.count)]);
      label.push_back(clip.verb);
    }
    const torch::Tensor in = normalizeFloat(augment(torch::stack(x).to(torch::kFloat32).div(255.0), aug_, rng_));
    return F::cross_entropy(net_->head->forward(net_->backbone->forward(in)), torch::tensor(label, torch::kInt64));
  }

  // Two augmented views of `batch` random frames, each normalized.
  std::pair<torch::Tensor, torch::Tensor> twoViews() {
    std::vector<torch::Tensor> x;
    for (int i = 0; i < c_.batch; ++i) {
      const LoadedClip& clip = pickClip();
      x.push_back(clip.frames[pick(clip.count)]);
    }
    const torch::Tensor img = torch::stack(x).to(torch::kFloat32).div(255.0);
    torch::Tensor v1 = normalizeFloat(augment(img, aug_, rng_));
    torch::Tensor v2 = normalizeFloat(augment(img, aug_, rng_));
    return {v1, v2};
  }

  torch::Tensor mocoLoss() {
    auto [v1, v2] = twoViews();
    const torch::Tensor q = F::normalize(net_->head->forward(net_->backbone->forward(v1)), F::NormalizeFuncOptions().dim(1));
    torch::Tensor k;
    if (evaluating_) {  // in-batch negatives: the queue is not comparable across training states
      torch::NoGradGuard no_grad;
      k = F::normalize(net_->key_head->forward(net_->key_backbone->forward(v2)), F::NormalizeFuncOptions().dim(1));
      return F::cross_entropy(q.mm(k.t()) / c_.moco_temperature, torch::arange(c_.batch, torch::kInt64));
    }
    {
      torch::NoGradGuard no_grad;
      const double m = c_.moco_momentum;
      auto qp = net_->backbone->parameters(), kp = net_->key_backbone->parameters();
      for (std::size_t i = 0; i < qp.size(); ++i) kp[i].mul_(m).add_(qp[i].detach(), 1 - m);
      qp = net_->head->parameters(), kp = net_->key_head->parameters();
      for (std::size_t i = 0; i < qp.size(); ++i) kp[i].mul_(m).add_(qp[i].detach(), 1 - m);
      k = F::normalize(net_->key_head->forward(net_->key_backbone->forward(v2)), F::NormalizeFuncOptions().dim(1));
    }
    const torch::Tensor pos = (q * k).sum(1, true);
    const torch::Tensor neg = torch::mm(q, net_->queue.clone());
    const torch::Tensor logits = torch::cat({pos, neg}, 1) / c_.moco_temperature;
    pending_keys_ = k;
    return F::cross_entropy(logits, torch::zeros({c_.batch}, torch::kInt64));
  }

  void enqueue() {
    torch::NoGradGuard no_grad;
    const int64_t q = net_->queue.size(1), b = pending_keys_.size(0);
    int64_t ptr = net_->queue_ptr.item<int64_t>();
    for (int64_t i = 0; i < b; ++i) net_->queue.select(1, (ptr + i) % q).copy_(pending_keys_[i]);
    net_->queue_ptr.fill_((ptr + b) % q);
    pending_keys_ = torch::Tensor();
  }

  torch::Tensor vicregBranch(const torch::Tensor& z) {
    const torch::Tensor zc = z - z.mean(0);
    const torch::Tensor std = torch::sqrt(zc.var(0) + 1e-4);
    const torch::Tensor var = torch::relu(1 - std).mean();
    const torch::Tensor cov = zc.t().mm(zc) / (c_.batch - 1);
    const torch::Tensor off = cov.pow(2).sum() - cov.diagonal().pow(2).sum();
    return 25 * var / 2 + off / z.size(1);
  }

  torch::Tensor vicregLoss() {
    auto [v1, v2] = twoViews();
    const torch::Tensor za = net_->head->forward(net_->backbone->forward(v1));
    const torch::Tensor zb = net_->head->forward(net_->backbone->forward(v2));
    return 25 * F::mse_loss(za, zb) + vicregBranch(za) + vicregBranch(zb);
  }

  // Frames of `per` indices per sample, augmented with one crop per sample, normalized; sample-major.
  torch::Tensor sampleFrames(const std::vector<std::pair<const LoadedClip*, std::vector<int>>>& samples, int per) {
    std::vector<torch::Tensor> x;
    for (int j = 0; j < per; ++j)
      for (const auto& [clip, idx] : samples) x.push_back(clip->frames[idx[j]]);
    // Frame-major for the networks (all first frames, then all second ones, ...), but the crop is
    // drawn per sample: reorder to sample-major for augment and back.
    const int64_t b = static_cast<int64_t>(samples.size());
    torch::Tensor img = torch::stack(x).to(torch::kFloat32).div(255.0);  // per*b (frame-major)
    const auto shape = img.sizes().vec();
    torch::Tensor sm = img.view({per, b, shape[1], shape[2], shape[3]}).transpose(0, 1).reshape({per * b, shape[1], shape[2], shape[3]});
    sm = augment(sm, aug_, rng_, per);
    img = sm.view({b, per, shape[1], shape[2], shape[3]}).transpose(0, 1).reshape({per * b, shape[1], shape[2], shape[3]});
    return normalizeFloat(img);
  }

  torch::Tensor vipLoss() {
    std::vector<std::pair<const LoadedClip*, std::vector<int>>> samples;
    for (int i = 0; i < c_.batch; ++i) {
      const LoadedClip& clip = pickClip();
      const int start = pick(clip.count - 1);                   // o_0
      const int goal = start + 1 + pick(clip.count - 1 - start);  // g > start
      const int s = start + pick(goal - start);                 // start <= s < g, s' = s + 1 <= g
      samples.push_back({&clip, {start, s, s + 1, goal}});
    }
    const int64_t b = c_.batch;
    const torch::Tensor e = net_->head->forward(net_->backbone->forward(sampleFrames(samples, 4)));
    const torch::Tensor e0 = e.slice(0, 0, b), es = e.slice(0, b, 2 * b), es1 = e.slice(0, 2 * b, 3 * b), eg = e.slice(0, 3 * b);
    const torch::Tensor v0 = -safeNorm(e0 - eg), vs = -safeNorm(es - eg), vs1 = -safeNorm(es1 - eg);
    const double gamma = c_.vip_gamma, r = -1;
    const torch::Tensor inner = -(r + gamma * vs1 - vs);
    const torch::Tensor lme = torch::logsumexp(inner, 0) - std::log(static_cast<double>(b));
    const torch::Tensor loss = (1 - gamma) * (-v0).mean() + lme;
    const torch::Tensor l1 = e.abs().sum(1).mean(), l2 = safeNorm(e).mean();
    return loss + 0.001 * l1 + 0.001 * l2;
  }

  torch::Tensor r3mLoss() {
    std::vector<std::pair<const LoadedClip*, std::vector<int>>> samples;
    for (int i = 0; i < c_.batch; ++i) {
      const LoadedClip& clip = pickClip();
      std::vector<int> idx;
      while (idx.size() < 3) {  // three distinct frames, sorted
        const int f = pick(clip.count);
        if (std::find(idx.begin(), idx.end(), f) == idx.end()) idx.push_back(f);
      }
      std::sort(idx.begin(), idx.end());
      samples.push_back({&clip, idx});
    }
    const int64_t b = c_.batch;
    const torch::Tensor e = net_->backbone->forward(sampleFrames(samples, 3));  // e0 | e1 | e2
    const torch::Tensor e2 = e.slice(0, 2 * b);
    // Similarity of every s2 to every embedding: -L2 distance. The positive of row i is its s1
    // (column b + i); its s0 and every frame of the other samples are negatives; itself is masked.
    const torch::Tensor d2 = (e2.pow(2).sum(1, true) + e.pow(2).sum(1).unsqueeze(0) - 2 * e2.mm(e.t())).clamp_min(1e-12);
    torch::Tensor sim = -torch::sqrt(d2);
    const torch::Tensor self = torch::arange(b, torch::kInt64) + 2 * b;
    const torch::Tensor mask = torch::zeros({b, 3 * b}, torch::kBool).index_put_({torch::arange(b, torch::kInt64), self}, true);
    sim = sim.masked_fill(mask, -1e9);
    const torch::Tensor loss = F::cross_entropy(sim, torch::arange(b, torch::kInt64) + b);
    const torch::Tensor l1 = e.abs().sum(1).mean(), l2 = safeNorm(e).mean();
    return loss + 1e-5 * l1 + 1e-5 * l2;
  }

  Config c_;
  Data data_;
  Net net_;
  AugSpec aug_;
  std::mt19937_64 rng_;
  std::unique_ptr<torch::optim::Optimizer> opt_;
  torch::Tensor pending_keys_;
  bool evaluating_ = false;
};

// Writes the backbone as a project encoder checkpoint through the registry: a temporary file in
// the project format is loaded with makeEncoder("motion=...") (strict) and saved with
// saveEncoderCheckpoint, so what is written is exactly what `motion=PATH` reads.
void exportBackbone(const ResNet& backbone, int size, int threads, const std::string& path) {
  c10::Dict<std::string, torch::Tensor> tensors;
  for (const auto& [key, t] : namedTensors(*backbone)) tensors.insert(key, t.detach().to(torch::kCPU).contiguous().clone());
  c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
  root.insert("format", std::string("motionbench-encoder"));
  root.insert("version", static_cast<std::int64_t>(1));
  root.insert("arch", backbone->arch.name());
  root.insert("input_size", static_cast<std::int64_t>(size));
  root.insert("backbone", tensors);
  const std::vector<char> bytes = torch::pickle_save(root);
  const std::string tmp = path + ".export.tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + tmp);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("write error on " + tmp);
  }
  EncoderOptions o;
  o.threads = threads;
  o.input_size = size;
  try {
    const auto encoder = makeEncoder("motion=" + tmp, o);
    saveEncoderCheckpoint(*encoder, path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::remove(tmp.c_str());
}


// Opens a state file and reads its run settings.
Config readStateConfig(torch::serialize::InputArchive& ar, const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("pretraining state " + path + " does not exist");
  try {
    ar.load_from(path);
    c10::IValue cfg;
    ar.read("config", cfg);
    return Config::parse(cfg.toStringRef(), path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot read pretraining state " + path + ": " + firstLine(e.what()));
  }
}

}  // namespace

PretrainResult pretrain(const PretrainOptions& o, const StepCallback& on_step) {
  if (o.out.empty()) throw std::runtime_error("no output checkpoint given (--out)");
  if (o.steps < 0) throw std::runtime_error("steps must be >= 0");
  if (o.size < 16 || o.size > 1024) throw std::runtime_error("image size must be in 16..1024");
  if (o.threads < 1) throw std::runtime_error("threads must be at least 1");
  if (o.checkpoint_every < 0) throw std::runtime_error("checkpoint interval must be >= 0");
  // A NaN or infinite --lr (or weight decay) used to fall back to the default silently.
  if (!std::isfinite(o.lr) || !std::isfinite(o.weight_decay))
    throw std::runtime_error("lr and weight decay must be finite numbers");
  const ObjectiveDefaults def = objectiveDefaults(o.objective);
  Config c;
  c.objective = o.objective;
  c.mark = o.mark;
  if (o.backbone.rfind("resnet", 0) != 0) throw std::runtime_error("unknown backbone '" + o.backbone + "' (known: resnet18, resnet34, resnet50)");
  try {
    c.depth = resnetArch(std::stoi(o.backbone.substr(6))).depth;
  } catch (const std::logic_error&) {
    throw std::runtime_error("unknown backbone '" + o.backbone + "' (known: resnet18, resnet34, resnet50)");
  }
  c.batch = o.batch > 0 ? o.batch : def.batch;
  if (c.batch < 2) throw std::runtime_error("batch must be at least 2 (BatchNorm and the contrastive losses need it)");
  c.size = o.size;
  c.threads = o.threads;
  c.seed = o.seed;
  c.optimizer = def.optimizer;
  c.lr = o.lr > 0 ? o.lr : def.lr;
  c.weight_decay = o.weight_decay >= 0 ? o.weight_decay : def.weight_decay;
  c.head_hidden = o.head_hidden;
  c.moco_queue = o.moco_queue;
  c.moco_dim = o.moco_dim;
  c.vicreg_expander = o.vicreg_expander;
  c.moco_momentum = o.moco_momentum;
  c.moco_temperature = o.moco_temperature;
  c.vip_gamma = o.vip_gamma;
  if (c.head_hidden < 1 || c.moco_queue < 1 || c.moco_dim < 1 || c.vicreg_expander < 1)
    throw std::runtime_error("head, queue and expander sizes must be positive");

  setCpuThreads(c.threads);
  Data data = loadData(o.data, o.objective, o.mark, o.size);
  c.keypoints = data.keypoints;
  c.verbs = data.verbs;
  if (o.objective == Objective::action && c.verbs < 2)
    throw std::runtime_error("clip dataset " + o.data + " has fewer than two verbs (objective action)");

  PretrainResult result;
  result.checkpoint = o.out;
  result.state = o.out + ".state";
  result.loss_csv = o.out + ".loss.csv";
  const std::filesystem::path parent = std::filesystem::path(o.out).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);

  try {
    Trainer trainer(c, std::move(data));
    int step = 0;
    if (o.resume && std::filesystem::exists(result.state)) {
      torch::serialize::InputArchive ar;
      const Config saved = readStateConfig(ar, result.state);
      if (saved.str() != c.str())
        throw std::runtime_error("cannot resume " + result.state + ": it was made with other settings\n  saved: " +
                                 saved.str() + "\n  now:   " + c.str());
      step = trainer.load(ar, result.losses, result.state);
    }
    result.start_step = step;
    const auto t0 = std::chrono::steady_clock::now();
    while (step < o.steps) {
      const float loss = trainer.step();
      ++step;
      if (!std::isfinite(loss))
        throw std::runtime_error("non-finite loss at step " + std::to_string(step) + " (try a lower --lr)");
      result.losses.push_back(loss);
      // Only the resumable state: OUT itself is written once, at the end, so that its existence
      // means a finished run (an interrupted one is not mistaken for the encoder).
      if (o.checkpoint_every > 0 && step % o.checkpoint_every == 0 && step < o.steps)
        trainer.save(result.state, step, result.losses);
      if (on_step) on_step(step, o.steps, loss);
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int ran = step - result.start_step;
    result.steps_per_second = ran > 0 && result.seconds > 0 ? ran / result.seconds : 0;
    trainer.save(result.state, step, result.losses);
    exportBackbone(trainer.net()->backbone, c.size, c.threads, result.checkpoint);
  } catch (const c10::Error& e) {
    throw std::runtime_error("pretraining " + to_string(o.objective) + " on " + o.data + ": " + firstLine(e.what()));
  }
  writeLossCsv(result.losses, result.loss_csv);
  if (o.plot) {
    const std::string png = o.out + ".loss.png";
    try {
      writeLossPlot(result.losses, "bench pretrain " + to_string(o.objective) + (o.mark ? " +mark" : "") + " (" +
                                       o.backbone + ", " + std::to_string(c.size) + " px, batch " + std::to_string(c.batch) + ")",
                    png);
      result.loss_png = png;
    } catch (const std::runtime_error& e) {
      result.plot_warning = e.what();
    }
  }
  return result;
}

namespace {

// A motion run restored from its state file, ready for inference.
struct MotionModel {
  Config config;
  std::unique_ptr<Trainer> trainer;
};

MotionModel loadMotionModel(const std::string& state_path, int threads, Data data) {
  torch::serialize::InputArchive ar;
  MotionModel m;
  m.config = readStateConfig(ar, state_path);
  if (m.config.objective != Objective::motion)
    throw std::runtime_error(state_path + " is a " + to_string(m.config.objective) + " run, not a motion run");
  if (data.keypoints && data.keypoints != m.config.keypoints)
    throw std::runtime_error("clip dataset has K = " + std::to_string(data.keypoints) + " but " + state_path +
                             " was trained with K = " + std::to_string(m.config.keypoints));
  setCpuThreads(threads);
  m.trainer = std::make_unique<Trainer>(m.config, std::move(data));
  std::vector<float> losses;
  m.trainer->load(ar, losses, state_path);
  m.trainer->net()->eval();
  return m;
}

}  // namespace

MotionEvaluation evaluateMotion(const std::string& state_path, const std::string& data_dir, int threads) {
  torch::serialize::InputArchive probe;
  const Config cfg = readStateConfig(probe, state_path);
  if (cfg.objective != Objective::motion)
    throw std::runtime_error(state_path + " is a " + to_string(cfg.objective) + " run, not a motion run");
  MotionModel m = loadMotionModel(state_path, threads, loadData(data_dir, Objective::motion, cfg.mark, cfg.size));
  torch::NoGradGuard no_grad;
  Net& net = m.trainer->net();
  const torch::Tensor mean = (net->target_sum / net->target_count.clamp_min(1)).to(torch::kFloat32);
  MotionEvaluation ev;
  double se = 0, se_mean = 0, se_zero = 0;
  const int k = m.config.keypoints;
  for (int ci : m.trainer->data().usable) {
    const LoadedClip& clip = m.trainer->data().clips[ci];
    const torch::Tensor idx = torch::tensor(std::vector<int64_t>(clip.contact.begin(), clip.contact.end()), torch::kInt64);
    const torch::Tensor q = net->backbone->forward(normalize(clip.frames.index_select(0, idx)));
    const torch::Tensor p = clip.points.index_select(0, idx);
    const int64_t n = idx.size(0);
    // All ordered pairs (a, b), a != b.
    std::vector<int64_t> ia, ib;
    for (int64_t a = 0; a < n; ++a)
      for (int64_t b = 0; b < n; ++b)
        if (a != b) ia.push_back(a), ib.push_back(b);
    const torch::Tensor ta = torch::tensor(ia, torch::kInt64), tb = torch::tensor(ib, torch::kInt64);
    const torch::Tensor pred = net->head->forward(torch::cat({q.index_select(0, ta), q.index_select(0, tb)}, 1)).view({-1, k, 3});
    const torch::Tensor target = p.index_select(0, tb) - p.index_select(0, ta);
    se += (pred - target).pow(2).sum().item<double>();
    se_mean += (mean.unsqueeze(0) - target).pow(2).sum().item<double>();
    se_zero += target.pow(2).sum().item<double>();
    ev.pairs += static_cast<int64_t>(ia.size());
  }
  const double values = static_cast<double>(ev.pairs) * k * 3;
  ev.mse = se / values;
  ev.mean_mse = se_mean / values;
  ev.zero_mse = se_zero / values;
  return ev;
}

double objectiveLoss(const std::string& state_path, const std::string& data_dir, int batches, std::uint64_t seed,
                     int threads) {
  if (batches < 1) throw std::runtime_error("objectiveLoss: batches must be at least 1");
  torch::serialize::InputArchive ar;
  const Config cfg = readStateConfig(ar, state_path);
  Data data = loadData(data_dir, cfg.objective, cfg.mark, cfg.size);
  if (data.keypoints != cfg.keypoints || data.verbs != cfg.verbs)
    throw std::runtime_error("clip dataset " + data_dir + " does not match the keypoints/verbs of " + state_path);
  setCpuThreads(threads);
  Trainer trainer(cfg, std::move(data));
  std::vector<float> losses;
  trainer.load(ar, losses, state_path);
  try {
    return trainer.evalLoss(batches, seed);
  } catch (const c10::Error& e) {
    throw std::runtime_error("evaluating " + state_path + " on " + data_dir + ": " + firstLine(e.what()));
  }
}

std::vector<float> predictMotion(const std::string& state_path, const std::uint8_t* frames, int count, int height,
                                 int width, int threads) {
  if (count < 2) throw std::runtime_error("predictMotion needs at least two frames");
  Data empty;
  MotionModel m = loadMotionModel(state_path, threads, std::move(empty));
  torch::NoGradGuard no_grad;
  const std::vector<std::uint8_t> rgb(frames, frames + static_cast<std::size_t>(count) * height * width * 3);
  const torch::Tensor q = m.trainer->net()->backbone->forward(normalize(toSquare(rgb, count, height, width, m.config.size)));
  const torch::Tensor pred =
      m.trainer->net()->head->forward(torch::cat({q.slice(0, 0, count - 1), q.slice(0, 1)}, 1)).contiguous();
  return {pred.data_ptr<float>(), pred.data_ptr<float>() + pred.numel()};
}

}  // namespace mb
