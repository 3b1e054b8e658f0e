// The oneDNN engine against a naive direct implementation of the same folded network.

#include "encoder/onednn_resnet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace mb {
namespace {

// Activations as C x H x W (one image).
struct Act {
  int c, h, w;
  std::vector<float> v;
  float& at(int ch, int y, int x) { return v[(static_cast<std::size_t>(ch) * h + y) * w + x]; }
  float at(int ch, int y, int x) const { return v[(static_cast<std::size_t>(ch) * h + y) * w + x]; }
};

Act conv(const Act& in, const FoldedConv& c) {
  Act out{c.out_channels, (in.h + 2 * c.padding - c.kernel) / c.stride + 1, (in.w + 2 * c.padding - c.kernel) / c.stride + 1, {}};
  out.v.assign(static_cast<std::size_t>(out.c) * out.h * out.w, 0.f);
  for (int o = 0; o < out.c; ++o)
    for (int y = 0; y < out.h; ++y)
      for (int x = 0; x < out.w; ++x) {
        double s = c.bias[o];
        for (int i = 0; i < in.c; ++i)
          for (int ky = 0; ky < c.kernel; ++ky)
            for (int kx = 0; kx < c.kernel; ++kx) {
              const int iy = y * c.stride - c.padding + ky, ix = x * c.stride - c.padding + kx;
              if (iy < 0 || ix < 0 || iy >= in.h || ix >= in.w) continue;
              s += double(c.weight[((static_cast<std::size_t>(o) * in.c + i) * c.kernel + ky) * c.kernel + kx]) * in.at(i, iy, ix);
            }
        out.at(o, y, x) = static_cast<float>(s);
      }
  return out;
}

void relu(Act& a) {
  for (auto& x : a.v) x = std::max(x, 0.f);
}

std::vector<float> reference(const FoldedResNet& net, const std::uint8_t* rgb, int h, int w) {
  Act x{3, h, w, std::vector<float>(3u * h * w)};
  for (int y = 0; y < h; ++y)
    for (int xx = 0; xx < w; ++xx)
      for (int c = 0; c < 3; ++c) x.at(c, y, xx) = (rgb[(y * w + xx) * 3 + c] / 255.f - net.mean[c]) / net.std[c];
  Act s = conv(x, net.stem);
  relu(s);
  Act p{s.c, (s.h + 2 - 3) / 2 + 1, (s.w + 2 - 3) / 2 + 1, {}};
  p.v.assign(static_cast<std::size_t>(p.c) * p.h * p.w, -INFINITY);
  for (int c = 0; c < p.c; ++c)
    for (int y = 0; y < p.h; ++y)
      for (int xx = 0; xx < p.w; ++xx)
        for (int ky = 0; ky < 3; ++ky)
          for (int kx = 0; kx < 3; ++kx) {
            const int iy = y * 2 - 1 + ky, ix = xx * 2 - 1 + kx;
            if (iy >= 0 && ix >= 0 && iy < s.h && ix < s.w) p.at(c, y, xx) = std::max(p.at(c, y, xx), s.at(c, iy, ix));
          }
  Act cur = p;
  for (const auto& b : net.blocks) {
    Act t = cur;
    for (std::size_t i = 0; i < b.convs.size(); ++i) {
      t = conv(t, b.convs[i]);
      if (i + 1 < b.convs.size()) relu(t);
    }
    const Act sc = b.has_downsample ? conv(cur, b.downsample) : cur;
    for (std::size_t i = 0; i < t.v.size(); ++i) t.v[i] = std::max(t.v[i] + sc.v[i], 0.f);
    cur = t;
  }
  std::vector<float> pooled(cur.c, 0.f);
  for (int c = 0; c < cur.c; ++c) {
    for (int y = 0; y < cur.h; ++y)
      for (int xx = 0; xx < cur.w; ++xx) pooled[c] += cur.at(c, y, xx);
    pooled[c] /= static_cast<float>(cur.h * cur.w);
  }
  if (net.head_out == 0) return pooled;
  std::vector<float> out(net.head_out);
  for (int o = 0; o < net.head_out; ++o) {
    double s = net.head_bias[o];
    for (int c = 0; c < cur.c; ++c) s += double(net.head_weight[static_cast<std::size_t>(o) * cur.c + c]) * pooled[c];
    out[o] = static_cast<float>(s);
  }
  return out;
}

FoldedConv random_conv(std::mt19937& rng, int in, int out, int k, int stride, int pad) {
  std::normal_distribution<float> n(0.f, std::sqrt(2.f / (in * k * k)));
  FoldedConv c{in, out, k, stride, pad, std::vector<float>(static_cast<std::size_t>(out) * in * k * k), std::vector<float>(out)};
  for (auto& v : c.weight) v = n(rng);
  for (auto& v : c.bias) v = 0.1f * n(rng);
  return c;
}

// A small network with every structural case: a Bottleneck-like block with a projection and
// stride, a BasicBlock-like identity block, and a head.
FoldedResNet tiny_net() {
  std::mt19937 rng(7);
  FoldedResNet net;
  net.stem = random_conv(rng, 3, 16, 7, 2, 3);
  FoldedBlock a;
  a.convs = {random_conv(rng, 16, 8, 1, 1, 0), random_conv(rng, 8, 8, 3, 2, 1), random_conv(rng, 8, 32, 1, 1, 0)};
  a.has_downsample = true;
  a.downsample = random_conv(rng, 16, 32, 1, 2, 0);
  FoldedBlock b;
  b.convs = {random_conv(rng, 32, 32, 3, 1, 1), random_conv(rng, 32, 32, 3, 1, 1)};
  net.blocks = {a, b};
  net.feature_dim = 32;
  net.head_out = 5;
  std::normal_distribution<float> n(0.f, 0.2f);
  for (int i = 0; i < 5 * 32; ++i) net.head_weight.push_back(n(rng));
  for (int i = 0; i < 5; ++i) net.head_bias.push_back(n(rng));
  return net;
}

class OneDnnEngine : public ::testing::TestWithParam<int> {};

TEST_P(OneDnnEngine, MatchesNaiveImplementation) {
  if (!onednnAvailable()) GTEST_SKIP() << "built without oneDNN";
  FoldedResNet net = tiny_net();
  net.blocks.resize(GetParam());
  if (GetParam() == 0) {
    net.feature_dim = 16;
    net.head_out = 0;
  }
  const int n = 3, h = 29, w = 23;  // odd sizes exercise the padding arithmetic
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(n) * h * w * 3);
  std::mt19937 rng(3);
  for (auto& v : rgb) v = static_cast<std::uint8_t>(rng() % 256);
  for (Precision p : {Precision::fp32, Precision::bf16}) {
    if (p == Precision::bf16 && !onednnBf16Available()) {
      std::printf("bf16 not checked: oneDNN has no bf16 primitives on this CPU (%s)\n", onednnIsa().c_str());
      continue;
    }
    OneDnnResNet engine(net, p);
    std::vector<float> out(static_cast<std::size_t>(n) * net.outputDim());
    engine.forward({rgb.data(), n, h, w}, out.data(), 2);
    for (int i = 0; i < n; ++i) {
      const auto want = reference(net, rgb.data() + static_cast<std::size_t>(i) * h * w * 3, h, w);
      for (int k = 0; k < net.outputDim(); ++k) {
        const float tol = p == Precision::fp32 ? 1e-4f : 5e-2f * (1.f + std::abs(want[k]));
        EXPECT_NEAR(out[static_cast<std::size_t>(i) * net.outputDim() + k], want[k], tol) << to_string(p) << " image " << i << " value " << k;
      }
    }
  }
}

// 0 blocks: stem, pool and average; 1: plus a projection block; 2: plus an identity block and a head.
INSTANTIATE_TEST_SUITE_P(Blocks, OneDnnEngine, ::testing::Values(0, 1, 2));

}  // namespace
}  // namespace mb
