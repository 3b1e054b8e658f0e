// `bench perf encoder`: encoder throughput beside PyTorch eager on the same inputs and beside the
// machine's GEMM rate (the roofline).

#include "bench/command.h"
#include "bench/support/options.h"
#include "encoder/encoder.h"
#include "encoder/onednn_resnet.h"
#include "encoder/perf.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace mb::bench {
namespace {

struct PerfEncoderArgs {
  std::vector<int> depths{18, 50};
  std::vector<int> sizes{224, 128};
  std::vector<std::string> precisions{"fp32", "bf16"};
  std::vector<int> batches{1, 16, 64};
  int threads = 0;
  double min_time = 2.0;
  std::string python = "/usr/bin/python3";
  std::string backend = "auto";
  bool roofline = true;
};

// PyTorch eager on the same inputs, preprocessing from uint8 included as in ours.
const char* kPyTorchScript = R"PY(
import json, sys, time
import numpy as np
import torch, torchvision
cfg = json.loads(sys.argv[1])
torch.set_num_threads(cfg["threads"])
mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
std = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)
models = {}
def model(d, variant):
    if (d, variant) not in models:
        m = getattr(torchvision.models, "resnet%d" % d)()
        m.fc = torch.nn.Identity()
        m.eval()
        if variant != "fp32":
            m = m.to(memory_format=torch.channels_last)
        if variant == "bf16-model":
            m = m.to(torch.bfloat16)
        models[(d, variant)] = m
    return models[(d, variant)]
def timed(forward):
    forward()
    total, best = 0.0, 1e30
    while total < cfg["min_time"]:
        t0 = time.perf_counter()
        forward()
        t = time.perf_counter() - t0
        best, total = min(best, t), total + t
    return best
for run in cfg["runs"]:
    d, size, prec, batch = run["depth"], run["size"], run["precision"], run["batch"]
    raw = np.fromfile(run["images"], dtype=np.uint8).reshape(-1, size, size, 3)[:batch]
    u8 = torch.from_numpy(raw.copy())
    best = None
    # fp32: plain NCHW eager. bf16: channels-last under CPU autocast, and a bf16 channels-last
    # model; the faster is reported.
    for variant in (["fp32"] if prec == "fp32" else ["bf16-autocast", "bf16-model"]):
        m = model(d, variant)
        def forward():
            x = (u8.permute(0, 3, 1, 2).float() / 255.0 - mean) / std
            if variant == "fp32":
                return m(x)
            x = x.contiguous(memory_format=torch.channels_last)
            if variant == "bf16-model":
                return m(x.to(torch.bfloat16)).float()
            with torch.autocast("cpu", dtype=torch.bfloat16):
                return m(x).float()
        with torch.no_grad():
            rate = batch / timed(forward)
        if best is None or rate > best[0]:
            best = (rate, variant)
    run["img_s"], run["variant"] = best
    print("RESULT " + json.dumps(run), flush=True)
)PY";

struct Row {
  int depth, size, batch;
  std::string precision;
  double ours = 0, pytorch = NAN;
};

std::string images_file(const std::filesystem::path& dir, int size, int count) {
  const std::string path = (dir / ("images_" + std::to_string(size) + ".u8")).string();
  std::mt19937 rng(size);
  std::vector<std::uint8_t> px(static_cast<std::size_t>(count) * size * size * 3);
  for (auto& p : px) p = static_cast<std::uint8_t>(rng() >> 24);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
  return path;
}

Images read_images(const std::string& path, int size, int count) {
  Images im;
  im.count = count;
  im.height = im.width = size;
  im.pixels.resize(static_cast<std::size_t>(count) * size * size * 3);
  std::ifstream(path, std::ios::binary).read(reinterpret_cast<char*>(im.pixels.data()), static_cast<std::streamsize>(im.pixels.size()));
  return im;
}

// Images/s of the fastest batch among those run in `min_time` seconds after a warm-up batch (the
// best batch rather than the mean, so that other load on a shared machine distorts less; the
// PyTorch baseline is measured the same way).
double time_encoder(Encoder& enc, const Images& im, double min_time) {
  enc.encode(im.view());  // warm-up: builds the plan for this batch size
  double total = 0, best = 1e30;
  do {
    const auto t0 = std::chrono::steady_clock::now();
    enc.encode(im.view());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, t);
    total += t;
  } while (total < min_time);
  return static_cast<double>(im.count) / best;
}

