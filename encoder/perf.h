#pragma once
// Measurements for `bench perf encoder`: the machine's GEMM rate (the roofline) and the arithmetic
// of a ResNet forward pass. No libtorch in this header.

#include "encoder/encoder.h"

#include <string>

namespace mb {

/// GFLOP/s of an n x n x n matrix product through libtorch (at::mm: the BLAS for fp32, oneDNN for
/// bf16), on `threads` threads, timed over at least `min_seconds` after one warm-up product.
double measureGemmGflops(Precision precision, int threads, int n = 2048, double min_seconds = 1.0);

/// GFLOP/s of an (m x k) x (k x n) fp32 matrix product through libtorch (at::mm, the BLAS) on
/// `threads` threads, timed over at least `min_seconds` after one warm-up product: the rate a
/// layer of that shape can reach.
double measureGemmGflops(int m, int k, int n, int threads, double min_seconds = 1.0);

/// The CPU's peak arithmetic rate in GFLOP/s on `threads` threads, measured rather than looked up:
/// each thread runs independent chains of fused multiply-adds on the widest vectors the CPU has
/// (AVX512 or AVX2+FMA; for bf16, AVX512-BF16 dot products where present, else the fp32 rate) for
/// at least `min_seconds`. No GEMM can beat it (AMX units aside, which it does not use).
double measurePeakGflops(Precision precision, int threads, double min_seconds = 0.5);
/// Which instructions measurePeakGflops uses for `precision` on this CPU, e.g. "AVX512 FMA".
std::string peakIsa(Precision precision);

/// GFLOP (2 x multiply-adds of every convolution) of one forward pass of the torchvision ResNet of
/// `depth` (18, 34, 50, 101, 152) on a size x size image; throws std::invalid_argument on other depths.
double resnetGflopPerImage(int depth, int size);

/// The file (symbolic links resolved) of the BLAS library that provides sgemm_ in this process,
/// e.g. .../openblas-pthread/libblas.so.3 (OpenBLAS) or .../blas/libblas.so.3 (the slow reference
/// BLAS), or "unknown".
std::string blasLibrary();

}  // namespace mb
