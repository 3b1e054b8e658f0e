// The ResNet encoder behind every spec of makeEncoder: libtorch model (reference, CUDA) plus the
// oneDNN engine on CPU, the registry, fingerprints and project checkpoints.

#include "common/parse_number.h"

#include "common/temp_file.h"
#include "encoder/checkpoint.h"
#include "encoder/cpu_threads.h"
#include "encoder/encoder.h"
#include "encoder/hash.h"
#include "encoder/image_io.h"
#include "encoder/imagenet_normalization.h"
#include "encoder/onednn_resnet.h"
#include "encoder/resnet.h"
#include "encoder/torchscript_encoder.h"


#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

namespace mb {

std::string to_string(Precision p) { return p == Precision::bf16 ? "bf16" : "fp32"; }

Precision parsePrecision(const std::string& s) {
  if (s == "fp32") return Precision::fp32;
  if (s == "bf16") return Precision::bf16;
  throw std::invalid_argument("unknown precision '" + s + "' (known: fp32, bf16)");
}

std::string to_string(Backend b) {
  switch (b) {
    case Backend::automatic: return "auto";
    case Backend::onednn: return "onednn";
    case Backend::libtorch: return "libtorch";
  }
  return "?";
}

Backend parseBackend(const std::string& s) {
  if (s == "auto") return Backend::automatic;
  if (s == "onednn") return Backend::onednn;
  if (s == "libtorch") return Backend::libtorch;
  throw std::invalid_argument("unknown backend '" + s + "' (known: auto, onednn, libtorch)");
}

namespace {

// Changes whenever the preprocessing code changes meaning.
const char* kPreprocessing = "rgb-u8;opencv-resize(area-shrink,bilinear-grow);x/255;imagenet-mean-std;v1";

std::vector<float> to_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.to(torch::kCPU, torch::kFloat32).contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

FoldedConv fold(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn) {
  torch::NoGradGuard no_grad;
  const auto& o = conv->options;
  FoldedConv f;
  f.in_channels = static_cast<int>(o.in_channels());
  f.out_channels = static_cast<int>(o.out_channels());
  f.kernel = static_cast<int>((*o.kernel_size())[0]);
  f.stride = static_cast<int>((*o.stride())[0]);
  f.padding = static_cast<int>((*c10::get<torch::ExpandingArray<2>>(o.padding()))[0]);
  const torch::Tensor scale = bn->weight / torch::sqrt(bn->running_var + bn->options.eps());
  f.weight = to_vector(conv->weight * scale.view({-1, 1, 1, 1}));
  f.bias = to_vector(bn->bias - bn->running_mean * scale);
  return f;
}

FoldedResNet fold(ResNet& model, const torch::Tensor& head_w, const torch::Tensor& head_b) {
  FoldedResNet net;
  for (int c = 0; c < 3; ++c) {
    net.mean[c] = kImageNetMean[c];
    net.std[c] = kImageNetStd[c];
  }
  net.stem = fold(model->conv1, model->bn1);
  for (auto& layer : model->layers) {
    for (const auto& m : *layer) {
      auto block = m.ptr<ResNetBlockImpl>();
      FoldedBlock b;
      b.convs.push_back(fold(block->conv1, block->bn1));
      b.convs.push_back(fold(block->conv2, block->bn2));
      if (block->bottleneck) b.convs.push_back(fold(block->conv3, block->bn3));
      if (block->downsample) {
        b.has_downsample = true;
        b.downsample = fold(torch::nn::Conv2d(std::dynamic_pointer_cast<torch::nn::Conv2dImpl>((*block->downsample)[0])),
                            torch::nn::BatchNorm2d(std::dynamic_pointer_cast<torch::nn::BatchNorm2dImpl>((*block->downsample)[1])));
      }
      net.blocks.push_back(std::move(b));
    }
  }
  net.feature_dim = static_cast<int>(model->arch.featureDim());
  if (head_w.defined()) {
    net.head_weight = to_vector(head_w);
    net.head_bias = to_vector(head_b);
    net.head_out = static_cast<int>(head_w.size(0));
  }
  return net;
}

class ResNetEncoder final : public Encoder {
 public:
  ResNetEncoder(std::string name, ResNet model, torch::Tensor head_w, torch::Tensor head_b, EncoderOptions opts,
                int default_size)
      : name_(std::move(name)), model_(std::move(model)), head_w_(std::move(head_w)), head_b_(std::move(head_b)), opts_(opts) {
    if (opts_.threads < 0) throw std::invalid_argument("encoder threads must be >= 0");
    if (opts_.batch_size < 1) throw std::invalid_argument("encoder batch size must be >= 1");
    if (opts_.input_size < 0 || opts_.input_size > 4096) throw std::invalid_argument("encoder input size must be in 1..4096");
    if (opts_.threads == 0) opts_.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    input_size_ = opts_.input_size > 0 ? opts_.input_size : default_size;
    opts_.input_size = input_size_;
    model_->eval();
    const bool cuda = opts_.backend != Backend::onednn && torch::cuda::is_available();
    if (opts_.backend == Backend::onednn && !onednnAvailable()) {
      throw std::runtime_error("backend onednn requested but this build has no oneDNN engine");
    }
    const bool bf16 = opts_.precision == Precision::bf16;
    if (opts_.backend == Backend::onednn && bf16 && !onednnBf16Available())
      throw std::runtime_error("backend onednn: bf16 needs AVX512 on the CPU, which offers " + onednnIsa() +
                               "; use precision fp32 or the libtorch backend");
    // The automatic backend takes oneDNN only on AVX512 CPUs: there the engine ran at 77-99 % of
    // the GEMM roofline (docs/encoders.md); on an AVX2-only EPYC it ran ResNet-18 at 1.9 img/s
    // against libtorch's 76 (96 px, batch 10, 2 threads), and it has no bf16 primitives there.
    const bool onednn = opts_.backend == Backend::onednn || (opts_.backend == Backend::automatic && onednnBf16Available());
    if (!cuda && onednn && onednnAvailable()) {
      engine_ = std::make_unique<OneDnnResNet>(fold(model_, head_w_, head_b_), opts_.precision);
      backend_ = "onednn/cpu";
      const std::string isa = onednnIsa();
      if (opts_.precision == Precision::bf16 && isa != "avx512_core_bf16" && isa != "avx512_core_amx") {
        static bool warned = false;
        if (!warned) std::fprintf(stderr, "encoder: warning: bf16 on a CPU without AVX512-BF16/AMX (%s) is emulated and slow\n", isa.c_str());
        warned = true;
      }
    } else {
      device_ = cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
      if (cuda && opts_.precision == Precision::fp32) {
        // fp32 means fp32: TF32 convolutions/matmuls (a libtorch default on recent GPUs) would break parity.
        at::globalContext().setAllowTF32CuDNN(false);
        at::globalContext().setAllowTF32CuBLAS(false);
      }
      backend_ = cuda ? "libtorch/cuda" : "libtorch/cpu";
      run_model_ = model_;
      if (opts_.precision == Precision::bf16) {
        run_model_ = ResNet(model_->arch);
        loadStrict(*run_model_, namedTensors(*model_), "bf16 copy");
        run_model_->eval();
        run_model_->to(torch::kBFloat16);
      }
      run_model_->to(device_);
    }
    fingerprint_ = computeFingerprint();
  }

