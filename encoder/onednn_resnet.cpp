#include "encoder/onednn_resnet.h"

#include <stdexcept>

#if MB_HAVE_ONEDNN
#include <oneapi/dnnl/dnnl.hpp>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <list>
#include <map>
#include <tuple>
#include <unordered_map>
#endif

namespace mb {

#if !MB_HAVE_ONEDNN

bool onednnAvailable() { return false; }
std::string onednnIsa() { return "none"; }
double onednnGemmGflops(Precision, int, int, double) { return 0; }
struct OneDnnResNet::Impl {};
OneDnnResNet::OneDnnResNet(FoldedResNet, Precision) {
  throw std::runtime_error("this build has no oneDNN engine (libdnnl-dev was not found at configure time)");
}
OneDnnResNet::~OneDnnResNet() = default;
void OneDnnResNet::forward(const ImagesView&, float*, int) {}

#else

namespace {

using dnnl::memory;
using tag = memory::format_tag;
using dt = memory::data_type;

// 64-byte aligned, freed on destruction.
struct Buffer {
  void* ptr = nullptr;
  std::size_t size = 0;
  Buffer() = default;
  explicit Buffer(std::size_t n) : size(n) {
    ptr = std::aligned_alloc(64, (std::max<std::size_t>(n, 64) + 63) / 64 * 64);
    if (!ptr) throw std::bad_alloc();
  }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& o) noexcept : ptr(o.ptr), size(o.size) { o.ptr = nullptr; }
  Buffer& operator=(Buffer&& o) noexcept {
    std::swap(ptr, o.ptr);
    std::swap(size, o.size);
    return *this;
  }
  ~Buffer() { std::free(ptr); }
};

inline std::uint16_t to_bf16(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  u += 0x7fffu + ((u >> 16) & 1u);  // round to nearest even (inputs are finite)
  return static_cast<std::uint16_t>(u >> 16);
}

int out_size(int in, int k, int s, int p) { return (in + 2 * p - k) / s + 1; }

}  // namespace

bool onednnAvailable() { return true; }

std::string onednnIsa() {
  switch (dnnl::get_effective_cpu_isa()) {
    case dnnl::cpu_isa::sse41: return "sse41";
    case dnnl::cpu_isa::avx: return "avx";
    case dnnl::cpu_isa::avx2: return "avx2";
    case dnnl::cpu_isa::avx2_vnni: return "avx2_vnni";
    case dnnl::cpu_isa::avx512_core: return "avx512_core";
    case dnnl::cpu_isa::avx512_core_vnni: return "avx512_core_vnni";
    case dnnl::cpu_isa::avx512_core_bf16: return "avx512_core_bf16";
    case dnnl::cpu_isa::avx512_core_amx: return "avx512_core_amx";
    default: return "other";
  }
}

double onednnGemmGflops(Precision precision, int threads, int n, double min_seconds) {
  omp_set_num_threads(std::max(1, threads));
  dnnl::engine eng(dnnl::engine::kind::cpu, 0);
  dnnl::stream strm(eng);
  const dt t = precision == Precision::bf16 ? dt::bf16 : dt::f32;
  memory::desc a({n, n}, t, tag::ab), b({n, n}, t, tag::any), c({n, n}, t, tag::ab);
  dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(a, b, c), eng);
  memory ma(a, eng), mb(pd.weights_desc(), eng), mc(c, eng);
  std::memset(ma.get_data_handle(), 0, a.get_size());
  std::memset(mb.get_data_handle(), 0, pd.weights_desc().get_size());
  dnnl::matmul mm(pd);
  const std::unordered_map<int, memory> args{{DNNL_ARG_SRC, ma}, {DNNL_ARG_WEIGHTS, mb}, {DNNL_ARG_DST, mc}};
  mm.execute(strm, args);
  strm.wait();
  int reps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  do {
    mm.execute(strm, args);
    strm.wait();
    ++reps;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (elapsed < min_seconds);
  return 2.0 * n * n * double(n) * reps / elapsed / 1e9;
}

struct OneDnnResNet::Impl {
  FoldedResNet net;
  Precision precision;
  dnnl::engine eng{dnnl::engine::kind::cpu, 0};
  dnnl::stream strm{eng};

  // Reordered weights, shared by every plan: per layer, one memory per weights layout requested.
  struct LayerWeights {
    const FoldedConv* conv;
    std::vector<std::pair<memory::desc, memory>> packed;
    memory bias;
  };
  std::vector<LayerWeights> layers;  // stem, then each block's convs and downsample in order

