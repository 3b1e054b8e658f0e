// VIP: the value-implicit objective over (start, s, s + 1, goal) frames of one clip with
// discount vip_gamma and reward -1, plus small L1 and L2 penalties on the embeddings.

#include "encoder/pretrain/objective.h"

#include <cmath>

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

class VipObjective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    std::vector<std::pair<const LoadedClip*, std::vector<int>>> samples;
    for (int i = 0; i < ctx.settings.batch; ++i) {
      const LoadedClip& clip = ctx.pickClip();
      const int start = ctx.pick(clip.count - 1);                   // o_0
      const int goal = start + 1 + ctx.pick(clip.count - 1 - start);  // g > start
      const int s = start + ctx.pick(goal - start);                 // start <= s < g, s' = s + 1 <= g
      samples.push_back({&clip, {start, s, s + 1, goal}});
    }
    const int64_t b = ctx.settings.batch;
    const torch::Tensor e = ctx.net->head->forward(ctx.net->backbone->forward(ctx.sampleFrames(samples, 4)));
    const torch::Tensor e0 = e.slice(0, 0, b), es = e.slice(0, b, 2 * b), es1 = e.slice(0, 2 * b, 3 * b), eg = e.slice(0, 3 * b);
    const torch::Tensor v0 = -safeNorm(e0 - eg), vs = -safeNorm(es - eg), vs1 = -safeNorm(es1 - eg);
    const double gamma = ctx.settings.vip_gamma, r = -1;
    const torch::Tensor inner = -(r + gamma * vs1 - vs);
    const torch::Tensor lme = torch::logsumexp(inner, 0) - std::log(static_cast<double>(b));
    const torch::Tensor loss = (1 - gamma) * (-v0).mean() + lme;
    const torch::Tensor l1 = e.abs().sum(1).mean(), l2 = safeNorm(e).mean();
    return loss + 0.001 * l1 + 0.001 * l2;
  }
};

}  // namespace

std::unique_ptr<PretrainObjective> makeVipObjective() { return std::make_unique<VipObjective>(); }

}  // namespace mb::pretraining
