#include "encoder/perf.h"

#include "encoder/cpu_threads.h"
#include "encoder/resnet.h"

#include <dlfcn.h>

#include <chrono>
#include <climits>
#include <cstdlib>

namespace mb {

double measureGemmGflops(Precision precision, int threads, int n, double min_seconds) {
  setCpuThreads(threads);
  torch::NoGradGuard no_grad;
  const auto dtype = precision == Precision::bf16 ? torch::kBFloat16 : torch::kFloat32;
  const torch::Tensor a = torch::randn({n, n}).to(dtype), b = torch::randn({n, n}).to(dtype);
  torch::Tensor c = torch::mm(a, b);
  int reps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    c = torch::mm(a, b);
    ++reps;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < min_seconds);
  return 2.0 * n * n * double(n) * reps / elapsed / 1e9;
}

double measureGemmGflops(int m, int k, int n, int threads, double min_seconds) {
  setCpuThreads(threads);
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({m, k}), b = torch::randn({k, n});
  torch::Tensor c = torch::mm(a, b);
  int reps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    c = torch::mm(a, b);
    ++reps;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < min_seconds);
  return 2.0 * m * k * double(n) * reps / elapsed / 1e9;
}

double resnetGflopPerImage(int depth, int size) {
  const ResNetArch arch = resnetArch(depth);
  auto out = [](int in, int k, int s, int p) { return (in + 2 * p - k) / s + 1; };
  double macs = 0;
  int h = out(size, 7, 2, 3);
  macs += double(h) * h * 64 * 3 * 49;
  h = out(h, 3, 2, 1);
  int in = 64;
  for (std::size_t l = 0; l < arch.blocks.size(); ++l) {
    const int planes = 64 << l;
    for (int b = 0; b < arch.blocks[l]; ++b) {
      const int stride = (b == 0 && l > 0) ? 2 : 1;
      const int oh = out(h, 3, stride, 1);
      const int outc = arch.bottleneck ? planes * 4 : planes;
      if (arch.bottleneck) {
        macs += double(h) * h * in * planes;            // 1x1
        macs += double(oh) * oh * planes * planes * 9;  // 3x3
        macs += double(oh) * oh * planes * outc;        // 1x1
      } else {
        macs += double(oh) * oh * in * planes * 9;
        macs += double(oh) * oh * planes * planes * 9;
      }
      if (stride != 1 || in != outc) macs += double(oh) * oh * in * outc;
      in = outc;
      h = oh;
    }
  }
  return 2.0 * macs / 1e9;
}

std::string blasLibrary() {
  void* sym = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info;
  if (!sym || !dladdr(sym, &info) || !info.dli_fname) return "unknown";
  char resolved[PATH_MAX];
  return realpath(info.dli_fname, resolved) ? resolved : info.dli_fname;
}

}  // namespace mb
