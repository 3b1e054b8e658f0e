#include "encoder/perf.h"

#include "encoder/cpu_threads.h"
#include "encoder/resnet.h"

#include <dlfcn.h>
#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <thread>
#include <vector>

namespace mb {

namespace {

// GFLOP/s of an (m x k) x (k x n) product of `dtype` matrices through at::mm.
double timeMm(int m, int k, int n, torch::ScalarType dtype, int threads, double min_seconds) {
  setCpuThreads(threads);
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({m, k}).to(dtype), b = torch::randn({k, n}).to(dtype);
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

}  // namespace

double measureGemmGflops(Precision precision, int threads, int n, double min_seconds) {
  return timeMm(n, n, n, precision == Precision::bf16 ? torch::kBFloat16 : torch::kFloat32, threads, min_seconds);
}

double measureGemmGflops(int m, int k, int n, int threads, double min_seconds) {
  return timeMm(m, k, n, torch::kFloat32, threads, min_seconds);
}

namespace {

// Each kernel runs `iters` rounds of 12 independent multiply-add chains (enough to cover the FMA
// latency on two pipes) and returns the FLOP done; the result is stored so the loop is kept.
constexpr int kChains = 12;
volatile float g_sink;

__attribute__((target("avx2,fma"))) double fmaAvx2(int64_t iters) {
  __m256 acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm256_set1_ps(0.001f * static_cast<float>(k));
  const __m256 m = _mm256_set1_ps(0.999f), c = _mm256_set1_ps(0.001f);
  for (int64_t i = 0; i < iters; ++i)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm256_fmadd_ps(acc[k], m, c);
  __m256 sum = acc[0];
  for (int k = 1; k < kChains; ++k) sum = _mm256_add_ps(sum, acc[k]);
  g_sink = _mm256_cvtss_f32(sum);
  return 2.0 * 8 * kChains * static_cast<double>(iters);
}

__attribute__((target("avx512f"))) double fmaAvx512(int64_t iters) {
  __m512 acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm512_set1_ps(0.001f * static_cast<float>(k));
  const __m512 m = _mm512_set1_ps(0.999f), c = _mm512_set1_ps(0.001f);
  for (int64_t i = 0; i < iters; ++i)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm512_fmadd_ps(acc[k], m, c);
  __m512 sum = acc[0];
  for (int k = 1; k < kChains; ++k) sum = _mm512_add_ps(sum, acc[k]);
  g_sink = _mm512_cvtss_f32(sum);
  return 2.0 * 16 * kChains * static_cast<double>(iters);
}

// vdpbf16ps: 32 bf16 products summed in pairs into 16 fp32 lanes, 64 FLOP per instruction.
__attribute__((target("avx512f,avx512bf16"))) double dotAvx512Bf16(int64_t iters) {
  __m512 acc[kChains];
  for (int k = 0; k < kChains; ++k) acc[k] = _mm512_set1_ps(0.001f * static_cast<float>(k));
  const __m512bh a = _mm512_cvtne2ps_pbh(_mm512_set1_ps(0.5f), _mm512_set1_ps(0.25f));
  const __m512bh b = _mm512_cvtne2ps_pbh(_mm512_set1_ps(0.001f), _mm512_set1_ps(0.002f));
  for (int64_t i = 0; i < iters; ++i)
    for (int k = 0; k < kChains; ++k) acc[k] = _mm512_dpbf16_ps(acc[k], a, b);
  __m512 sum = acc[0];
  for (int k = 1; k < kChains; ++k) sum = _mm512_add_ps(sum, acc[k]);
  g_sink = _mm512_cvtss_f32(sum);
  return 2.0 * 32 * kChains * static_cast<double>(iters);
}

using Kernel = double (*)(int64_t);

Kernel peakKernel(Precision precision, std::string* isa) {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f");
  if (precision == Precision::bf16 && avx512 && __builtin_cpu_supports("avx512bf16")) {
    if (isa) *isa = "AVX512-BF16 dot products";
    return dotAvx512Bf16;
  }
  if (avx512) {
    if (isa) *isa = "AVX512 FMA";
    return fmaAvx512;
  }
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    if (isa) *isa = "AVX2 FMA";
    return fmaAvx2;
  }
  if (isa) *isa = "none (no AVX2+FMA)";
  return nullptr;
}

}  // namespace

std::string peakIsa(Precision precision) {
  std::string isa;
  peakKernel(precision, &isa);
  return isa;
}

double measurePeakGflops(Precision precision, int threads, double min_seconds) {
  const Kernel kernel = peakKernel(precision, nullptr);
  if (!kernel) return 0;
  threads = std::max(1, threads);
  std::vector<double> flop(static_cast<size_t>(threads), 0);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      kernel(1 << 16);  // warm-up: the vector units' clock
      double done = 0;
      do {
        done += kernel(1 << 20);
      } while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < min_seconds);
      flop[static_cast<size_t>(t)] = done;
    });
  for (auto& t : pool) t.join();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double total = 0;
  for (double f : flop) total += f;
  return total / elapsed / 1e9;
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