  struct Step {
    dnnl::primitive prim;
    std::unordered_map<int, memory> args;
  };
  struct Plan {
    int n, h, w, threads;  // oneDNN kernels fix their thread count when created
    std::vector<Buffer> slots;
    Buffer input, output, scratch;
    std::vector<Step> steps;
    memory input_mem, output_mem;
    int out_c = 0, out_h = 0, out_w = 0;
  };
  std::list<Plan> plans;  // most recently used first

  dt actDt() const { return precision == Precision::bf16 ? dt::bf16 : dt::f32; }

  Impl(FoldedResNet n, Precision p) : net(std::move(n)), precision(p) {
    layers.push_back({&net.stem, {}, {}});
    for (const auto& b : net.blocks) {
      for (const auto& c : b.convs) layers.push_back({&c, {}, {}});
      if (b.has_downsample) layers.push_back({&b.downsample, {}, {}});
    }
    for (auto& l : layers) {
      l.bias = memory({{l.conv->out_channels}, dt::f32, tag::x}, eng);
      std::memcpy(l.bias.get_data_handle(), l.conv->bias.data(), l.conv->bias.size() * sizeof(float));
    }
  }

  memory packedWeights(LayerWeights& l, const memory::desc& want) {
    for (auto& [d, m] : l.packed) {
      if (d == want) return m;
    }
    const FoldedConv& c = *l.conv;
    memory user({{c.out_channels, c.in_channels, c.kernel, c.kernel}, dt::f32, tag::oihw}, eng,
                const_cast<float*>(c.weight.data()));
    memory packed(want, eng);
    dnnl::reorder(user, packed).execute(strm, user, packed);
    strm.wait();
    l.packed.emplace_back(want, packed);
    return packed;
  }

  // Builds the steps of one (n, h, w).
  Plan& planFor(int n, int h, int w, int threads) {
    for (auto it = plans.begin(); it != plans.end(); ++it) {
      if (it->n == n && it->h == h && it->w == w && it->threads == threads) {
        plans.splice(plans.begin(), plans, it);
        return plans.front();
      }
    }
    if (plans.size() >= 4) plans.pop_back();
    plans.emplace_front();
    Plan& plan = plans.front();
    plan.n = n;
    plan.h = h;
    plan.w = w;
    plan.threads = threads;
    try {
      build(plan);
    } catch (...) {
      plans.pop_front();
      throw;
    }
    return plan;
  }

  // A primitive of a plan being built, its activations named by slot until slot memory exists.
  struct PendingStep {
    dnnl::primitive prim;
    std::vector<std::pair<int, memory>> fixed;  // weights, bias
    std::vector<std::tuple<int, int, memory::desc>> bound;  // (arg, slot, desc)
  };

