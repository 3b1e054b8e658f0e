#include "bench/analysis/stats.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace mb::bench {

double iqm(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("iqm of no values");
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  const size_t cut = static_cast<size_t>(0.25 * static_cast<double>(n));
  double sum = 0;
  for (size_t i = cut; i < n - cut; ++i) sum += values[i];
  return sum / static_cast<double>(n - 2 * cut);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  std::sort(values.begin(), values.end());
  const double pos = q / 100.0 * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return values[lo] + (values[hi] - values[lo]) * frac;
}

Interval stratifiedBootstrapIqm(const std::vector<std::vector<double>>& strata, int reps, uint64_t seed,
                                double confidence) {
  std::vector<double> all;
  for (const auto& s : strata) {
    if (s.empty()) throw std::invalid_argument("bootstrap: a stratum has no values");
    all.insert(all.end(), s.begin(), s.end());
  }
  Interval out;
  out.point = iqm(all);
  if (reps < 1) {
    out.low = out.high = out.point;
    return out;
  }
  std::mt19937_64 rng(seed);
  std::vector<double> stats(static_cast<size_t>(reps)), sample(all.size());
  for (int r = 0; r < reps; ++r) {
    size_t i = 0;
    for (const auto& s : strata)
      for (size_t j = 0; j < s.size(); ++j) sample[i++] = s[rng() % s.size()];
    stats[static_cast<size_t>(r)] = iqm(sample);
  }
  const double tail = (1.0 - confidence) / 2.0 * 100.0;
  out.low = percentile(stats, tail);
  out.high = percentile(stats, 100.0 - tail);
  return out;
}

double binomialDropBound(int k1, int n1, int k2, int n2, double z) {
  if (n1 < 1 || n2 < 1) throw std::invalid_argument("binomial bound needs at least one episode on each side");
  const double p = static_cast<double>(k1 + k2) / static_cast<double>(n1 + n2);
  const double se = std::sqrt(p * (1 - p) * (1.0 / n1 + 1.0 / n2));
  return z * se + 0.5 * (1.0 / n1 + 1.0 / n2);
}

}  // namespace mb::bench
