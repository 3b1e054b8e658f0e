#pragma once
// The CPU thread count of libtorch (OpenMP, oneDNN) and OpenBLAS, set in one place.

namespace mb {

/// Sets the calling thread's OpenMP team size (libtorch's intra-op threads, hence oneDNN's too)
/// and OpenBLAS's pool to `threads` (at least 1). Only the first call goes through
/// at::set_num_threads, which recreates libtorch's pthreadpool each time: alternating counts (a
/// 1-thread policy beside a 2-thread encoder) made new threads spin beside every forward pass and
/// ran ResNet-18 bf16 at 0.4-0.6x on 2 cores. Later changes set the OpenMP count directly.
void setCpuThreads(int threads);

}  // namespace mb