  std::string name() const override { return name_; }
  std::int64_t embeddingSize() const override { return head_w_.defined() ? head_w_.size(0) : model_->arch.featureDim(); }
  int inputSize() const override { return input_size_; }
  const EncoderOptions& options() const override { return opts_; }
  std::string fingerprint() const override { return fingerprint_; }
  std::string backendName() const override { return backend_; }

  Features encode(const ImagesView& images) override {
    if (images.count < 0 || (images.count > 0 && (images.height < 1 || images.width < 1 || !images.data))) {
      throw std::invalid_argument("encode: bad image batch (" + std::to_string(images.count) + " x " +
                                  std::to_string(images.height) + " x " + std::to_string(images.width) + ")");
    }
    Features out;
    out.rows = images.count;
    out.dim = embeddingSize();
    out.values.resize(static_cast<std::size_t>(out.rows * out.dim));
    setCpuThreads(opts_.threads);
    forEachInputBatch(images, opts_.batch_size, input_size_, [&](std::int64_t begin, const ImagesView& chunk) {
      float* dst = out.values.data() + begin * out.dim;
      if (engine_) {
        engine_->forward(chunk, dst, opts_.threads);
      } else {
        try {
          forwardLibtorch(chunk, dst);
        } catch (const c10::Error& e) {
          const std::string what = e.what();
          throw std::runtime_error("encoder " + name_ + " (" + backend_ + "): " + what.substr(0, what.find('\n')));
        }
      }
    });
    for (std::size_t i = 0; i < out.values.size(); ++i)
      if (!std::isfinite(out.values[i]))
        throw std::runtime_error("encoder " + name_ + " (" + backend_ + "): feature " +
                                 std::to_string(i % static_cast<std::size_t>(out.dim)) + " of image " +
                                 std::to_string(i / static_cast<std::size_t>(out.dim)) + " of the batch is " +
                                 std::to_string(out.values[i]) + "; non-finite features are never a policy input");
    return out;
  }

