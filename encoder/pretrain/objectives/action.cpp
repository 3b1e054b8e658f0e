// The action baseline: verb classification of one cropped frame (cross-entropy).

#include "encoder/pretrain/objective.h"

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

class ActionObjective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    std::vector<torch::Tensor> x;
    std::vector<int64_t> label;
    for (int i = 0; i < ctx.settings.batch; ++i) {
      const LoadedClip& clip = ctx.pickClip();
      x.push_back(clip.frames[ctx.pick(clip.count)]);
      label.push_back(clip.verb);
    }
    const torch::Tensor in = normalizeFloat(augment(torch::stack(x).to(torch::kFloat32).div(255.0), ctx.aug, ctx.rng));
    return F::cross_entropy(ctx.net->head->forward(ctx.net->backbone->forward(in)), torch::tensor(label, torch::kInt64));
  }
};

}  // namespace

std::unique_ptr<PretrainObjective> makeActionObjective() { return std::make_unique<ActionObjective>(); }

}  // namespace mb::pretraining
