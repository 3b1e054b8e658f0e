#include "encoder/pretrain/clip_set.h"

#include "encoder/datasets/clip_dataset.h"
#include "encoder/imagenet_normalization.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mb::pretraining {

namespace F = torch::nn::functional;

namespace {

// Draws a red disc at every projected hand point of every frame (+Mark).
void drawMarks(std::vector<std::uint8_t>& rgb, const Clip& c) {
  const int r = std::max(1, static_cast<int>(std::lround(std::min(c.height, c.width) / 64.0)));
  for (int f = 0; f < c.frames; ++f) {
    std::uint8_t* img = rgb.data() + static_cast<std::size_t>(f) * c.height * c.width * 3;
    for (int k = 0; k < c.keypoints; ++k) {
      const float* p = &c.points[(static_cast<std::size_t>(f) * c.keypoints + k) * 3];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[2] <= 1e-6f) continue;
      const double u = c.fx * p[0] / p[2] + c.cx, v = c.fy * p[1] / p[2] + c.cy;
      const int cu = static_cast<int>(std::floor(u)), cv = static_cast<int>(std::floor(v));
      for (int y = cv - r; y <= cv + r; ++y)
        for (int x = cu - r; x <= cu + r; ++x) {
          if (x < 0 || y < 0 || x >= c.width || y >= c.height || (x - cu) * (x - cu) + (y - cv) * (y - cv) > r * r) continue;
          std::uint8_t* px = img + (static_cast<std::size_t>(y) * c.width + x) * 3;
          px[0] = 255, px[1] = 0, px[2] = 0;
        }
    }
  }
}

}  // namespace

// N x H x W x 3 uint8 -> N x 3 x S x S uint8 (area filter when shrinking, bilinear when growing).
torch::Tensor toSquare(const std::vector<std::uint8_t>& rgb, int n, int h, int w, int size) {
  torch::Tensor t = torch::from_blob(const_cast<std::uint8_t*>(rgb.data()), {n, h, w, 3}, torch::kUInt8)
                        .permute({0, 3, 1, 2})
                        .contiguous();
  if (h == size && w == size) return t.clone();
  torch::Tensor f = t.to(torch::kFloat32);
  if (h >= size && w >= size) {
    f = F::interpolate(f, F::InterpolateFuncOptions().size(std::vector<int64_t>{size, size}).mode(torch::kArea));
  } else {
    f = F::interpolate(f, F::InterpolateFuncOptions()
                              .size(std::vector<int64_t>{size, size})
                              .mode(torch::kBilinear)
                              .align_corners(false));
  }
  return f.round().clamp(0, 255).to(torch::kUInt8);
}

ClipSet loadClips(const std::string& dir, Objective objective, bool mark, int size) {
  if (dir.empty()) throw std::runtime_error("no clip dataset given (--data)");
  const ClipDataset ds = ClipDataset::open(dir);
  const ClipDatasetIndex& index = ds.index();
  if (index.clips.empty()) throw std::runtime_error("clip dataset " + dir + " has no clips");
  ClipSet data;
  data.keypoints = index.keypoints;
  data.verbs = static_cast<int>(index.verbs.size());
  for (const std::string& id : index.clips) {
    const Clip c = ds.read(id);
    std::vector<std::uint8_t> rgb = c.rgb_no_hand.empty() ? c.rgb : c.rgb_no_hand;
    if (mark) drawMarks(rgb, c);
    LoadedClip l;
    l.id = id;
    l.count = c.frames;
    l.verb = c.verb_class;
    if (l.verb >= data.verbs) throw std::runtime_error(dir + "/clips/" + id + ".h5: verb class out of range");
    l.frames = toSquare(rgb, c.frames, c.height, c.width, size);
    l.points = torch::from_blob(const_cast<float*>(c.points.data()), {c.frames, c.keypoints, 3}, torch::kFloat32).clone();
    for (int f = 0; f < c.frames; ++f)
      if (c.contact[f]) l.contact.push_back(f);
    const bool ok = objective == Objective::motion ? l.contact.size() >= 2
                    : objective == Objective::vip  ? l.count >= 2
                    : objective == Objective::r3m  ? l.count >= 3
                                                   : l.count >= 1;
    if (ok) data.usable.push_back(static_cast<int>(data.clips.size()));
    data.clips.push_back(std::move(l));
  }
  if (data.usable.empty()) {
    const char* need = objective == Objective::motion ? "two contact frames"
                       : objective == Objective::vip  ? "two frames"
                       : objective == Objective::r3m  ? "three frames"
                                                      : "a frame";
    throw std::runtime_error("clip dataset " + dir + ": no clip has " + need + " (needed by objective " +
                             to_string(objective) + ")");
  }
  return data;
}

// uint8 N x 3 x S x S -> normalized float.
torch::Tensor normalize(const torch::Tensor& u8) {
  const torch::Tensor mean = torch::tensor({kImageNetMean[0], kImageNetMean[1], kImageNetMean[2]}).view({1, 3, 1, 1});
  const torch::Tensor std = torch::tensor({kImageNetStd[0], kImageNetStd[1], kImageNetStd[2]}).view({1, 3, 1, 1});
  return (u8.to(torch::kFloat32).div(255.0) - mean) / std;
}

torch::Tensor normalizeFloat(const torch::Tensor& x01) {
  const torch::Tensor mean = torch::tensor({kImageNetMean[0], kImageNetMean[1], kImageNetMean[2]}).view({1, 3, 1, 1});
  const torch::Tensor std = torch::tensor({kImageNetStd[0], kImageNetStd[1], kImageNetStd[2]}).view({1, 3, 1, 1});
  return (x01 - mean) / std;
}

}  // namespace mb::pretraining
