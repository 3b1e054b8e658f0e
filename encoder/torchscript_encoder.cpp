// The `torchscript=PATH` encoder: a user's TorchScript module behind the common Encoder interface.

#include "encoder/torchscript_encoder.h"

#include "encoder/cpu_threads.h"
#include "encoder/hash.h"
#include "encoder/image_io.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mb {
namespace {

// Changes whenever the preprocessing code changes meaning.
const char* kPreprocessing = "rgb-u8;opencv-resize(area-shrink,bilinear-grow);x/255;nchw;module-normalizes;v1";

std::string shapeText(const torch::Tensor& t) {
  std::string s = "(";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + ")";
}

std::string firstLine(const c10::Error& e) {
  const std::string what = e.what();
  return what.substr(0, what.find('\n'));
}

/// The last non-empty line of `text` (where TorchScript's tracebacks state the cause).
std::string lastLine(const std::string& text) {
  const std::size_t end = text.find_last_not_of("\n ");
  if (end == std::string::npos) return text;
  const std::size_t newline = text.rfind('\n', end);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  return text.substr(begin, end + 1 - begin);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("torchscript encoder: cannot open " + path);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("torchscript encoder: read error on " + path);
  return bytes;
}

class TorchScriptEncoder final : public Encoder {
 public:
  TorchScriptEncoder(const std::string& path, EncoderOptions opts) : path_(path), opts_(opts) {
    if (opts_.threads < 0) throw std::invalid_argument("encoder threads must be >= 0");
    if (opts_.batch_size < 1) throw std::invalid_argument("encoder batch size must be >= 1");
    if (opts_.input_size < 0 || opts_.input_size > 4096) throw std::invalid_argument("encoder input size must be in 1..4096");
    if (opts_.backend == Backend::onednn)
      throw std::runtime_error("torchscript encoder " + path + ": the oneDNN engine runs ResNets only; use backend auto or libtorch");
    if (opts_.threads == 0) opts_.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (opts_.input_size == 0) opts_.input_size = 224;
    const std::string bytes = readFile(path);
    const bool cuda = torch::cuda::is_available();
    device_ = cuda ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
    backend_ = cuda ? "libtorch-jit/cuda" : "libtorch-jit/cpu";
    try {
      std::istringstream in(bytes);
      module_ = torch::jit::load(in, device_);
    } catch (const c10::Error& e) {
      throw std::runtime_error("torchscript encoder: " + path + " is not a TorchScript archive (" + firstLine(e) +
                               "); export it with torch.jit.trace or torch.jit.script and .save()");
    }
    module_.eval();
    if (opts_.precision == Precision::bf16) module_.to(torch::kBFloat16);
    setCpuThreads(opts_.threads);
    const int s = opts_.input_size;
    const torch::Tensor probe = run(torch::full({2, 3, s, s}, 0.5f), 2);
    dim_ = probe.size(1);
    Hasher h;
    h.update(std::string("mb-torchscript-fingerprint/1"));
    h.update(bytes.data(), bytes.size());
    h.update(std::string(kPreprocessing));
    h.update(to_string(opts_.precision));
    h.update(backend_);
    h.updateU64(static_cast<std::uint64_t>(s));
    fingerprint_ = h.hex();
  }

  std::string name() const override { return "torchscript"; }
  std::int64_t embeddingSize() const override { return dim_; }
  int inputSize() const override { return opts_.input_size; }
  const EncoderOptions& options() const override { return opts_; }
  std::string fingerprint() const override { return fingerprint_; }
  std::string backendName() const override { return backend_; }

  Features encode(const ImagesView& images) override {
    if (images.count < 0 || (images.count > 0 && (images.height < 1 || images.width < 1 || !images.data)))
      throw std::invalid_argument("encode: bad image batch (" + std::to_string(images.count) + " x " +
                                  std::to_string(images.height) + " x " + std::to_string(images.width) + ")");
    Features out;
    out.rows = images.count;
    out.dim = dim_;
    out.values.resize(static_cast<std::size_t>(out.rows * out.dim));
    setCpuThreads(opts_.threads);
    const int s = opts_.input_size;
    forEachInputBatch(images, opts_.batch_size, s, [&](std::int64_t begin, const ImagesView& chunk) {
      const std::int64_t n = chunk.count;
      const torch::Tensor x = torch::from_blob(const_cast<std::uint8_t*>(chunk.data), {chunk.count, s, s, 3}, torch::kUInt8)
                                  .permute({0, 3, 1, 2})
                                  .to(torch::kFloat32)
                                  .div(255.0)
                                  .contiguous();
      const torch::Tensor y = run(x, n);
      std::memcpy(out.values.data() + begin * dim_, y.data_ptr<float>(), static_cast<std::size_t>(y.numel()) * sizeof(float));
    });
    return out;
  }

 private:
  /// The module's output for `x` (n x 3 x S x S, float32, CPU) as a contiguous float32 CPU (n, D)
  /// tensor, checked for its type, rank, batch size, width (after the probe) and finiteness.
  torch::Tensor run(const torch::Tensor& x, std::int64_t n) {
    const std::string input = "input " + shapeText(x);
    c10::IValue result;
    try {
      torch::NoGradGuard no_grad;
      torch::Tensor in = x.to(device_);
      if (opts_.precision == Precision::bf16) in = in.to(torch::kBFloat16);
      result = module_.forward({in});
    } catch (const c10::Error& e) {
      throw std::runtime_error("torchscript encoder " + path_ + ": forward on " + input + " failed: " + firstLine(e));
    } catch (const std::exception& e) {  // the interpreter's error: a traceback ending in the cause
      throw std::runtime_error("torchscript encoder " + path_ + ": forward on " + input + " failed: " + lastLine(e.what()));
    }
    if (!result.isTensor())
      throw std::runtime_error("torchscript encoder " + path_ + ": forward on " + input + " returned a " +
                               result.tagKind() + ", not a tensor of shape (" + std::to_string(n) + ", D)");
    const torch::Tensor y = result.toTensor().to(torch::kCPU, torch::kFloat32).contiguous();
    if (y.dim() != 2 || y.size(0) != n || y.size(1) < 1 || (dim_ > 0 && y.size(1) != dim_))
      throw std::runtime_error("torchscript encoder " + path_ + ": forward on " + input + " returned shape " +
                               shapeText(y) + ", expected (" + std::to_string(n) + ", " +
                               (dim_ > 0 ? std::to_string(dim_) : std::string("D")) + ")");
    const float* v = y.data_ptr<float>();
    for (std::int64_t i = 0; i < y.numel(); ++i)
      if (!std::isfinite(v[i]))
        throw std::runtime_error("torchscript encoder " + path_ + ": feature " + std::to_string(i % y.size(1)) +
                                 " of image " + std::to_string(i / y.size(1)) + " of " + input + " is " +
                                 std::to_string(v[i]) + "; non-finite features are never a policy input");
    return y;
  }

  std::string path_;
  EncoderOptions opts_;
  torch::jit::Module module_;
  torch::Device device_{torch::kCPU};
  std::int64_t dim_ = 0;
  std::string fingerprint_, backend_;
};

}  // namespace

std::unique_ptr<Encoder> makeTorchScriptEncoder(const std::string& path, const EncoderOptions& options) {
  return std::make_unique<TorchScriptEncoder>(path, options);
}

}  // namespace mb
