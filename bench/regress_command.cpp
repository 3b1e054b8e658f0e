// `bench regress`: compares a run folder with a committed baseline of success counts and fails when a
// rate drops by more than binomial noise explains.

#include "bench/command.h"

#include "common/input_file.h"
#include "bench/analysis/stats.h"
#include "bench/pipeline/run_record.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace mb::bench {
namespace {

struct RegressArgs {
  std::string baseline, run, write;
  bool force = false;
  double z = 2.0;
};

struct Count {
  int k = 0, n = 0;
};

using RunKey = std::tuple<std::string, std::string, std::string, std::string, int, int>;
using PoolKey = std::tuple<std::string, std::string, std::string, std::string>;

std::string keyText(const RunKey& k) {
  const auto& [enc, task, view, abl, demos, seed] = k;
  return enc + " " + task + " " + view + " " + abl + " d" + std::to_string(demos) + " s" + std::to_string(seed);
}
std::string keyText(const PoolKey& k) {
  const auto& [enc, task, view, abl] = k;
  return enc + " " + task + " " + view + " " + abl + " (all demos and seeds)";
}

std::map<RunKey, Count> readBaseline(const std::string& path) {
  requireRegularFile(path, "baseline");
  std::ifstream f(path);
  if (!f) throw std::runtime_error("baseline " + path + ": cannot read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f);
  } catch (const std::exception& e) {
    throw std::runtime_error("baseline " + path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object() || !j.contains("runs") || !j["runs"].is_array())
    throw std::runtime_error("baseline " + path + ": missing array 'runs'");
  std::map<RunKey, Count> out;
  size_t i = 0;
  for (const auto& r : j["runs"]) {
    try {
      const RunKey key{r.at("encoder").get<std::string>(), r.at("task").get<std::string>(), r.at("view").get<std::string>(),
                       r.at("ablation").get<std::string>(), r.at("demos").get<int>(), r.at("seed").get<int>()};
      Count c{r.at("successes").get<int>(), r.at("episodes").get<int>()};
      if (c.n < 1 || c.k < 0 || c.k > c.n) throw std::runtime_error("impossible counts");
      out[key] = c;
    } catch (const std::exception& e) {
      throw std::runtime_error("baseline " + path + ": runs[" + std::to_string(i) + "]: " + e.what());
    }
    ++i;
  }
  if (out.empty()) throw std::runtime_error("baseline " + path + ": no runs");
  return out;
}

void run(const RegressArgs& a) {
  // CLI11's range check lets NaN through (every comparison is false), and z = NaN passed everything.
  if (!std::isfinite(a.z) || a.z < 0) throw std::invalid_argument("--z must be a finite number >= 0");
  const auto records = readRecords(a.run);
  if (!a.write.empty()) {
    if (std::filesystem::exists(a.write) && !a.force)
      throw std::runtime_error("baseline " + a.write + " exists; pass --force to replace it");
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& r : records)
      runs.push_back({{"encoder", r.encoder}, {"task", r.task}, {"view", r.view}, {"ablation", r.ablation},
                      {"demos", r.demos}, {"seed", r.seed}, {"successes", r.successes}, {"episodes", r.episodes}});
    writeFileAtomic(a.write, nlohmann::json({{"source", a.run}, {"runs", runs}}).dump(1) + "\n");
    std::printf("bench regress: wrote a baseline of %zu runs to %s\n", records.size(), a.write.c_str());
    return;
  }
  if (a.baseline.empty()) throw std::invalid_argument("--baseline FILE (or --write-baseline FILE) is required");
  const auto base = readBaseline(a.baseline);
  std::map<RunKey, Count> now;
  for (const auto& r : records) now[{r.encoder, r.task, r.view, r.ablation, r.demos, r.seed}] = {r.successes, r.episodes};

  std::printf("| check | baseline | now | drop | allowed | status |\n|---|---:|---:|---:|---:|---|\n");
  int failures = 0, checks = 0;
  auto check = [&](const std::string& what, Count b, Count c) {
    ++checks;
    const double rb = static_cast<double>(b.k) / b.n, rc = static_cast<double>(c.k) / c.n;
    const double bound = binomialDropBound(b.k, b.n, c.k, c.n, a.z);
    const bool fail = rb - rc > bound;
    failures += fail;
    std::printf("| %s | %d/%d | %d/%d | %.1f %% | %.1f %% | %s |\n", what.c_str(), b.k, b.n, c.k, c.n, 100 * (rb - rc),
                100 * bound, fail ? "DROP" : "ok");
  };
  std::map<PoolKey, std::pair<Count, Count>> pooled;
  for (const auto& [key, b] : base) {
    auto it = now.find(key);
    if (it == now.end()) {
      ++checks;
      ++failures;
      std::printf("| %s | %d/%d | missing | | | MISSING |\n", keyText(key).c_str(), b.k, b.n);
      continue;
    }
    check(keyText(key), b, it->second);
    const auto& [enc, task, view, abl, d, s] = key;
    auto& p = pooled[{enc, task, view, abl}];
    p.first.k += b.k;
    p.first.n += b.n;
    p.second.k += it->second.k;
    p.second.n += it->second.n;
  }
  for (const auto& [key, p] : pooled) check(keyText(key), p.first, p.second);
  int unchecked = 0;
  for (const auto& [key, c] : now) unchecked += base.count(key) == 0;
  if (unchecked > 0)
    std::printf("\n%d runs have no baseline entry (new tasks or settings?): regenerate the baseline to check them "
                "(docs/run.md, bench regress)\n", unchecked);
  if (failures > 0)
    throw std::runtime_error(std::to_string(failures) + " of " + std::to_string(checks) + " checks fell below the baseline " +
                             a.baseline + " (z = " + std::to_string(a.z) + ")");
  std::printf("\nbench regress: %d checks, no drop beyond noise (z = %.2f)\n", checks, a.z);
}

CommandRegistration reg([](CLI::App& app) {
  auto a = std::make_shared<RegressArgs>();
  auto* cmd = app.add_subcommand("regress", "Fail when success rates of a run fall below a baseline by more than noise");
  cmd->add_option("run", a->run, "run folder written by bench run")->required();
  cmd->add_option("--baseline", a->baseline, "baseline JSON (written by --write-baseline)");
  cmd->add_option("--write-baseline", a->write, "write the run's counts as a baseline to this file instead of checking");
  cmd->add_flag("--force", a->force, "let --write-baseline replace an existing file");
  cmd->add_option("--z", a->z, "normal quantile of the allowed drop")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  cmd->footer(
      "Each baseline run, and each (encoder, task, view, ablation) pooled over demos and seeds, fails when\n"
      "baseline rate - current rate > z * sqrt(p (1 - p) (1/n1 + 1/n2)) + (1/n1 + 1/n2) / 2, p the pooled rate.\n"
      "A baseline run missing from the run folder fails too.");
  cmd->callback([a]() { run(*a); });
});

}  // namespace
}  // namespace mb::bench
