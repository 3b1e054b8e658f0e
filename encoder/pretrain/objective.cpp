#include "encoder/pretrain/objective.h"

#include <stdexcept>

namespace mb::pretraining {

int LossContext::pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }

const LoadedClip& LossContext::pickClip() { return clips.clips[clips.usable[pick(static_cast<int>(clips.usable.size()))]]; }

std::pair<torch::Tensor, torch::Tensor> LossContext::twoViews() {
  std::vector<torch::Tensor> x;
  for (int i = 0; i < settings.batch; ++i) {
    const LoadedClip& clip = pickClip();
    x.push_back(clip.frames[pick(clip.count)]);
  }
  const torch::Tensor img = torch::stack(x).to(torch::kFloat32).div(255.0);
  torch::Tensor v1 = normalizeFloat(augment(img, aug, rng));
  torch::Tensor v2 = normalizeFloat(augment(img, aug, rng));
  return {v1, v2};
}

torch::Tensor LossContext::sampleFrames(const std::vector<std::pair<const LoadedClip*, std::vector<int>>>& samples, int per) {
  std::vector<torch::Tensor> x;
  for (int j = 0; j < per; ++j)
    for (const auto& [clip, idx] : samples) x.push_back(clip->frames[idx[j]]);
  // Frame-major for the networks (all first frames, then all second ones, ...), but the crop is
  // drawn per sample: reorder to sample-major for augment and back.
  const int64_t b = static_cast<int64_t>(samples.size());
  torch::Tensor img = torch::stack(x).to(torch::kFloat32).div(255.0);  // per*b (frame-major)
  const auto shape = img.sizes().vec();
  torch::Tensor sm = img.view({per, b, shape[1], shape[2], shape[3]}).transpose(0, 1).reshape({per * b, shape[1], shape[2], shape[3]});
  sm = augment(sm, aug, rng, per);
  img = sm.view({b, per, shape[1], shape[2], shape[3]}).transpose(0, 1).reshape({per * b, shape[1], shape[2], shape[3]});
  return normalizeFloat(img);
}

std::unique_ptr<PretrainObjective> makeObjective(Objective objective) {
  switch (objective) {
    case Objective::motion: return makeMotionObjective();
    case Objective::action: return makeActionObjective();
    case Objective::mocov2: return makeMocoV2Objective();
    case Objective::vicreg: return makeVicregObjective();
    case Objective::vip: return makeVipObjective();
    case Objective::r3m: return makeR3mObjective();
  }
  throw std::invalid_argument("makeObjective: unknown objective");
}

}  // namespace mb::pretraining
