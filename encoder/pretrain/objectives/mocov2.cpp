// MoCo v2: InfoNCE of a query view against its momentum-encoded key view and a queue of
// negative keys (in-batch negatives when evaluating: the queue is not comparable across states).

#include "encoder/pretrain/objective.h"

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

class MocoV2Objective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    auto [v1, v2] = ctx.twoViews();
    const torch::Tensor q = F::normalize(ctx.net->head->forward(ctx.net->backbone->forward(v1)), F::NormalizeFuncOptions().dim(1));
    torch::Tensor k;
    if (ctx.evaluating) {  // in-batch negatives: the queue is not comparable across training states
      torch::NoGradGuard no_grad;
      k = F::normalize(ctx.net->key_head->forward(ctx.net->key_backbone->forward(v2)), F::NormalizeFuncOptions().dim(1));
      return F::cross_entropy(q.mm(k.t()) / ctx.settings.moco_temperature, torch::arange(ctx.settings.batch, torch::kInt64));
    }
    {
      torch::NoGradGuard no_grad;
      const double m = ctx.settings.moco_momentum;
      auto qp = ctx.net->backbone->parameters(), kp = ctx.net->key_backbone->parameters();
      for (std::size_t i = 0; i < qp.size(); ++i) kp[i].mul_(m).add_(qp[i].detach(), 1 - m);
      qp = ctx.net->head->parameters(), kp = ctx.net->key_head->parameters();
      for (std::size_t i = 0; i < qp.size(); ++i) kp[i].mul_(m).add_(qp[i].detach(), 1 - m);
      k = F::normalize(ctx.net->key_head->forward(ctx.net->key_backbone->forward(v2)), F::NormalizeFuncOptions().dim(1));
    }
    const torch::Tensor pos = (q * k).sum(1, true);
    const torch::Tensor neg = torch::mm(q, ctx.net->queue.clone());
    const torch::Tensor logits = torch::cat({pos, neg}, 1) / ctx.settings.moco_temperature;
    pending_keys_ = k;
    return F::cross_entropy(logits, torch::zeros({ctx.settings.batch}, torch::kInt64));
  }

  // Enqueues the keys of the last training step (MoCo's queue of negatives).
  void afterStep(Net& net) override {
    if (!pending_keys_.defined()) return;
    torch::NoGradGuard no_grad;
    const int64_t q = net->queue.size(1), b = pending_keys_.size(0);
    int64_t ptr = net->queue_ptr.item<int64_t>();
    for (int64_t i = 0; i < b; ++i) net->queue.select(1, (ptr + i) % q).copy_(pending_keys_[i]);
    net->queue_ptr.fill_((ptr + b) % q);
    pending_keys_ = torch::Tensor();
  }

 private:
  torch::Tensor pending_keys_;  // keys of the last training step, enqueued after its optimizer step
};

}  // namespace

std::unique_ptr<PretrainObjective> makeMocoV2Objective() { return std::make_unique<MocoV2Objective>(); }

}  // namespace mb::pretraining
