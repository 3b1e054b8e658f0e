#include "encoder/cpu_threads.h"

#include <ATen/Parallel.h>

#include <dlfcn.h>

#include <algorithm>

namespace mb {

void setCpuThreads(int threads) {
  threads = std::max(1, threads);
  if (at::get_num_threads() != threads) at::set_num_threads(threads);
  // libtorch's count does not reach OpenBLAS (Debian's libtorch uses it for GEMM), whose idle
  // threads otherwise spin beside ours.
  using Get = int (*)();
  using Set = void (*)(int);
  static const auto get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  static const auto set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set && (!get || get() != threads)) set(threads);
}

}  // namespace mb