  const ResNet& model() const { return model_; }
  bool hasHead() const { return head_w_.defined(); }

 private:
  void forwardLibtorch(const ImagesView& chunk, float* dst) {
    torch::NoGradGuard no_grad;
    torch::Tensor x = torch::from_blob(const_cast<std::uint8_t*>(chunk.data), {chunk.count, chunk.height, chunk.width, 3},
                                       torch::kUInt8)
                          .to(device_)
                          .permute({0, 3, 1, 2})
                          .to(torch::kFloat32)
                          .div(255.0);
    const auto opts = torch::TensorOptions().device(device_).dtype(torch::kFloat32);
    x = (x - torch::tensor({kImageNetMean[0], kImageNetMean[1], kImageNetMean[2]}, opts).view({1, 3, 1, 1})) /
        torch::tensor({kImageNetStd[0], kImageNetStd[1], kImageNetStd[2]}, opts).view({1, 3, 1, 1});
    if (opts_.precision == Precision::bf16) {
      x = x.to(torch::kBFloat16).contiguous(torch::MemoryFormat::ChannelsLast);
    } else {
      x = x.contiguous();
    }
    torch::Tensor y = run_model_->forward(x).to(torch::kFloat32);
    if (head_w_.defined()) y = torch::addmm(head_b_.to(device_), y, head_w_.to(device_).t());
    y = y.to(torch::kCPU).contiguous();
    std::memcpy(dst, y.data_ptr<float>(), static_cast<std::size_t>(y.numel()) * sizeof(float));
  }

  std::string computeFingerprint() const {
    Hasher h;
    h.update(std::string("mb-encoder-fingerprint/1"));
    h.update(model_->arch.name());
    auto add = [&](const std::string& key, const torch::Tensor& t) {
      const torch::Tensor c = t.to(torch::kCPU).contiguous();
      h.update(key);
      for (auto s : c.sizes()) h.updateU64(static_cast<std::uint64_t>(s));
      h.update(c.data_ptr(), static_cast<std::size_t>(c.numel() * c.element_size()));
    };
    for (const auto& [key, t] : namedTensors(*model_)) {
      if (key.find("num_batches_tracked") == std::string::npos) add(key, t);
    }
    if (head_w_.defined()) {
      add("head.weight", head_w_);
      add("head.bias", head_b_);
    }
    h.update(std::string(kPreprocessing));
    h.update(to_string(opts_.precision));
    // bf16 results depend on where rounding happens, so the backend is part of a bf16 fingerprint.
    if (opts_.precision == Precision::bf16) h.update(backend_);
    h.updateU64(static_cast<std::uint64_t>(input_size_));
    return h.hex();
  }