void run(const PerfEncoderArgs& args) {
  namespace fs = std::filesystem;
  const int threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int max_batch = 1;
  for (int b : args.batches) max_batch = std::max(max_batch, b);
  char tmpl[] = "/tmp/mb_perf_encoder_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary folder");
  const fs::path dir = tmpl;
  std::map<int, std::string> inputs;
  for (int s : args.sizes) inputs[s] = images_file(dir, s, max_batch);

  std::printf("# bench perf encoder\n\nthreads %d, oneDNN ISA %s, BLAS %s\n", threads, onednnIsa().c_str(), blasLibrary().c_str());
  // The roofline: the faster of libtorch's at::mm (the BLAS for fp32) and a oneDNN matmul.
  std::map<std::string, double> gemm;
  for (const auto& p : args.precisions) {
    if (!args.roofline) break;
    double torch_mm = 0, dnnl_mm = 0;
    for (int k = 0; k < 3; ++k) {  // best of three, as the timings below
      torch_mm = std::max(torch_mm, measureGemmGflops(parsePrecision(p), threads, 2048, 0.5));
      dnnl_mm = std::max(dnnl_mm, onednnGemmGflops(parsePrecision(p), threads, 2048, 0.5));
    }
    gemm[p] = std::max(torch_mm, dnnl_mm);
    std::printf("GEMM 2048^3 %s: libtorch at::mm %.0f GFLOP/s, oneDNN matmul %.0f GFLOP/s\n", p.c_str(), torch_mm, dnnl_mm);
  }
  std::fflush(stdout);

  std::vector<Row> rows;
  std::map<std::string, Features> outputs;  // (depth, size, precision) -> features of the first batch
  nlohmann::json py_runs = nlohmann::json::array();
  for (int d : args.depths)
    for (int s : args.sizes)
      for (const auto& p : args.precisions) {
        EncoderOptions o;
        o.precision = parsePrecision(p);
        o.threads = threads;
        o.backend = parseBackend(args.backend);
        for (int b : args.batches) {
          o.batch_size = b;
          auto enc = makeEncoder("resnet" + std::to_string(d) + ":random@" + std::to_string(s), o);
          const Images im = read_images(inputs[s], s, b);
          Row r{d, s, b, p};
          r.ours = time_encoder(*enc, im, args.min_time);
          const std::string key = std::to_string(d) + "/" + std::to_string(s) + "/" + p;
          if (!outputs.count(key)) outputs[key] = enc->encode(read_images(inputs[s], s, std::min(max_batch, 4)).view());
          std::fprintf(stderr, "ours   resnet%d %d px %s batch %d: %.1f img/s (%s)\n", d, s, p.c_str(), b, r.ours,
                       enc->backendName().c_str());
          rows.push_back(r);
          py_runs.push_back({{"depth", d}, {"size", s}, {"precision", p}, {"batch", b}, {"images", inputs[s]}});
        }
      }

  std::map<std::string, double> py;
  if (!args.python.empty() && args.python != "none") {
    const std::string script = (dir / "pytorch_eager.py").string();
    std::ofstream(script) << kPyTorchScript;
    const nlohmann::json cfg = {{"threads", threads}, {"min_time", args.min_time}, {"runs", py_runs}};
    const std::string cfg_path = (dir / "config.json").string();
    std::ofstream(cfg_path) << cfg.dump();
    const std::string cmd = "OMP_NUM_THREADS=" + std::to_string(threads) + " " + args.python + " " + script + " \"$(cat " + cfg_path + ")\" 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    char line[8192];
    std::string other;
    while (pipe && std::fgets(line, sizeof line, pipe)) {
      const std::string l = line;
      if (l.rfind("RESULT ", 0) == 0) {
        const auto j = nlohmann::json::parse(l.substr(7));
        const std::string key = std::to_string(j["depth"].get<int>()) + "/" + std::to_string(j["size"].get<int>()) + "/" +
                                j["precision"].get<std::string>() + "/" + std::to_string(j["batch"].get<int>());
        py[key] = j["img_s"].get<double>();
        std::fprintf(stderr, "torch  %s: %.1f img/s (%s)\n", key.c_str(), py[key], j["variant"].get<std::string>().c_str());
      } else {
        other += l;
      }
    }
    const int status = pipe ? pclose(pipe) : -1;
    if (status != 0) std::fprintf(stderr, "PyTorch eager baseline failed (%s):\n%s\n", args.python.c_str(), other.c_str());
  }
  std::error_code ec;
  fs::remove_all(dir, ec);

  std::printf("\n| model | px | precision | batch | ours img/s | PyTorch eager img/s | speed-up | roofline img/s | of roofline |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (auto& r : rows) {
    const std::string key = std::to_string(r.depth) + "/" + std::to_string(r.size) + "/" + r.precision + "/" + std::to_string(r.batch);
    if (py.count(key)) r.pytorch = py[key];
    const double roof = gemm.count(r.precision) ? gemm[r.precision] / resnetGflopPerImage(r.depth, r.size) : NAN;
    char pyt[32] = "n/a", speed[32] = "n/a";
    if (!std::isnan(r.pytorch)) {
      std::snprintf(pyt, sizeof pyt, "%.1f", r.pytorch);
      std::snprintf(speed, sizeof speed, "%.2fx", r.ours / r.pytorch);
    }
    std::printf("| resnet%d | %d | %s | %d | %.1f | %s | %s | %.1f | %.0f%% |\n", r.depth, r.size, r.precision.c_str(), r.batch,
                r.ours, pyt, speed, roof, 100.0 * r.ours / roof);
  }
  std::printf("\nGFLOP per image: ");
  for (int d : args.depths)
    for (int s : args.sizes) std::printf("resnet%d@%d %.2f  ", d, s, resnetGflopPerImage(d, s));
  std::printf("\n");
  for (int d : args.depths)
    for (int s : args.sizes) {
      const std::string a = std::to_string(d) + "/" + std::to_string(s) + "/fp32", b = std::to_string(d) + "/" + std::to_string(s) + "/bf16";
      if (outputs.count(a) && outputs.count(b)) {
        std::printf("bf16 vs fp32 embeddings, resnet%d@%d (random weights): min cosine %.5f\n", d, s, minRowCosine(outputs[a], outputs[b]));
      }
    }
}

