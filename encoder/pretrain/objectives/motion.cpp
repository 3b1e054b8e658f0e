// The motion objective (the seed method): from the embeddings of two contact frames m, n of a
// clip, predict the 3-D motion P_m - P_n of every hand point (MSE, m, camera frame); the running
// mean of the targets is kept for the evaluation's mean-motion baseline.

#include "encoder/pretrain/objective.h"

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

class MotionObjective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    std::vector<torch::Tensor> a, b, target;
    for (int i = 0; i < ctx.settings.batch; ++i) {
      const LoadedClip& clip = ctx.pickClip();
      const int n = ctx.pick(static_cast<int>(clip.contact.size()));
      int m = ctx.pick(static_cast<int>(clip.contact.size()) - 1);
      if (m >= n) ++m;
      const int fn = clip.contact[n], fm = clip.contact[m];
      a.push_back(clip.frames[fn]);
      b.push_back(clip.frames[fm]);
      target.push_back(clip.points[fm] - clip.points[fn]);
    }
    const torch::Tensor x = normalize(torch::stack(a).contiguous());
    const torch::Tensor y = normalize(torch::stack(b).contiguous());
    const torch::Tensor t = torch::stack(target);
    if (!ctx.evaluating) {
      torch::NoGradGuard no_grad;
      ctx.net->target_sum += t.sum(0).to(torch::kFloat64);
      ctx.net->target_count += ctx.settings.batch;
    }
    const torch::Tensor q = ctx.net->backbone->forward(torch::cat({x, y}));
    const torch::Tensor pair = torch::cat({q.slice(0, 0, ctx.settings.batch), q.slice(0, ctx.settings.batch)}, 1);
    const torch::Tensor pred = ctx.net->head->forward(pair).view({ctx.settings.batch, ctx.settings.keypoints, 3});
    return F::mse_loss(pred, t);
  }
};

}  // namespace

std::unique_ptr<PretrainObjective> makeMotionObjective() { return std::make_unique<MotionObjective>(); }

}  // namespace mb::pretraining
