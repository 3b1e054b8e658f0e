// `bench perf encoder`: encoder throughput beside PyTorch eager on the same inputs and beside the
// CPU's measured multiply-add peak (the roofline).

#include "bench/command.h"
#include "bench/cli/options.h"
#include "encoder/encoder.h"
#include "encoder/image_io.h"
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
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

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
  std::string torchscript;  // FILE[@N]: measure this module instead of the ResNets
  std::string eager;        // Python expression building the eager module the file was exported from
};

// PyTorch eager on the same inputs, preprocessing from uint8 included as in ours.
const char* kPyTorchScript = R"PY(
import json, sys, time
import numpy as np
import torch, torchvision
torch.set_num_threads(int(sys.argv[1]))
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
warm = set()
def timed(forward, min_time, key):
    if key not in warm:  # the first call of a configuration runs one warm-up batch
        forward()
        warm.add(key)
    total, best = 0.0, 1e30
    while total < min_time:
        t0 = time.perf_counter()
        forward()
        t = time.perf_counter() - t0
        best, total = min(best, t), total + t
    return best
print("READY", flush=True)
for line in sys.stdin:  # one run per line, answered by one RESULT line
    run = json.loads(line)
    d, size, prec, batch = run["depth"], run["size"], run["precision"], run["batch"]
    u8 = torch.from_numpy(np.fromfile(run["images"], dtype=np.uint8).reshape(-1, size, size, 3)[:batch].copy())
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
            rate = batch / timed(forward, run["min_time"], (d, size, batch, variant))
        if best is None or rate > best[0]:
            best = (rate, variant)
    run["img_s"], run["variant"] = best
    print("RESULT " + json.dumps(run), flush=True)
)PY";

// PyTorch on a TorchScript file: the same file through torch.jit.load, and the eager module the
// user names (a Python expression; the file's weights are loaded into it when the names match).
const char* kTorchScriptScript = R"PY(
import json, sys, time
import numpy as np
import torch, torchvision
torch.set_num_threads(int(sys.argv[1]))
modules = {}
def module(run):
    key = (run["mode"], run["torchscript"])
    if key not in modules:
        jit = torch.jit.load(run["torchscript"]).eval()
        if run["mode"] == "jit":
            modules[key] = jit
        else:
            m = eval(run["eager"]).eval()
            try:
                m.load_state_dict(jit.state_dict())
            except RuntimeError as e:  # other names: random weights run at the same speed
                print("eager module keeps its own weights (%s)" % str(e).splitlines()[0], file=sys.stderr)
            modules[key] = m
    return modules[key]
warm = set()
print("READY", flush=True)
for line in sys.stdin:
    run = json.loads(line)
    size, batch = run["size"], run["batch"]
    u8 = torch.from_numpy(np.fromfile(run["images"], dtype=np.uint8).reshape(-1, size, size, 3)[:batch].copy())
    m = module(run)
    def forward():
        return m(u8.permute(0, 3, 1, 2).float() / 255.0)
    with torch.no_grad():
        if (run["mode"], batch) not in warm:
            forward(); forward()  # TorchScript's profiling executor optimizes on the second call
            warm.add((run["mode"], batch))
        total, best = 0.0, 1e30
        while total < run["min_time"]:
            t0 = time.perf_counter()
            forward()
            t = time.perf_counter() - t0
            best, total = min(best, t), total + t
    run["img_s"], run["variant"] = batch / best, run["mode"]
    print("RESULT " + json.dumps(run), flush=True)
)PY";