CommandRegistration reg([](CLI::App& app) {
  auto args = std::make_shared<PerfEncoderArgs>();
  CLI::App* perf = subcommandGroup(app, "perf", "Measure speeds (run `bench perf --help` for the parts)");
  auto* cmd = perf->add_subcommand("encoder", "Encoder images/s beside PyTorch eager and the GEMM roofline");
  cmd->add_option("--depths", args->depths, "ResNet depths")->delimiter(',')->capture_default_str();
  cmd->add_option("--sizes", args->sizes, "input sizes in pixels")->delimiter(',')->capture_default_str();
  cmd->add_option("--precisions", args->precisions, "fp32 and/or bf16")->delimiter(',')->capture_default_str();
  cmd->add_option("--batches", args->batches, "batch sizes")->delimiter(',')->capture_default_str();
  cmd->add_option("--threads", args->threads, "CPU threads (0: all)")->capture_default_str();
  cmd->add_option("--min-time", args->min_time, "seconds of batches per measurement, after a warm-up batch; the fastest batch counts")->capture_default_str();
  cmd->add_option("--python", args->python, "Python with torch and torchvision for the eager baseline ('none' to skip)")
      ->capture_default_str();
  cmd->add_flag("!--no-roofline", args->roofline, "skip the GEMM measurement");
  cmd->add_option("--backend", args->backend, "our backend: auto, onednn or libtorch")->capture_default_str();
  cmd->footer(
      "Random-weight ResNets on random images; ours includes uint8 -> normalized conversion, as does the\n"
      "PyTorch baseline (fp32: plain eager; bf16: the faster of channels-last + CPU autocast and a\n"
      "channels-last bf16 model). Roofline = GEMM rate / GFLOP per image. Prints a Markdown table.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
