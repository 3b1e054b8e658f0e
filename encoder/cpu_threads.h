#pragma once
// The CPU thread count of libtorch (OpenMP, oneDNN) and OpenBLAS, set in one place.

namespace mb {

/// Sets libtorch's intra-op threads (OpenMP, hence oneDNN too) and OpenBLAS's pool to `threads`
/// (at least 1). A call with the count already in effect does nothing: libtorch's
/// set_num_threads recreates its pthreadpool each time, and the new threads' spinning took a core
/// from the forward pass that followed (ResNet-18 bf16 ran at 0.4-0.6x on 2 cores).
void setCpuThreads(int threads);

}  // namespace mb