  void build(Plan& plan) {
    // Values live in slots; slot memory is allocated after planning at the largest size used.
    struct Value {
      memory::desc md;
      int slot;  // -1: the input buffer
    };
    std::vector<std::size_t> slot_size;
    std::vector<bool> slot_used;
    auto acquire = [&](const memory::desc& md) {
      std::size_t s = 0;
      while (s < slot_used.size() && slot_used[s]) ++s;
      if (s == slot_used.size()) {
        slot_used.push_back(false);
        slot_size.push_back(0);
      }
      slot_used[s] = true;
      slot_size[s] = std::max(slot_size[s], md.get_size());
      return static_cast<int>(s);
    };
    auto release = [&](const Value& v) {
      if (v.slot >= 0) slot_used[v.slot] = false;
    };
    std::vector<PendingStep> pending;
    std::size_t scratch = 0;

    // primitive_attr is a shared handle: each primitive gets a fresh one.
    auto make_attr = [](const dnnl::post_ops& po) {
      dnnl::primitive_attr attr;
      attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
      attr.set_post_ops(po);
      return attr;
    };
    auto conv = [&](const Value& src, LayerWeights& lw, int ih, int iw, int& oh, int& ow, bool relu,
                    const Value* sum_into) -> Value {
      const FoldedConv& c = *lw.conv;
      oh = out_size(ih, c.kernel, c.stride, c.padding);
      ow = out_size(iw, c.kernel, c.stride, c.padding);
      const memory::dims stride{c.stride, c.stride}, pad{c.padding, c.padding};
      memory::desc wmd({c.out_channels, c.in_channels, c.kernel, c.kernel}, actDt(), tag::any);
      memory::desc bmd({c.out_channels}, dt::f32, tag::x);
      memory::desc dmd = sum_into ? sum_into->md : memory::desc({plan.n, c.out_channels, oh, ow}, actDt(), tag::any);
      dnnl::post_ops po;
      if (sum_into) po.append_sum(1.f);
      if (relu) po.append_eltwise(1.f, dnnl::algorithm::eltwise_relu, 0.f, 0.f);
      const dnnl::primitive_attr attr = make_attr(po);
      dnnl::convolution_forward::desc d(dnnl::prop_kind::forward_inference, dnnl::algorithm::convolution_direct, src.md,
                                        wmd, bmd, dmd, stride, pad, pad);
      dnnl::convolution_forward::primitive_desc pd(d, attr, eng);
      Value dst = sum_into ? *sum_into : Value{pd.dst_desc(), acquire(pd.dst_desc())};
      scratch = std::max(scratch, pd.scratchpad_desc().get_size());
      PendingStep s{dnnl::convolution_forward(pd),
                    {{DNNL_ARG_WEIGHTS, packedWeights(lw, pd.weights_desc())}, {DNNL_ARG_BIAS, lw.bias}},
                    {{DNNL_ARG_SRC, src.slot, src.md}, {DNNL_ARG_DST, dst.slot, dst.md}}};
      pending.push_back(std::move(s));
      return dst;
    };

    // Stem: the normalized input in NHWC.
    Value x{memory::desc({plan.n, 3, plan.h, plan.w}, actDt(), tag::nhwc), -1};
    int h = plan.h, w = plan.w, oh = 0, ow = 0;
    Value y = conv(x, layers[0], h, w, oh, ow, true, nullptr);
    std::size_t layer = 1;  // index in `layers` of the next block's first conv
    h = oh;
    w = ow;
    {  // 3x3 stride-2 max-pool, padding 1
      const int ph = out_size(h, 3, 2, 1), pw = out_size(w, 3, 2, 1);
      memory::desc dmd({plan.n, net.stem.out_channels, ph, pw}, actDt(), tag::any);
      dnnl::pooling_forward::desc d(dnnl::prop_kind::forward_inference, dnnl::algorithm::pooling_max, y.md, dmd, {2, 2},
                                    {3, 3}, {1, 1}, {1, 1});
      dnnl::pooling_forward::primitive_desc pd(d, make_attr(dnnl::post_ops()), eng);
      Value p{pd.dst_desc(), acquire(pd.dst_desc())};
      scratch = std::max(scratch, pd.scratchpad_desc().get_size());
      pending.push_back({dnnl::pooling_forward(pd), {}, {{DNNL_ARG_SRC, y.slot, y.md}, {DNNL_ARG_DST, p.slot, p.md}}});
      release(y);
      y = p;
      h = ph;
      w = pw;
    }
    for (const auto& b : net.blocks) {
      Value t = y;
      int th = h, tw = w;
      const std::size_t k = b.convs.size();
      for (std::size_t i = 0; i + 1 < k; ++i) {
        Value u = conv(t, layers[layer + i], th, tw, oh, ow, true, nullptr);
        if (t.slot != y.slot) release(t);
        t = u;
        th = oh;
        tw = ow;
      }
      Value shortcut = y;
      if (b.has_downsample) {
        shortcut = conv(y, layers[layer + k], h, w, oh, ow, false, nullptr);
        release(y);
      }
      conv(t, layers[layer + k - 1], th, tw, oh, ow, true, &shortcut);
      layer += k + (b.has_downsample ? 1 : 0);
      release(t);
      y = shortcut;
      h = oh;
      w = ow;
    }
    // Final activation to plain fp32 NHWC for pooling in C++.
    plan.out_c = static_cast<int>(y.md.dims()[1]);
    plan.out_h = h;
    plan.out_w = w;
    memory::desc omd({plan.n, plan.out_c, h, w}, dt::f32, tag::nhwc);
    plan.output = Buffer(omd.get_size());
    plan.output_mem = memory(omd, eng, plan.output.ptr);
    {
      dnnl::reorder::primitive_desc pd(eng, y.md, eng, omd);
      pending.push_back({dnnl::reorder(pd), {{DNNL_ARG_DST, plan.output_mem}}, {{DNNL_ARG_SRC, y.slot, y.md}}});
    }

    bind(plan, x.md, slot_size, scratch, pending);
  }

