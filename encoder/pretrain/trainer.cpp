#include "encoder/pretrain/trainer.h"

#include "common/temp_file.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mb::pretraining {

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

RunSettings readStateSettings(torch::serialize::InputArchive& ar, const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("pretraining state " + path + " does not exist");
  try {
    ar.load_from(path);
    c10::IValue cfg;
    ar.read("config", cfg);
    return RunSettings::parse(cfg.toStringRef(), path);
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot read pretraining state " + path + ": " + firstLine(e.what()));
  }
}

Trainer::Trainer(const RunSettings& c, ClipSet clips)
    : c_(c), clips_(std::move(clips)), net_(c), aug_(augSpec(c.objective)), objective_(makeObjective(c.objective)) {
  rng_.seed(c.seed * 0x9E3779B97F4A7C15ull + 0x5eed);
  if (c.optimizer == "sgd") {
    opt_ = std::make_unique<torch::optim::SGD>(
        net_->trainable(), torch::optim::SGDOptions(c.lr).momentum(0.9).weight_decay(c.weight_decay));
  } else if (c.optimizer == "lars") {
    // LARS = SGD with momentum 0.9 over gradients that larsGradients() rescales per tensor.
    opt_ = std::make_unique<torch::optim::SGD>(net_->trainable(), torch::optim::SGDOptions(c.lr).momentum(0.9));
  } else {
    opt_ = std::make_unique<torch::optim::Adam>(net_->trainable(),
                                                torch::optim::AdamOptions(c.lr).weight_decay(c.weight_decay));
  }
}

torch::Tensor Trainer::loss() {
  net_->train();
  LossContext ctx{c_, clips_, net_, aug_, rng_, evaluating_};
  return objective_->loss(ctx);
}

double Trainer::evalLoss(int batches, std::uint64_t seed) {
  std::map<std::string, torch::Tensor> saved;
  for (auto& [k, t] : namedTensors(*net_)) saved[k] = t.clone();
  const std::mt19937_64 keep = rng_;
  rng_.seed(seed);
  evaluating_ = true;
  double sum = 0;
  {
    torch::NoGradGuard no_grad;
    for (int i = 0; i < batches; ++i) sum += loss().item<double>();
  }
  evaluating_ = false;
  rng_ = keep;
  torch::NoGradGuard no_grad;
  for (auto& [k, t] : namedTensors(*net_)) t.copy_(saved.at(k));
  return sum / batches;
}

// LARS (You et al. 2017, as VICReg uses it): for weight tensors (more than one dimension),
// g <- (g + wd p) * eta ||p|| / ||g + wd p|| with eta 0.001 (1 when either norm is 0); biases and
// BatchNorm parameters keep their plain gradient and get no weight decay.
void Trainer::larsGradients() {
  torch::NoGradGuard no_grad;
  constexpr double kEta = 0.001;
  for (auto& p : net_->trainable()) {
    if (!p.grad().defined() || p.dim() <= 1) continue;
    torch::Tensor g = p.grad();
    g.add_(p, c_.weight_decay);
    const double pn = p.norm().item<double>(), gn = g.norm().item<double>();
    if (pn > 0 && gn > 0) g.mul_(kEta * pn / gn);
  }
}

float Trainer::step() {
  torch::Tensor loss = this->loss();
  opt_->zero_grad();
  loss.backward();
  if (c_.optimizer == "lars") larsGradients();
  opt_->step();
  objective_->afterStep(net_);
  return loss.item<float>();
}

void Trainer::save(const std::string& path, int step, const std::vector<float>& losses) {
  torch::serialize::OutputArchive ar, model, optim;
  net_->save(model);
  opt_->save(optim);
  ar.write("model", model);
  ar.write("optimizer", optim);
  ar.write("config", c10::IValue(c_.str()));
  ar.write("step", c10::IValue(static_cast<int64_t>(step)));
  std::ostringstream rng;
  rng << rng_;
  ar.write("rng", c10::IValue(rng.str()));
  ar.write("losses", torch::tensor(losses.empty() ? std::vector<float>{} : losses, torch::kFloat32));
  TempFile tmp(path);
  try {
    ar.save_to(tmp.path());
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot write " + tmp.path() + ": " + firstLine(e.what()));
  }
  tmp.commit();
}

int Trainer::load(torch::serialize::InputArchive& ar, std::vector<float>& losses, const std::string& path) {
  try {
    torch::serialize::InputArchive model, optim;
    ar.read("model", model);
    net_->load(model);
    ar.read("optimizer", optim);
    opt_->load(optim);
    c10::IValue step, rng;
    ar.read("step", step);
    ar.read("rng", rng);
    std::istringstream in(rng.toStringRef());
    in >> rng_;
    if (!in) throw std::runtime_error("bad RNG state");
    torch::Tensor l;
    ar.read("losses", l);
    losses.assign(l.data_ptr<float>(), l.data_ptr<float>() + l.numel());
    if (static_cast<int64_t>(losses.size()) != step.toInt()) throw std::runtime_error("loss history does not match the step");
    return static_cast<int>(step.toInt());
  } catch (const c10::Error& e) {
    throw std::runtime_error("cannot read pretraining state " + path + ": " + firstLine(e.what()));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot read pretraining state " + path + ": " + e.what());
  }
}

}  // namespace mb::pretraining
