#include "bench/analysis/report_analysis.h"

#include "bench/analysis/parallel.h"

#include <cstdio>
#include <set>

namespace mb::bench {
namespace {

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * v);
  return b;
}
std::string fixed2(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Slack for comparing means of k / n rates with the 90 % and 10-point thresholds.
constexpr double kEps = 1e-9;

}  // namespace

EncoderRole encoderRole(const std::string& spec) {
  if (spec == "state") return EncoderRole::upper_bound;
  const std::string base = spec.substr(0, spec.find('@'));
  const auto r = base.find(":random");
  if (r != std::string::npos) {
    const std::string rest = base.substr(r + 7);
    if (rest.empty() || rest[0] == ':') return EncoderRole::lower_bound;
  }
  if (startsWith(spec, "motion")) return EncoderRole::motion;
  for (const char* b : {"mocov2", "vicreg", "vip", "r3m", "imagenet"})
    if (startsWith(spec, b)) return EncoderRole::baseline;
  return EncoderRole::other;
}

std::string specName(const std::string& spec) {
  const auto eq = spec.find('=');
  return eq == std::string::npos ? spec : spec.substr(0, eq);
}

Separation separation(const Interval& p, int reps, size_t shared_strata) {
  if (reps < 1 || shared_strata == 0) return Separation::not_judged;
  if (p.low > 0.5) return Separation::x_better;
  if (p.high < 0.5) return Separation::y_better;
  return Separation::not_separated;
}