  // Allocates the plan's input, slot and scratch memory (slot s of slot_size[s] bytes) and turns
  // the pending primitives into steps bound to it.
  void bind(Plan& plan, const memory::desc& input_md, const std::vector<std::size_t>& slot_size, std::size_t scratch,
            std::vector<PendingStep>& pending) {
    plan.input = Buffer(input_md.get_size());
    plan.input_mem = memory(input_md, eng, plan.input.ptr);
    for (std::size_t s = 0; s < slot_size.size(); ++s) plan.slots.emplace_back(slot_size[s]);
    plan.scratch = Buffer(scratch);
    memory::desc smd({static_cast<memory::dim>(std::max<std::size_t>(scratch, 1))}, dt::u8, tag::x);
    memory scratch_mem(smd, eng, plan.scratch.ptr);
    for (auto& p : pending) {
      Step s{p.prim, {}};
      for (auto& [arg, m] : p.fixed) s.args[arg] = m;
      for (auto& [arg, slot, md] : p.bound) {
        s.args[arg] = slot < 0 ? plan.input_mem : memory(md, eng, plan.slots[slot].ptr);
      }
      s.args[DNNL_ARG_SCRATCHPAD] = scratch_mem;
      plan.steps.push_back(std::move(s));
    }
  }

  void forward(const ImagesView& images, float* out, int threads) {
    const int n = static_cast<int>(images.count), h = static_cast<int>(images.height), w = static_cast<int>(images.width);
    Plan& plan = planFor(n, h, w, threads);
    // Normalize into the NHWC input: (u / 255 - mean) / std as torchvision does, per image in parallel.
    const std::int64_t px = images.imageBytes();
    const float* mean = net.mean.data();
    const float* sd = net.std.data();
#pragma omp parallel for
    for (std::int64_t i = 0; i < images.count; ++i) {
      const std::uint8_t* src = images.data + i * px;
      if (precision == Precision::bf16) {
        auto* dst = static_cast<std::uint16_t*>(plan.input.ptr) + i * px;
        for (std::int64_t k = 0; k < px; k += 3)
          for (int c = 0; c < 3; ++c) dst[k + c] = to_bf16((static_cast<float>(src[k + c]) / 255.f - mean[c]) / sd[c]);
      } else {
        auto* dst = static_cast<float*>(plan.input.ptr) + i * px;
        for (std::int64_t k = 0; k < px; k += 3)
          for (int c = 0; c < 3; ++c) dst[k + c] = (static_cast<float>(src[k + c]) / 255.f - mean[c]) / sd[c];
      }
    }
    for (auto& s : plan.steps) s.prim.execute(strm, s.args);
    strm.wait();
    // Global average pool over the NHWC output.
    const int c = plan.out_c, hw = plan.out_h * plan.out_w;
    const auto* act = static_cast<const float*>(plan.output.ptr);
    std::vector<float> pooled(static_cast<std::size_t>(n) * c);
    for (int i = 0; i < n; ++i) {
      float* p = pooled.data() + static_cast<std::size_t>(i) * c;
      const float* a = act + static_cast<std::size_t>(i) * hw * c;
      for (int s = 0; s < hw; ++s)
        for (int k = 0; k < c; ++k) p[k] += a[static_cast<std::size_t>(s) * c + k];
      for (int k = 0; k < c; ++k) p[k] /= static_cast<float>(hw);
    }
    if (net.head_out == 0) {
      std::memcpy(out, pooled.data(), pooled.size() * sizeof(float));
      return;
    }
    // out = pooled x head_weight^T + head_bias (row-major sgemm).
    dnnl::sgemm('N', 'T', n, net.head_out, c, 1.f, pooled.data(), c, net.head_weight.data(), c, 0.f, out, net.head_out);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < net.head_out; ++k) out[static_cast<std::size_t>(i) * net.head_out + k] += net.head_bias[k];
  }
};

OneDnnResNet::OneDnnResNet(FoldedResNet net, Precision precision)
    : impl_(std::make_unique<Impl>(std::move(net), precision)) {}
OneDnnResNet::~OneDnnResNet() = default;

void OneDnnResNet::forward(const ImagesView& images, float* out, int threads) {
  // oneDNN parallelizes with OpenMP over the calling thread's team size.
  threads = std::max(1, threads);
  omp_set_num_threads(threads);
  try {
    impl_->forward(images, out, threads);
  } catch (const dnnl::error& e) {
    throw std::runtime_error(std::string("oneDNN: ") + e.what());
  }
}

#endif

bool onednnBf16Available() {
  const std::string isa = onednnIsa();
  return isa == "avx512_core" || isa == "avx512_core_vnni" || isa == "avx512_core_bf16" || isa == "avx512_core_amx";
}

}  // namespace mb