  std::string name_;
  ResNet model_;
  torch::Tensor head_w_, head_b_;
  EncoderOptions opts_;
  int input_size_ = 224;
  std::string fingerprint_, backend_;
  std::unique_ptr<OneDnnResNet> engine_;
  ResNet run_model_{nullptr};
  torch::Device device_{torch::kCPU};
};

}  // namespace

std::string encoderSpecHelp() {
  return "resnet18:random | resnet34:random | resnet50:random[:SEED]  randomly initialized backbone\n"
         "imagenet=PATH   torchvision ImageNet state_dict\n"
         "r3m=PATH        R3M checkpoint\n"
         "vip=PATH        VIP checkpoint (1024-d after its Linear)\n"
         "mocov2=PATH     MoCo v2 checkpoint (encoder_q)\n"
         "vicreg=PATH     VICReg backbone state_dict\n"
         "motion=PATH     the project's own encoder checkpoint\n"
         "torchscript=PATH  any TorchScript module: float32 N x 3 x S x S RGB in [0, 1] -> (N, D)\n"
         "append @N to any spec for an N x N input (default 224)";
}

std::unique_ptr<Encoder> makeEncoder(const std::string& spec_in, const EncoderOptions& options) {
  std::string spec = spec_in;
  int size = 0;
  std::smatch m;
  if (std::regex_match(spec_in, m, std::regex(R"((.*)@(\d{1,4}))"))) {
    spec = m[1];
    size = std::stoi(m[2]);
    if (size < 1) throw std::runtime_error("encoder spec '" + spec_in + "': input size must be at least 1");
  }
  EncoderOptions opts = options;
  if (opts.input_size == 0) opts.input_size = size;
  try {
    if (std::regex_match(spec, m, std::regex(R"(resnet(\d+):random(?::(\d+))?)"))) {
      const std::string where = "encoder spec '" + spec_in + "'";  // std::stoull said only "stoull"
      const ResNetArch arch = resnetArch(static_cast<int>(parseInteger(m[1].str(), 0, 1000, "ResNet depth", where)));
      const std::uint64_t seed = m[2].matched ? parseUnsigned(m[2].str(), "seed", where) : 0;
      ResNet model(arch);
      model->initRandom(seed);
      return std::make_unique<ResNetEncoder>(spec, model, torch::Tensor(), torch::Tensor(), opts, 224);
    }
    const auto eq = spec.find('=');
    if (eq != std::string::npos && eq > 0 && eq + 1 < spec.size()) {
      const std::string format_name = spec.substr(0, eq), path = spec.substr(eq + 1);
      if (format_name == "torchscript") return makeTorchScriptEncoder(path, opts);
      const CheckpointFormat format = parseCheckpointFormat(format_name);
      ImportedCheckpoint ck = importCheckpoint(path, format);
      ResNet model(ck.arch);
      loadStrict(*model, ck.backbone, "checkpoint " + path);
      return std::make_unique<ResNetEncoder>(format_name, model, ck.head_weight, ck.head_bias, opts,
                                             ck.input_size > 0 ? ck.input_size : 224);
    }
  } catch (const c10::Error& e) {
    const std::string what = e.what();
    throw std::runtime_error("encoder spec '" + spec_in + "': " + what.substr(0, what.find('\n')));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("encoder spec '" + spec_in + "': " + e.what());
  }
  throw std::runtime_error("encoder spec '" + spec_in + "' is not one of:\n" + encoderSpecHelp());
}

void saveEncoderCheckpoint(const Encoder& encoder, const std::string& path) {
  const auto* e = dynamic_cast<const ResNetEncoder*>(&encoder);
  if (!e) throw std::invalid_argument("saveEncoderCheckpoint: not a ResNet encoder");
  if (e->hasHead()) throw std::invalid_argument("saveEncoderCheckpoint: project checkpoints hold a backbone only; " + e->name() + " has a head");
  c10::Dict<std::string, torch::Tensor> backbone;
  for (const auto& [key, t] : namedTensors(*e->model())) backbone.insert(key, t.to(torch::kCPU).contiguous());
  c10::impl::GenericDict root(c10::StringType::get(), c10::AnyType::get());
  root.insert("format", std::string("motionbench-encoder"));
  root.insert("version", static_cast<std::int64_t>(1));
  root.insert("arch", e->model()->arch.name());
  root.insert("input_size", static_cast<std::int64_t>(e->inputSize()));
  root.insert("backbone", backbone);
  const std::vector<char> bytes = torch::pickle_save(root);
  TempFile tmp(path);
  if (!writeAll(tmp.fd(), bytes.data(), bytes.size()))
    throw std::runtime_error("cannot write " + tmp.path() + ": " + std::strerror(errno));
  tmp.commit();
}

}  // namespace mb
