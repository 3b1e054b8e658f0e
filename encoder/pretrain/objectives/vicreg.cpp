// VICReg: invariance (MSE, weight 25) between the expanded embeddings of two views, plus the
// variance and covariance terms of each branch.

#include "encoder/pretrain/objective.h"

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

// The variance (weighted 25 / 2) and covariance terms of one branch of `batch` embeddings.
torch::Tensor vicregBranch(const torch::Tensor& z, int batch) {
  const torch::Tensor zc = z - z.mean(0);
  const torch::Tensor std = torch::sqrt(zc.var(0) + 1e-4);
  const torch::Tensor var = torch::relu(1 - std).mean();
  const torch::Tensor cov = zc.t().mm(zc) / (batch - 1);
  const torch::Tensor off = cov.pow(2).sum() - cov.diagonal().pow(2).sum();
  return 25 * var / 2 + off / z.size(1);
}

class VicregObjective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    auto [v1, v2] = ctx.twoViews();
    const torch::Tensor za = ctx.net->head->forward(ctx.net->backbone->forward(v1));
    const torch::Tensor zb = ctx.net->head->forward(ctx.net->backbone->forward(v2));
    return 25 * F::mse_loss(za, zb) + vicregBranch(za, ctx.settings.batch) + vicregBranch(zb, ctx.settings.batch);
  }
};

}  // namespace

std::unique_ptr<PretrainObjective> makeVicregObjective() { return std::make_unique<VicregObjective>(); }

}  // namespace mb::pretraining
