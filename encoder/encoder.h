#pragma once
// The one interface every visual encoder of the benchmark plugs in through, and the registry that
// builds an encoder from a spec string. This header does not include libtorch.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mb {

/// A read-only view of `count` RGB images of `height` x `width` pixels, uint8, laid out
/// N x H x W x 3 (row-major, channels last, no padding between rows or images).
struct ImagesView {
  const std::uint8_t* data = nullptr;
  std::int64_t count = 0, height = 0, width = 0;
  /// Bytes in one image: height * width * 3.
  std::int64_t imageBytes() const { return height * width * 3; }
  /// The images [begin, begin + n) as a view into the same memory.
  ImagesView slice(std::int64_t begin, std::int64_t n) const;
};

/// An owning batch of RGB uint8 images, N x H x W x 3 (see ImagesView).
struct Images {
  std::vector<std::uint8_t> pixels;
  std::int64_t count = 0, height = 0, width = 0;
  /// A view of all the images.
  ImagesView view() const { return {pixels.data(), count, height, width}; }
};

/// Float features, `rows` x `dim`, row-major: row i is the embedding of image i.
struct Features {
  std::vector<float> values;
  std::int64_t rows = 0, dim = 0;
  /// Pointer to the first value of row i.
  const float* row(std::int64_t i) const { return values.data() + i * dim; }
};

/// The smallest cosine similarity between corresponding rows of `a` and `b` (-2 when their shapes
/// differ); 1 means every pair points the same way.
double minRowCosine(const Features& a, const Features& b);

/// The largest absolute difference between corresponding values (infinity when shapes differ).
double maxAbsDifference(const Features& a, const Features& b);

/// Numeric precision of the encoder's forward pass. fp32 is the reference (parity) path; bf16 runs
/// convolutions in bfloat16 with fp32 accumulation and fp32 output features.
enum class Precision { fp32, bf16 };

/// "fp32" or "bf16".
std::string to_string(Precision p);
/// Parses "fp32" or "bf16"; throws std::invalid_argument otherwise.
Precision parsePrecision(const std::string& s);

/// Which implementation runs the forward pass: `automatic` picks the oneDNN engine on CPU when it
/// was built in (else libtorch), and libtorch on a CUDA device when one is available; `onednn` and
/// `libtorch` force one (an error if that one is unavailable).
enum class Backend { automatic, onednn, libtorch };

/// "auto", "onednn" or "libtorch".
std::string to_string(Backend b);
/// Parses "auto", "onednn" or "libtorch"; throws std::invalid_argument otherwise.
Backend parseBackend(const std::string& s);

/// How an encoder runs; none of these change which weights are loaded.
struct EncoderOptions {
  Precision precision = Precision::fp32;
  /// CPU threads for the forward pass; 0 means all hardware threads.
  int threads = 0;
  /// Images per forward pass; encode() splits larger inputs into batches of this size.
  int batch_size = 16;
  /// Side in pixels of the square network input; 0 keeps the encoder's default (224, or the size
  /// stored in a project checkpoint). Images of another size are resized (bilinear, area when
  /// shrinking) before normalization.
  int input_size = 0;
  Backend backend = Backend::automatic;
};

/// A frozen visual encoder: maps RGB uint8 images to float embeddings.
class Encoder {
 public:
  virtual ~Encoder() = default;
  /// The spec's family name, e.g. "resnet50:random", "r3m", "vip".
  virtual std::string name() const = 0;
  /// Length of one embedding (2048 for ResNet-50, 512 for ResNet-18/34, 1024 for VIP).
  virtual std::int64_t embeddingSize() const = 0;
  /// Side in pixels of the square image the network sees (images are resized to it).
  virtual int inputSize() const = 0;
  /// The options it runs with (threads resolved to the actual count).
  virtual const EncoderOptions& options() const = 0;
  /// A hex digest that changes whenever the weights, the preprocessing, the precision or the input
  /// size change; the feature cache keys on it.
  virtual std::string fingerprint() const = 0;
  /// Embeds every image of `images` (any size; at least 1x1): returns images.count x
  /// embeddingSize() features. Deterministic for the same inputs and options.
  virtual Features encode(const ImagesView& images) = 0;
  /// The backend actually used ("onednn/cpu", "libtorch/cpu", "libtorch/cuda").
  virtual std::string backendName() const = 0;
};

/// Builds an encoder from a spec string:
///   resnet18:random | resnet34:random | resnet50:random[:SEED]   randomly initialized backbone
///   imagenet=PATH    torchvision ImageNet state_dict (fc dropped; any ResNet depth)
///   r3m=PATH         R3M checkpoint ('r3m' -> DataParallel state_dict, module.convnet.*)
///   vip=PATH         VIP checkpoint ('vip' -> module.convnet.* with the Linear(2048, 1024))
///   mocov2=PATH      MoCo v2 checkpoint ('state_dict' -> module.encoder_q.*, fc head dropped)
///   vicreg=PATH      VICReg backbone state_dict
///   motion=PATH      the project's own checkpoint (see saveEncoderCheckpoint)
///   torchscript=PATH a TorchScript module of any architecture (see makeTorchScriptEncoder)
/// Any spec may end in "@N" to set the input size to N pixels (overridden by options.input_size).
/// Throws std::runtime_error naming the spec, file and problem on bad specs or files.
std::unique_ptr<Encoder> makeEncoder(const std::string& spec, const EncoderOptions& options = {});

/// The spec forms makeEncoder accepts, one per line, for --help texts.
std::string encoderSpecHelp();

/// Writes the project's encoder checkpoint (readable by `motion=PATH` and by Python's torch.load):
/// a torch.save zip holding {'format': 'motionbench-encoder', 'version': 1, 'arch': 'resnetNN',
/// 'input_size': N, 'backbone': {torchvision-named tensors}} taken from `encoder`, which must be a
/// ResNet encoder made by makeEncoder. Throws on I/O errors.
void saveEncoderCheckpoint(const Encoder& encoder, const std::string& path);

}  // namespace mb
