#include "bench/analysis/rliable.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace mb::bench {
namespace {

// Uniform indices in [0, n) from raw mt19937_64 output: each 64-bit output gives two indices, its low
// then its high 32 bits, each mapped by a multiply-shift (no division; bias below n / 2^32).
class IndexDraw {
 public:
  explicit IndexDraw(uint64_t seed) : rng_(seed) {}
  size_t operator()(size_t n) {
    if (!have_) {
      word_ = rng_();
      have_ = true;
      return static_cast<size_t>(((word_ & 0xffffffffu) * static_cast<uint64_t>(n)) >> 32);
    }
    have_ = false;
    return static_cast<size_t>(((word_ >> 32) * static_cast<uint64_t>(n)) >> 32);
  }

 private:
  std::mt19937_64 rng_;
  uint64_t word_ = 0;
  bool have_ = false;
};

// sum_i sum_j cx[i] cy[j] s[i * ny + j], with the loops unrolled for the common run counts.
template <size_t NX, size_t NY>
int64_t bilinearFixed(const int* cx, const int* cy, const int* s) {
  int64_t sum = 0;
  for (size_t i = 0; i < NX; ++i) {
    int64_t row = 0;
    for (size_t j = 0; j < NY; ++j) row += cy[j] * s[i * NY + j];
    sum += cx[i] * row;
  }
  return sum;
}
int64_t bilinear(const int* cx, const int* cy, const int* s, size_t nx, size_t ny) {
  if (nx == ny) {
    switch (nx) {
      case 2: return bilinearFixed<2, 2>(cx, cy, s);
      case 3: return bilinearFixed<3, 3>(cx, cy, s);
      case 4: return bilinearFixed<4, 4>(cx, cy, s);
      case 5: return bilinearFixed<5, 5>(cx, cy, s);
      default: break;
    }
  }
  int64_t sum = 0;
  for (size_t i = 0; i < nx; ++i) {
    if (!cx[i]) continue;
    int64_t row = 0;
    for (size_t j = 0; j < ny; ++j) row += cy[j] * s[i * ny + j];
    sum += cx[i] * row;
  }
  return sum;
}

double tailPercent(double confidence) { return (1.0 - confidence) / 2.0 * 100.0; }

Interval fromReplicates(double point, std::vector<double>& stats, double confidence) {
  Interval out;
  out.point = point;
  if (stats.empty()) {
    out.low = out.high = point;
    return out;
  }
  const double tail = tailPercent(confidence);
  out.low = percentile(stats, tail);
  out.high = percentile(stats, 100.0 - tail);
  return out;
}

// numpy.percentile (linear) of a sample given as counts: hist[k] replicates took the value k / denom.
double percentileOfCounts(const std::vector<int64_t>& hist, int64_t total, double denom, double q) {
  const double pos = q / 100.0 * static_cast<double>(total - 1);
  const int64_t lo = static_cast<int64_t>(std::floor(pos));
  const int64_t hi = std::min(lo + 1, total - 1);
  auto at = [&](int64_t index) {
    int64_t seen = 0;
    for (size_t k = 0; k < hist.size(); ++k) {
      seen += hist[k];
      if (seen > index) return static_cast<double>(k) / denom;
    }
    return static_cast<double>(hist.size() - 1) / denom;
  };
  const double a = at(lo), b = at(hi);
  return a + (b - a) * (pos - static_cast<double>(lo));
}

void checkStrata(const std::vector<std::vector<double>>& strata, const char* what) {
  if (strata.empty()) throw std::invalid_argument(std::string(what) + ": no strata");
  for (const auto& s : strata)
    if (s.empty()) throw std::invalid_argument(std::string(what) + ": a stratum has no values");
}

}  // namespace

double probabilityOfImprovement(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y) {
  checkStrata(x, "probability of improvement");
  checkStrata(y, "probability of improvement");
  if (x.size() != y.size()) throw std::invalid_argument("probability of improvement: X and Y have different strata");
  double total = 0;
  for (size_t m = 0; m < x.size(); ++m) {
    double s = 0;
    for (double a : x[m])
      for (double b : y[m]) s += a > b ? 1.0 : a == b ? 0.5 : 0.0;
    total += s / static_cast<double>(x[m].size() * y[m].size());
  }
  return total / static_cast<double>(x.size());
}