// The PyTorch baseline as a long-lived child process: one JSON run per line in, one RESULT line
// out, so that its measurements can alternate with ours and both see the same machine load.
class PythonWorker {
 public:
  PythonWorker(const std::string& python, const std::string& script, int threads) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      dup2(in[0], 0);
      dup2(out[1], 1);
      dup2(out[1], 2);
      close(in[1]);
      close(out[0]);
      const std::string t = std::to_string(threads);
      setenv("OMP_NUM_THREADS", t.c_str(), 1);
      execl(python.c_str(), python.c_str(), script.c_str(), t.c_str(), static_cast<char*>(nullptr));
      std::printf("cannot run %s\n", python.c_str());
      _exit(127);
    }
    close(in[0]);
    close(out[1]);
    to_ = fdopen(in[1], "w");
    from_ = fdopen(out[0], "r");
    ready_ = readLine("READY");
  }
  ~PythonWorker() {
    if (to_) fclose(to_);
    if (from_) fclose(from_);
    if (pid_ > 0) waitpid(pid_, nullptr, 0);
  }
  bool ready() const { return ready_; }
  const std::string& log() const { return log_; }
  /// img/s of `run`, or NaN when the worker failed.
  double measure(const nlohmann::json& run, std::string* variant) {
    if (!ready_) return NAN;
    std::fprintf(to_, "%s\n", run.dump().c_str());
    std::fflush(to_);
    if (!readLine("RESULT ")) {
      ready_ = false;
      return NAN;
    }
    const auto j = nlohmann::json::parse(last_.substr(7));
    *variant = j["variant"].get<std::string>();
    return j["img_s"].get<double>();
  }

 private:
  bool readLine(const std::string& prefix) {
    char line[8192];
    while (std::fgets(line, sizeof line, from_)) {
      last_ = line;
      if (last_.rfind(prefix, 0) == 0) return true;
      log_ += last_;
    }
    return false;
  }
  pid_t pid_ = -1;
  FILE *to_ = nullptr, *from_ = nullptr;
  bool ready_ = false;
  std::string last_, log_;
};

struct Row {
  int depth, size, batch;
  std::string precision;
  double ours = 0, pytorch = NAN;
};

// Writes `count` random size x size images, raw (encoder/image_io.h's readRawImages reads them; so
// does the PyTorch baseline), into `dir` and returns the file's path.
std::string images_file(const std::filesystem::path& dir, int size, int count) {
  const std::string path = (dir / ("images_" + std::to_string(size) + ".u8")).string();
  std::mt19937 rng(size);
  std::vector<std::uint8_t> px(static_cast<std::size_t>(count) * size * size * 3);
  for (auto& p : px) p = static_cast<std::uint8_t>(rng() >> 24);
  std::ofstream out(path, std::ios::binary);
  if (!out.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size())) || !out.flush())
    throw std::runtime_error("cannot write the input images " + path);
  return path;
}

// Images/s of the fastest batch among those run in `min_time` seconds after a warm-up batch (the
// best batch rather than the mean, so that other load on a shared machine distorts less; the
// PyTorch baseline is measured the same way).
double time_encoder(Encoder& enc, const Images& im, double min_time, bool warm_up) {
  if (warm_up) enc.encode(im.view());  // builds the plan for this batch size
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

// `--torchscript FILE[@N]`: our libtorch run of the module beside Python's run of the same file
// (torch.jit.load) and, with --eager, beside the eager module it was exported from.
void runTorchScript(const PerfEncoderArgs& args, int threads) {
  namespace fs = std::filesystem;
  EncoderOptions o;
  o.threads = threads;
  std::unique_ptr<Encoder> probe = makeEncoder("torchscript=" + args.torchscript, o);
  const int s = probe->inputSize();
  std::smatch m;  // FILE@N as makeEncoder reads it
  const std::string path = std::regex_match(args.torchscript, m, std::regex(R"((.*)@(\d{1,4}))")) ? m[1].str() : args.torchscript;
  int max_batch = 1;
  for (int b : args.batches) max_batch = std::max(max_batch, b);
  char tmpl[] = "/tmp/mb_perf_encoder_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary folder");
  const fs::path dir = tmpl;
  const std::string images = images_file(dir, s, max_batch);
  std::unique_ptr<PythonWorker> python;
  if (!args.python.empty() && args.python != "none") {
    const std::string script = (dir / "pytorch_torchscript.py").string();
    std::ofstream(script) << kTorchScriptScript;
    python = std::make_unique<PythonWorker>(args.python, script, threads);
    if (!python->ready()) std::fprintf(stderr, "PyTorch baseline unavailable (%s):\n%s\n", args.python.c_str(), python->log().c_str());
  }
  std::vector<std::string> modes{"jit"};
  if (!args.eager.empty()) modes.push_back("eager");
  std::printf("# bench perf encoder --torchscript\n\n%s, %d px, D = %lld, threads %d, %s\n\n", path.c_str(), s,
              static_cast<long long>(probe->embeddingSize()), threads, probe->backendName().c_str());
  std::printf("| batch | ours img/s | PyTorch TorchScript img/s | ours / PyTorch TorchScript |%s\n",
              args.eager.empty() ? "" : " PyTorch eager img/s | ours / eager |");
  std::printf("|---|---|---|---|%s\n", args.eager.empty() ? "" : "---|---|");
  for (int b : args.batches) {
    o.batch_size = b;
    auto enc = makeEncoder("torchscript=" + args.torchscript, o);
    const Images im = readRawImages(images, b, s);
    double ours = 0;
    std::map<std::string, double> theirs;
    for (int round = 0; round < 2; ++round) {  // alternating, the fastest batch of each side counts
      ours = std::max(ours, time_encoder(*enc, im, args.min_time / 2, round == 0));
      for (const std::string& mode : modes) {
        if (!python || !python->ready()) break;
        const nlohmann::json run = {{"mode", mode}, {"torchscript", path}, {"eager", args.eager}, {"size", s},
                                    {"batch", b}, {"images", images}, {"min_time", args.min_time / 2}};
        std::string variant;
        const double t = python->measure(run, &variant);
        theirs[mode] = theirs.count(mode) && !std::isnan(theirs[mode]) ? std::max(theirs[mode], t) : t;
      }
    }
    auto cell = [&](const std::string& mode) {
      char buf[64] = "n/a | n/a";
      if (theirs.count(mode) && !std::isnan(theirs[mode]))
        std::snprintf(buf, sizeof buf, "%.1f | %.2fx", theirs[mode], ours / theirs[mode]);
      return std::string(buf);
    };
    std::printf("| %d | %.1f | %s |%s\n", b, ours, cell("jit").c_str(), args.eager.empty() ? "" : (" " + cell("eager") + " |").c_str());
    std::fflush(stdout);
  }
  if (python && !python->ready() && !python->log().empty()) std::fprintf(stderr, "PyTorch baseline failed:\n%s\n", python->log().c_str());
  python.reset();
  std::error_code ec;
  fs::remove_all(dir, ec);
}

