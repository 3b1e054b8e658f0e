#include "encoder/pretrain/augment.h"

#include <cmath>
#include <vector>

namespace mb::pretraining {

namespace F = torch::nn::functional;

AugSpec augSpec(Objective o) {
  AugSpec a;
  switch (o) {
    case Objective::motion: break;
    case Objective::action: a.scale_min = 0.6; break;
    case Objective::mocov2: a = {0.2, 1, 0.5, 0.8, 0.4, 0.4, 0.4, 0.1, 0.2}; break;
    case Objective::vicreg: a = {0.08, 1, 0.5, 0.8, 0.4, 0.4, 0.2, 0.1, 0.2}; break;
    case Objective::vip:
    case Objective::r3m: a.scale_min = 0.2; break;
  }
  return a;
}

namespace {

double uniform(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
bool chance(std::mt19937_64& rng, double p) { return p > 0 && uniform(rng, 0, 1) < p; }

torch::Tensor grayOf(const torch::Tensor& x) {  // B x 3 x H x W -> B x 1 x H x W
  return x.select(1, 0).unsqueeze(1) * 0.299 + x.select(1, 1).unsqueeze(1) * 0.587 + x.select(1, 2).unsqueeze(1) * 0.114;
}

}  // namespace

torch::Tensor augment(const torch::Tensor& x, const AugSpec& spec, std::mt19937_64& rng, int group) {
  if (!spec.any()) return x;
  const int64_t b = x.size(0), samples = b / group;
  std::vector<float> theta(b * 6), bright(b, 1), contr(b, 1), sat(b, 1), hue(b, 0), gray(b, 0);
  for (int64_t s = 0; s < samples; ++s) {
    double w = 1, h = 1, cx = 0.5, cy = 0.5;
    if (spec.scale_min < 1 || spec.scale_max < 1) {
      const double area = uniform(rng, spec.scale_min, spec.scale_max);
      const double ratio = std::exp(uniform(rng, std::log(3.0 / 4), std::log(4.0 / 3)));
      w = std::min(1.0, std::sqrt(area * ratio));
      h = std::min(1.0, std::sqrt(area / ratio));
      cx = uniform(rng, w / 2, 1 - w / 2 + 1e-12);
      cy = uniform(rng, h / 2, 1 - h / 2 + 1e-12);
    }
    const double flip = chance(rng, spec.flip) ? -1 : 1;
    double br = 1, co = 1, sa = 1, hu = 0, gr = 0;
    if (chance(rng, spec.jitter)) {
      br = uniform(rng, 1 - spec.brightness, 1 + spec.brightness);
      co = uniform(rng, 1 - spec.contrast, 1 + spec.contrast);
      sa = uniform(rng, 1 - spec.saturation, 1 + spec.saturation);
      hu = uniform(rng, -spec.hue, spec.hue);
    }
    if (chance(rng, spec.gray)) gr = 1;
    for (int g = 0; g < group; ++g) {
      const int64_t i = s * group + g;
      float* t = &theta[i * 6];
      t[0] = static_cast<float>(w * flip), t[1] = 0, t[2] = static_cast<float>(2 * cx - 1);
      t[3] = 0, t[4] = static_cast<float>(h), t[5] = static_cast<float>(2 * cy - 1);
      bright[i] = float(br), contr[i] = float(co), sat[i] = float(sa), hue[i] = float(hu), gray[i] = float(gr);
    }
  }
  auto vec = [b](std::vector<float>& v) { return torch::from_blob(v.data(), {b, 1, 1, 1}, torch::kFloat32).clone(); };
  const torch::Tensor th = torch::from_blob(theta.data(), {b, 2, 3}, torch::kFloat32).clone();
  const torch::Tensor grid = F::affine_grid(th, {b, 3, x.size(2), x.size(3)}, false);
  torch::Tensor y = F::grid_sample(x, grid, F::GridSampleFuncOptions().mode(torch::kBilinear).padding_mode(torch::kReflection).align_corners(false));
  if (spec.jitter > 0) {
    y = (y * vec(bright)).clamp(0, 1);
    const torch::Tensor m = grayOf(y).mean({1, 2, 3}, true);
    y = ((y - m) * vec(contr) + m).clamp(0, 1);
    const torch::Tensor g = grayOf(y);
    y = ((y - g) * vec(sat) + g).clamp(0, 1);
    // Hue: rotate the chroma plane of YIQ by 2 pi h.
    const torch::Tensor to_yiq = torch::tensor({0.299f, 0.587f, 0.114f, 0.596f, -0.274f, -0.322f, 0.211f, -0.523f, 0.312f}).view({3, 3});
    const torch::Tensor from_yiq = torch::linalg_inv(to_yiq);
    const torch::Tensor ang = torch::from_blob(hue.data(), {b}, torch::kFloat32).clone() * (2 * M_PI);
    const torch::Tensor c = torch::cos(ang), s = torch::sin(ang), one = torch::ones({b}), zero = torch::zeros({b});
    const torch::Tensor rot = torch::stack({one, zero, zero, zero, c, -s, zero, s, c}, 1).view({b, 3, 3});
    const torch::Tensor mat = torch::matmul(torch::matmul(from_yiq, rot), to_yiq);  // b x 3 x 3
    y = torch::bmm(mat, y.flatten(2)).view_as(y).clamp(0, 1);
  }
  if (spec.gray > 0) {
    const torch::Tensor gm = vec(gray);
    y = y * (1 - gm) + grayOf(y).expand_as(y) * gm;
  }
  return y;
}

}  // namespace mb::pretraining
