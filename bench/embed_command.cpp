// `bench embed`: features of a folder of images or of a demonstration file's camera images, as .npy.

#include "bench/command.h"
#include "bench/encoder_cli.h"
#include "encoder/feature_cache.h"
#include "encoder/image_io.h"
#include "encoder/npy.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

namespace mb::bench {
namespace {

struct EmbedArgs {
  EncoderCli encoder;
  std::string images, out, camera, cache;
};

// Folders are read in blocks of this many files, so memory stays bounded.
constexpr std::size_t kFilesPerBlock = 256;

void run(const EmbedArgs& args) {
  namespace fs = std::filesystem;
  {  // the output replaces its file only at the end, but never the input it is read from
    std::error_code same;
    if (fs::equivalent(args.out, args.images, same) ||
        fs::path(args.out).lexically_normal() == fs::path(args.images).lexically_normal())
      throw std::runtime_error("--out " + args.out + " is the --images input; write the features elsewhere");
  }
  const auto start = std::chrono::steady_clock::now();
  auto enc = args.encoder.make();
  std::optional<FeatureCache> cache;
  if (!args.cache.empty()) cache.emplace(args.cache);
  auto embed = [&](const Images& im) { return cache ? cache->getOrCompute(*enc, im.view()) : enc->encode(im.view()); };

  NpyWriter out(args.out, enc->embeddingSize());
  std::string source;
  std::error_code ec;
  if (fs::is_directory(args.images, ec)) {
    const auto files = listImageFiles(args.images);
    for (std::size_t b = 0; b < files.size(); b += kFilesPerBlock) {
      const std::vector<std::string> block(files.begin() + b, files.begin() + std::min(files.size(), b + kFilesPerBlock));
      out.append(embed(loadImageFiles(block, enc->inputSize())));
    }
    source = std::to_string(files.size()) + " images of " + args.images;
  } else if (fs::is_regular_file(args.images, ec)) {
    const auto cameras = demoCameras(args.images);
    std::string camera = args.camera;
    if (camera.empty()) {
      if (cameras.size() != 1) {
        std::string list;
        for (const auto& c : cameras) list += (list.empty() ? "" : ", ") + c;
        throw std::runtime_error(args.images + " has cameras " + list + ": pick one with --camera");
      }
      camera = cameras.front();
    } else if (std::find(cameras.begin(), cameras.end(), camera) == cameras.end()) {
      throw std::runtime_error(args.images + " has no camera '" + camera + "'");
    }
    const auto demos = demoNames(args.images);
    for (const auto& d : demos) out.append(embed(loadDemoImages(args.images, d, camera)));
    source = std::to_string(demos.size()) + " demonstrations (" + camera + ") of " + args.images;
  } else {
    throw std::runtime_error("--images " + args.images + ": no such folder or file");
  }
  out.close();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("embedded %lld rows x %lld (%s, %s, %s, %d px, %d threads) from %s in %.2f s -> %s\n",
              static_cast<long long>(out.rows()), static_cast<long long>(enc->embeddingSize()), args.encoder.spec.c_str(),
              to_string(enc->options().precision).c_str(), enc->backendName().c_str(), enc->inputSize(),
              enc->options().threads, source.c_str(), s, args.out.c_str());
  if (cache) std::printf("feature cache %s: %d hit(s), %d computed, %d damaged entries recomputed\n", args.cache.c_str(),
                         cache->hits(), cache->misses(), cache->damaged());
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<EmbedArgs>();
  auto* cmd = app.add_subcommand("embed", "Embed images with an encoder and write the features as a NumPy .npy file");
  args->encoder.addTo(*cmd);
  cmd->add_option("--images", args->images, "a folder of PNG/JPEG files (name order) or a demonstration .hdf5 file")->required();
  cmd->add_option("--camera", args->camera, "camera of a demonstration file (needed when it has several)");
  cmd->add_option("--cache", args->cache, "feature cache folder: reuse features of images already embedded");
  cmd->add_option("--out", args->out, "output .npy file: float32, one row per image")->required();
  cmd->footer(
      "Rows follow file-name order for a folder, and demonstration number then frame order for a\n"
      "demonstration file (data/demo_K/obs/<camera>_image). Images are resized to the input size.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
