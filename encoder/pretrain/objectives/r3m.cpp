// R3M's time-contrastive objective: for three sorted frames of a clip, the latest is nearer (by
// -L2 distance) to the middle one than to the first or any frame of another sample, plus small L1
// and L2 penalties on the embeddings.

#include "encoder/pretrain/objective.h"

#include <algorithm>

namespace mb::pretraining {
namespace {

namespace F = torch::nn::functional;

class R3mObjective : public PretrainObjective {
 public:
  torch::Tensor loss(LossContext& ctx) override {
    std::vector<std::pair<const LoadedClip*, std::vector<int>>> samples;
    for (int i = 0; i < ctx.settings.batch; ++i) {
      const LoadedClip& clip = ctx.pickClip();
      std::vector<int> idx;
      while (idx.size() < 3) {  // three distinct frames, sorted
        const int f = ctx.pick(clip.count);
        if (std::find(idx.begin(), idx.end(), f) == idx.end()) idx.push_back(f);
      }
      std::sort(idx.begin(), idx.end());
      samples.push_back({&clip, idx});
    }
    const int64_t b = ctx.settings.batch;
    const torch::Tensor e = ctx.net->backbone->forward(ctx.sampleFrames(samples, 3));  // e0 | e1 | e2
    const torch::Tensor e2 = e.slice(0, 2 * b);
    // Similarity of every s2 to every embedding: -L2 distance. The positive of row i is its s1
    // (column b + i); its s0 and every frame of the other samples are negatives; itself is masked.
    const torch::Tensor d2 = (e2.pow(2).sum(1, true) + e.pow(2).sum(1).unsqueeze(0) - 2 * e2.mm(e.t())).clamp_min(1e-12);
    torch::Tensor sim = -torch::sqrt(d2);
    const torch::Tensor self = torch::arange(b, torch::kInt64) + 2 * b;
    const torch::Tensor mask = torch::zeros({b, 3 * b}, torch::kBool).index_put_({torch::arange(b, torch::kInt64), self}, true);
    sim = sim.masked_fill(mask, -1e9);
    const torch::Tensor loss = F::cross_entropy(sim, torch::arange(b, torch::kInt64) + b);
    const torch::Tensor l1 = e.abs().sum(1).mean(), l2 = safeNorm(e).mean();
    return loss + 1e-5 * l1 + 1e-5 * l2;
  }
};

}  // namespace

std::unique_ptr<PretrainObjective> makeR3mObjective() { return std::make_unique<R3mObjective>(); }

}  // namespace mb::pretraining