std::vector<PairComparison> comparePairs(const std::vector<Method>& methods, const std::vector<std::string>& suites,
                                         const MethodStrata& by_method, int reps, uint64_t seed, unsigned threads) {
  std::map<std::pair<std::string, std::string>, std::vector<Method>> groups;
  for (const auto& m : methods) groups[{m.view, m.ablation}].push_back(m);
  // One job per (group, suite): its own bootstrap from `seed`, results in their own slot.
  std::vector<std::pair<const std::vector<Method>*, const std::string*>> jobs;
  for (const auto& [key, ms] : groups)
    if (ms.size() >= 2)
      for (const auto& suite : suites) jobs.push_back({&ms, &suite});
  std::vector<std::vector<PairComparison>> results(jobs.size());
  parallelFor(jobs.size(), threads, [&](size_t job) {
    const std::vector<Method>& ms = *jobs[job].first;
    const std::string& suite = *jobs[job].second;
    // Every stratum any method of the group has in this suite; one column per stratum.
    std::set<std::string> keys;
    for (const auto& m : ms)
      if (auto it = by_method.find({m, suite}); it != by_method.end())
        for (const auto& [k, v] : it->second) keys.insert(k);
    std::vector<std::vector<std::vector<double>>> runs(ms.size());
    std::vector<size_t> count(ms.size(), 0);
    for (size_t i = 0; i < ms.size(); ++i) {
      const auto it = by_method.find({ms[i], suite});
      for (const auto& k : keys) {
        runs[i].emplace_back();
        if (it == by_method.end()) continue;
        if (auto s = it->second.find(k); s != it->second.end()) {
          runs[i].back() = s->second;
          ++count[i];
        }
      }
    }
    std::vector<std::pair<size_t, size_t>> pairs;
    for (size_t i = 0; i < ms.size(); ++i)
      for (size_t j = i + 1; j < ms.size(); ++j)
        if (count[i] && count[j]) pairs.push_back({i, j});
    for (const auto& r : stratifiedBootstrapImprovements(runs, pairs, reps, seed)) {
      PairComparison c;
      c.x = ms[r.x];
      c.y = ms[r.y];
      c.suite = suite;
      c.shared = r.strata;
      c.x_strata = count[r.x];
      c.y_strata = count[r.y];
      c.p = r.p;
      c.sep = separation(r.p, reps, r.strata);
      results[job].push_back(c);
    }
  });
  std::vector<PairComparison> out;
  for (auto& r : results) out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::vector<std::string> verdicts(const std::vector<Method>& methods, const MethodStrata& by_method,
                                  const std::vector<PairComparison>& comparisons, int reps) {
  std::map<std::pair<std::string, std::string>, std::vector<Method>> groups;
  for (const auto& m : methods) groups[{m.view, m.ablation}].push_back(m);
  std::vector<std::string> out;
  for (const auto& [key, ms] : groups) {
    const std::string where = "(view " + key.first + ", ablation " + key.second + ") ";
    std::vector<Method> motion;
    const Method* best = nullptr;
    double best_iqm = -1;
    std::map<Method, double> iqm_all;
    for (const auto& m : ms) {
      const auto it = by_method.find({m, "All"});
      if (it == by_method.end()) continue;
      std::vector<double> all;
      for (const auto& [k, v] : it->second) all.insert(all.end(), v.begin(), v.end());
      iqm_all[m] = iqm(all);
      const EncoderRole role = encoderRole(m.encoder);
      if (role == EncoderRole::motion) motion.push_back(m);
      if (role == EncoderRole::baseline && iqm_all[m] > best_iqm) {
        best_iqm = iqm_all[m];
        best = &m;
      }
    }
    if (motion.empty() && !best) {
      out.push_back(where + "no motion method (encoder spec starting with \"motion\") and no baseline (mocov2, vicreg, "
                    "vip, r3m, imagenet) among the runs: the claim is not tested.");
      continue;
    }
    if (motion.empty()) {
      out.push_back(where + "no motion method (encoder spec starting with \"motion\") among the runs: the claim is not tested.");
      continue;
    }
    if (!best) {
      out.push_back(where + "no baseline (encoder spec starting with mocov2, vicreg, vip, r3m or imagenet) among the runs: "
                    "the claim is not tested.");
      continue;
    }
    for (const auto& m : motion) {
      const std::string mn = specName(m.encoder), bn = specName(best->encoder);
      std::string line = where + m.encoder + " vs best baseline " + best->encoder + " (IQM over All " + pct(iqm_all[m]) +
                         " vs " + pct(best_iqm) + "): ";
      const PairComparison* c = nullptr;
      for (const auto& pc : comparisons)
        if (pc.suite == "All" && ((pc.x == m && pc.y == *best) || (pc.x == *best && pc.y == m))) c = &pc;
      if (!c || c->shared == 0) {
        out.push_back(line + "they share no (task, demos) strata: not compared.");
        continue;
      }
      Interval p = c->p;  // oriented as P(motion > baseline)
      if (!(c->x == m)) p = {1 - c->p.point, 1 - c->p.high, 1 - c->p.low};
      line += "P(" + mn + " > " + bn + ") = " + fixed2(p.point) + " [" + fixed2(p.low) + ", " + fixed2(p.high) + "]";
      if (c->shared != c->x_strata || c->shared != c->y_strata)
        line += " on the " + std::to_string(c->shared) + " strata both ran";
      const Separation s = separation(p, reps, c->shared);
      if (s == Separation::x_better)
        line += ": the sweep separates them, " + mn + " is better.";
      else if (s == Separation::y_better)
        line += ": the sweep separates them, " + bn + " is better.";
      else if (s == Separation::not_separated)
        line += ": the sweep cannot separate them.";
      else
        line += ": no bootstrap interval (--bootstrap 0), separation not judged.";
      out.push_back(line);
    }
  }
  return out;
}

std::vector<BoundCheck> checkBounds(const std::vector<RunRecord>& records) {
  // (view, ablation, task) -> encoder -> demos -> rates
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, std::map<int, std::vector<double>>>> by;
  for (const auto& r : records) by[{r.view, r.ablation, r.task}][r.encoder][r.demos].push_back(r.success_rate);
  std::vector<BoundCheck> out;
  for (const auto& [key, encs] : by) {
    BoundCheck b;
    std::tie(b.view, b.ablation, b.task) = key;
    const std::string where = b.task + " (view " + b.view + ", ablation " + b.ablation + ")";
    const auto st = encs.find("state");
    if (st == encs.end()) {
      b.warning = where + ": the upper bound (state) was not run on this task, so whether the suite can rank encoders "
                          "there is unknown.";
      out.push_back(b);
      continue;
    }
    b.state_run = true;
    b.state_demos = st->second.rbegin()->first;
    b.state_mean = mean(st->second.rbegin()->second);
    b.state_low = b.state_mean < 0.9 - kEps;
    std::vector<std::string> reasons;
    if (b.state_low)
      reasons.push_back("the upper bound state reaches " + pct(b.state_mean) + " mean success at " +
                        std::to_string(b.state_demos) + " demos, below 90 %");
    for (const auto& [enc, demos] : encs) {
      if (encoderRole(enc) != EncoderRole::lower_bound) continue;
      BoundCheck::Random rnd;
      rnd.encoder = enc;
      for (auto it = demos.rbegin(); it != demos.rend(); ++it)
        if (auto s = st->second.find(it->first); s != st->second.end()) {
          rnd.demos = it->first;
          rnd.mean = mean(it->second);
          rnd.state_mean = mean(s->second);
          rnd.close = rnd.state_mean - rnd.mean <= 0.10 + kEps;
          break;
        }
      if (rnd.close)
        reasons.push_back("the random encoder " + enc + " reaches " + pct(rnd.mean) + " at " + std::to_string(rnd.demos) +
                          (rnd.mean >= rnd.state_mean ? " demos, at or above state's " : " demos, within 10 points of state's ") +
                          pct(rnd.state_mean));
      b.randoms.push_back(rnd);
    }
    if (!reasons.empty()) {
      b.warning = where + ": ";
      for (size_t i = 0; i < reasons.size(); ++i) b.warning += (i ? "; " : "") + reasons[i];
      b.warning += ": there the suite cannot rank encoders.";
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace mb::bench
