#include "encoder/cpu_threads.h"

#include <ATen/Parallel.h>

#include <dlfcn.h>

#include <algorithm>
#include <mutex>

namespace mb {

void setCpuThreads(int threads) {
  threads = std::max(1, threads);
  using Get = int (*)();
  using Set = void (*)(int);
  // Whichever OpenMP runtime libtorch loaded (Debian's libgomp, or the one an official libtorch bundles).
  static const auto omp_get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
  static const auto omp_set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
  static std::once_flag first;
  bool done = false;
  std::call_once(first, [&] {
    at::set_num_threads(threads);
    done = true;
  });
  if (!done) {
    if (omp_get && omp_set) {
      if (omp_get() != threads) omp_set(threads);
    } else if (at::get_num_threads() != threads) {
      at::set_num_threads(threads);
    }
  }
  // libtorch's count does not reach OpenBLAS (Debian's libtorch uses it for GEMM), whose idle
  // threads otherwise spin beside ours.
  static const auto blas_get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  static const auto blas_set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (blas_set && (!blas_get || blas_get() != threads)) blas_set(threads);
}

}  // namespace mb