std::vector<PairImprovement> stratifiedBootstrapImprovements(const std::vector<std::vector<std::vector<double>>>& methods,
                                                             const std::vector<std::pair<size_t, size_t>>& pairs,
                                                             int reps, uint64_t seed, double confidence) {
  const size_t strata = methods.empty() ? 0 : methods[0].size();
  for (const auto& m : methods)
    if (m.size() != strata) throw std::invalid_argument("probability of improvement: methods have different numbers of strata");
  // Offsets of every (method, stratum) in one buffer of resampling counts.
  std::vector<std::vector<size_t>> offset(methods.size(), std::vector<size_t>(strata));
  size_t runs = 0;
  for (size_t k = 0; k < methods.size(); ++k)
    for (size_t m = 0; m < strata; ++m) {
      offset[k][m] = runs;
      runs += methods[k][m].size();
    }
  // One entry per (pair, shared stratum): 2 S(x_i, y_j) as a small integer matrix.
  struct Entry {
    size_t ox, oy, nx, ny, s;
    double denom;  // 2 nx ny
  };
  std::vector<std::vector<Entry>> entries(pairs.size());
  std::vector<int> twice_s;
  std::vector<std::vector<bool>> used(methods.size(), std::vector<bool>(strata, false));
  std::vector<PairImprovement> out(pairs.size());
  for (size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    if (a >= methods.size() || b >= methods.size()) throw std::invalid_argument("probability of improvement: bad pair index");
    out[p].x = a;
    out[p].y = b;
    double point = 0;
    for (size_t m = 0; m < strata; ++m) {
      const auto& xs = methods[a][m];
      const auto& ys = methods[b][m];
      if (xs.empty() || ys.empty()) continue;
      used[a][m] = used[b][m] = true;
      entries[p].push_back({offset[a][m], offset[b][m], xs.size(), ys.size(), twice_s.size(),
                            static_cast<double>(2 * xs.size() * ys.size())});
      int sum = 0;
      for (double xv : xs)
        for (double yv : ys) {
          const int v = xv > yv ? 2 : xv == yv ? 1 : 0;
          twice_s.push_back(v);
          sum += v;
        }
      point += static_cast<double>(sum) / static_cast<double>(2 * xs.size() * ys.size());
    }
    out[p].strata = entries[p].size();
    out[p].p.point = out[p].strata ? point / static_cast<double>(out[p].strata) : 0.5;
    out[p].p.low = out[p].p.high = out[p].p.point;
  }
  if (reps < 1) return out;

  IndexDraw draw(seed);
  std::vector<int> counts(runs);
  std::vector<std::vector<double>> stats(pairs.size(), std::vector<double>(static_cast<size_t>(reps)));
  for (int r = 0; r < reps; ++r) {
    std::fill(counts.begin(), counts.end(), 0);
    for (size_t k = 0; k < methods.size(); ++k)
      for (size_t m = 0; m < strata; ++m) {
        if (!used[k][m]) continue;
        const size_t n = methods[k][m].size();
        int* c = counts.data() + offset[k][m];
        if (n == 1) {
          c[0] = 1;
          continue;
        }
        for (size_t j = 0; j < n; ++j) ++c[draw(n)];
      }
    for (size_t p = 0; p < pairs.size(); ++p) {
      if (entries[p].empty()) continue;
      double acc = 0;
      for (const Entry& e : entries[p]) {
        const int64_t sum = bilinear(counts.data() + e.ox, counts.data() + e.oy, twice_s.data() + e.s, e.nx, e.ny);
        acc += static_cast<double>(sum) / e.denom;
      }
      stats[p][static_cast<size_t>(r)] = acc / static_cast<double>(entries[p].size());
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p)
    if (!entries[p].empty()) out[p].p = fromReplicates(out[p].p.point, stats[p], confidence);
  return out;
}

Interval stratifiedBootstrapImprovement(const std::vector<std::vector<double>>& x,
                                        const std::vector<std::vector<double>>& y, int reps, uint64_t seed,
                                        double confidence) {
  const double point = probabilityOfImprovement(x, y);  // validates
  auto r = stratifiedBootstrapImprovements({x, y}, {{0, 1}}, reps, seed, confidence);
  r[0].p.point = point;
  return r[0].p;
}

double optimalityGap(const std::vector<double>& values, double gamma) {
  if (values.empty()) throw std::invalid_argument("optimality gap of no values");
  double sum = 0;
  for (double v : values) sum += std::max(0.0, gamma - v);
  return sum / static_cast<double>(values.size());
}

Interval stratifiedBootstrapOptimalityGap(const std::vector<std::vector<double>>& strata, int reps, uint64_t seed,
                                          double confidence, double gamma) {
  checkStrata(strata, "optimality gap");
  std::vector<double> all;
  for (const auto& s : strata) all.insert(all.end(), s.begin(), s.end());
  const double point = optimalityGap(all, gamma);
  std::vector<double> stats;
  if (reps >= 1) {
    std::vector<std::vector<double>> gaps;
    for (const auto& s : strata) {
      gaps.emplace_back();
      for (double v : s) gaps.back().push_back(std::max(0.0, gamma - v));
    }
    IndexDraw draw(seed);
    stats.resize(static_cast<size_t>(reps));
    for (int r = 0; r < reps; ++r) {
      double sum = 0;
      for (const auto& g : gaps)
        for (size_t j = 0; j < g.size(); ++j) sum += g[draw(g.size())];
      stats[static_cast<size_t>(r)] = sum / static_cast<double>(all.size());
    }
  }
  return fromReplicates(point, stats, confidence);
}

double fractionAbove(const std::vector<double>& values, double tau) {
  if (values.empty()) throw std::invalid_argument("fraction of no values");
  size_t n = 0;
  for (double v : values) n += v > tau ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(values.size());
}

std::vector<double> profileThresholds(int n) {
  if (n < 2) throw std::invalid_argument("profile thresholds: need at least 2");
  std::vector<double> t(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) t[static_cast<size_t>(i)] = static_cast<double>(i) / static_cast<double>(n - 1);
  return t;
}

std::vector<Interval> stratifiedBootstrapProfile(const std::vector<std::vector<double>>& strata,
                                                 const std::vector<double>& taus, int reps, uint64_t seed,
                                                 double confidence) {
  checkStrata(strata, "performance profile");
  if (!std::is_sorted(taus.begin(), taus.end())) throw std::invalid_argument("performance profile: thresholds must be sorted");
  // bin(v) = number of thresholds below v, so v counts above taus[t] exactly when t < bin(v).
  std::vector<std::vector<size_t>> bins;
  size_t n = 0;
  for (const auto& s : strata) {
    bins.emplace_back();
    for (double v : s) bins.back().push_back(static_cast<size_t>(std::lower_bound(taus.begin(), taus.end(), v) - taus.begin()));
    n += s.size();
  }
  const size_t T = taus.size();
  auto above = [&](const std::vector<int64_t>& per_bin, std::vector<int64_t>& count) {
    int64_t c = 0;
    for (size_t t = T; t-- > 0;) {
      c += per_bin[t + 1];
      count[t] = c;
    }
  };
  std::vector<int64_t> per_bin(T + 1, 0), count(T);
  for (const auto& b : bins)
    for (size_t v : b) ++per_bin[v];
  above(per_bin, count);
  std::vector<Interval> out(T);
  for (size_t t = 0; t < T; ++t) out[t].point = out[t].low = out[t].high = static_cast<double>(count[t]) / static_cast<double>(n);
  if (reps < 1) return out;
  // hist[t][k]: replicates with k of the n resampled values above taus[t].
  std::vector<std::vector<int64_t>> hist(T, std::vector<int64_t>(n + 1, 0));
  IndexDraw draw(seed);
  for (int r = 0; r < reps; ++r) {
    std::fill(per_bin.begin(), per_bin.end(), 0);
    for (const auto& b : bins)
      for (size_t j = 0; j < b.size(); ++j) ++per_bin[b[draw(b.size())]];
    above(per_bin, count);
    for (size_t t = 0; t < T; ++t) ++hist[t][static_cast<size_t>(count[t])];
  }
  const double tail = tailPercent(confidence);
  for (size_t t = 0; t < T; ++t) {
    out[t].low = percentileOfCounts(hist[t], reps, static_cast<double>(n), tail);
    out[t].high = percentileOfCounts(hist[t], reps, static_cast<double>(n), 100.0 - tail);
  }
  return out;
}

}  // namespace mb::bench
