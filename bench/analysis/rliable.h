#pragma once
// The aggregate statistics of rliable (Agarwal et al. 2021, "Deep RL at the edge of the statistical
// precipice") beside the IQM of stats.h: probability of improvement, optimality gap and the run-score
// distribution (performance profile), each with a stratified-bootstrap percentile interval.
//
// A stratum is one task's runs (in `bench report`: one (task, number of demonstrations) pair). Every
// bootstrap replicate resamples each stratum's runs with replacement, same size, independently per
// stratum and per method. Indices come from std::mt19937_64(seed) raw output, two per 64-bit output
// (its low and high 32 bits, each mapped to [0, n) by a multiply-shift), so results are reproducible
// for a seed.

#include "bench/analysis/stats.h"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace mb::bench {

/// rliable's probability_of_improvement: the mean over strata m of
/// P(X_m > Y_m) = (1 / (N K)) sum_i sum_j S(x_mi, y_mj), S = 1 if x > y, 1/2 if equal, 0 otherwise
/// (the Mann-Whitney U statistic over N K). `x[m]` and `y[m]` are the runs of X and Y on stratum m;
/// both must have the same number of strata, each non-empty. Throws std::invalid_argument otherwise.
double probabilityOfImprovement(const std::vector<std::vector<double>>& x, const std::vector<std::vector<double>>& y);

/// probabilityOfImprovement with the `confidence` percentile interval of `reps` stratified-bootstrap
/// replicates (X's and Y's runs resampled independently within every stratum). reps < 1: the interval
/// is the point.
Interval stratifiedBootstrapImprovement(const std::vector<std::vector<double>>& x,
                                        const std::vector<std::vector<double>>& y, int reps, uint64_t seed,
                                        double confidence = 0.95);

/// P(X > Y) for several pairs of methods that share one bootstrap: `methods[k][m]` holds method k's runs
/// on stratum m (empty: k has no runs there). Pair (a, b) is compared on the strata where both have runs.
struct PairImprovement {
  std::size_t x = 0, y = 0;   ///< indices into `methods`
  std::size_t strata = 0;     ///< strata both have runs on; 0: not compared (p is then 0.5 [0.5, 0.5])
  Interval p;            ///< P(methods[x] > methods[y])
};
/// Each replicate resamples every method's every stratum once and evaluates all pairs on it, so the
/// cost per replicate is the sum over pairs and shared strata of N K plus one draw per run.
std::vector<PairImprovement> stratifiedBootstrapImprovements(const std::vector<std::vector<std::vector<double>>>& methods,
                                                             const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                                             int reps, uint64_t seed, double confidence = 0.95);

/// rliable's aggregate_optimality_gap: gamma - mean(min(x, gamma)) = mean(max(0, gamma - x)) over all
/// values. Throws for an empty input.
double optimalityGap(const std::vector<double>& values, double gamma = 1.0);

/// optimalityGap of all values of all strata with its stratified-bootstrap percentile interval.
Interval stratifiedBootstrapOptimalityGap(const std::vector<std::vector<double>>& strata, int reps, uint64_t seed,
                                          double confidence = 0.95, double gamma = 1.0);

/// rliable's run-score distribution at one threshold: the fraction of values strictly above tau.
double fractionAbove(const std::vector<double>& values, double tau);

/// The thresholds of `bench report`'s performance profiles: i / (n - 1) for i = 0 .. n - 1 (n >= 2).
std::vector<double> profileThresholds(int n = 101);

/// fractionAbove(all values of all strata, tau) for every tau, each with the percentile interval of
/// the same `reps` stratified-bootstrap replicates (a pointwise band). Throws for empty input.
std::vector<Interval> stratifiedBootstrapProfile(const std::vector<std::vector<double>>& strata,
                                                 const std::vector<double>& taus, int reps, uint64_t seed,
                                                 double confidence = 0.95);

}  // namespace mb::bench