void run(const PerfEncoderArgs& args) {
  namespace fs = std::filesystem;
  const int threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!args.torchscript.empty()) return runTorchScript(args, threads);
  if (!args.eager.empty()) throw std::invalid_argument("--eager needs --torchscript");
  int max_batch = 1;
  for (int b : args.batches) max_batch = std::max(max_batch, b);
  char tmpl[] = "/tmp/mb_perf_encoder_XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary folder");
  const fs::path dir = tmpl;
  std::map<int, std::string> inputs;
  for (int s : args.sizes) inputs[s] = images_file(dir, s, max_batch);

  std::printf("# bench perf encoder\n\nthreads %d, oneDNN ISA %s, BLAS %s\n", threads, onednnIsa().c_str(), blasLibrary().c_str());
  // The roofline: the CPU's measured multiply-add peak at this thread count and precision (no GEMM
  // or convolution can beat it); the GEMM rates beside it say how close a library product gets.
  std::map<std::string, double> gemm;
  for (const auto& p : args.precisions) {
    if (!args.roofline) break;
    double peak = 0, torch_mm = 0, dnnl_mm = 0;
    for (int k = 0; k < 3; ++k) {  // best of three, as the timings below
      peak = std::max(peak, measurePeakGflops(parsePrecision(p), threads, 0.5));
      torch_mm = std::max(torch_mm, measureGemmGflops(parsePrecision(p), threads, 2048, 0.5));
      dnnl_mm = std::max(dnnl_mm, onednnGemmGflops(parsePrecision(p), threads, 2048, 0.5));
    }
    gemm[p] = peak;
    std::printf("%s: peak %.0f GFLOP/s (%s, measured); GEMM 2048^3: libtorch at::mm %.0f GFLOP/s, oneDNN matmul %.0f "
                "GFLOP/s\n",
                p.c_str(), peak, peakIsa(parsePrecision(p)).c_str(), torch_mm, dnnl_mm);
  }
  std::fflush(stdout);

  std::unique_ptr<PythonWorker> torch_eager;
  if (!args.python.empty() && args.python != "none") {
    const std::string script = (dir / "pytorch_eager.py").string();
    std::ofstream(script) << kPyTorchScript;
    torch_eager = std::make_unique<PythonWorker>(args.python, script, threads);
    if (!torch_eager->ready()) std::fprintf(stderr, "PyTorch eager baseline unavailable (%s):\n%s\n", args.python.c_str(), torch_eager->log().c_str());
  }

  // Each measurement alternates ours and PyTorch twice (half the time each), best batch counts.
  std::vector<Row> rows;
  std::map<std::string, Features> outputs;  // (depth, size, precision) -> features of the first batch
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
          const Images im = readRawImages(inputs[s], b, s);
          Row r{d, s, b, p};
          const nlohmann::json run = {{"depth", d}, {"size", s}, {"precision", p}, {"batch", b}, {"images", inputs[s]},
                                      {"min_time", args.min_time / 2}};
          std::string variant = "n/a";
          for (int round = 0; round < 2; ++round) {
            r.ours = std::max(r.ours, time_encoder(*enc, im, args.min_time / 2, round == 0));
            if (torch_eager && torch_eager->ready()) {
              const double t = torch_eager->measure(run, &variant);
              r.pytorch = std::isnan(r.pytorch) ? t : std::max(r.pytorch, t);
            }
          }
          const std::string key = std::to_string(d) + "/" + std::to_string(s) + "/" + p;
          if (!outputs.count(key)) outputs[key] = enc->encode(readRawImages(inputs[s], std::min(max_batch, 4), s).view());
          std::fprintf(stderr, "resnet%d %d px %s batch %d: ours %.1f img/s (%s), PyTorch %.1f img/s (%s)\n", d, s, p.c_str(), b,
                       r.ours, enc->backendName().c_str(), r.pytorch, variant.c_str());
          rows.push_back(r);
        }
      }
  if (torch_eager && !torch_eager->ready() && !torch_eager->log().empty()) {
    std::fprintf(stderr, "PyTorch eager baseline failed:\n%s\n", torch_eager->log().c_str());
  }
  torch_eager.reset();
  std::error_code ec;
  fs::remove_all(dir, ec);

  std::printf("\n| model | px | precision | batch | ours img/s | PyTorch eager img/s | speed-up | roofline img/s | of roofline |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (auto& r : rows) {
    const double roof = gemm.count(r.precision) ? gemm[r.precision] / resnetGflopPerImage(r.depth, r.size) : NAN;
    char pyt[32] = "n/a", speed[32] = "n/a", roof_s[32] = "n/a", share[32] = "n/a";
    if (!std::isnan(roof)) {
      std::snprintf(roof_s, sizeof roof_s, "%.1f", roof);
      std::snprintf(share, sizeof share, "%.0f%%", 100.0 * r.ours / roof);
    }
    if (!std::isnan(r.pytorch)) {
      std::snprintf(pyt, sizeof pyt, "%.1f", r.pytorch);
      std::snprintf(speed, sizeof speed, "%.2fx", r.ours / r.pytorch);
    }
    std::printf("| resnet%d | %d | %s | %d | %.1f | %s | %s | %s | %s |\n", r.depth, r.size, r.precision.c_str(), r.batch,
                r.ours, pyt, speed, roof_s, share);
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
  auto* cmd = perf->add_subcommand("encoder", "Encoder images/s beside PyTorch eager and the roofline (the CPU's measured peak)");
  cmd->add_option("--depths", args->depths, "ResNet depths")->delimiter(',')->capture_default_str();
  cmd->add_option("--sizes", args->sizes, "input sizes in pixels")->delimiter(',')->capture_default_str();
  cmd->add_option("--precisions", args->precisions, "fp32 and/or bf16")->delimiter(',')->capture_default_str();
  cmd->add_option("--batches", args->batches, "batch sizes")->delimiter(',')->capture_default_str();
  cmd->add_option("--threads", args->threads, "CPU threads (0: all)")->capture_default_str();
  cmd->add_option("--min-time", args->min_time, "seconds per measurement of each side, in two rounds alternating ours and PyTorch; the fastest batch counts")->capture_default_str();
  cmd->add_option("--python", args->python, "Python with torch and torchvision for the eager baseline ('none' to skip)")
      ->capture_default_str();
  cmd->add_flag("!--no-roofline", args->roofline, "skip the peak and GEMM measurements");
  cmd->add_option("--backend", args->backend, "our backend: auto, onednn or libtorch")->capture_default_str();
  cmd->add_option("--torchscript", args->torchscript,
                  "FILE[@N]: time this TorchScript encoder (fp32) beside Python's run of the same file instead of the ResNets");
  cmd->add_option("--eager", args->eager,
                  "with --torchscript: Python expression building the eager module it was exported from, e.g. "
                  "\"torchvision.models.vit_b_16()\" (the file's weights are loaded when the names match)");
  cmd->footer(
      "Random-weight ResNets on random images; ours includes uint8 -> normalized conversion, as does the\n"
      "PyTorch baseline (fp32: plain eager; bf16: the faster of channels-last + CPU autocast and a\n"
      "channels-last bf16 model). Roofline = the CPU's measured multiply-add peak / GFLOP per image.\n"
      "Prints a Markdown table.");
  cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace mb::bench
