#pragma once
// Aggregate statistics of success rates: the interquartile mean, its stratified-bootstrap
// confidence interval, and binomial bounds for regression checks.

#include <cstdint>
#include <vector>

namespace mb::bench {

/// scipy.stats.trim_mean(x, 0.25): sort, drop floor(0.25 n) values at each end, average the rest.
/// Throws std::invalid_argument for an empty input.
double iqm(std::vector<double> values);

/// numpy.percentile(values, q) with linear interpolation (q in [0, 100]); values need not be sorted.
double percentile(std::vector<double> values, double q);

/// A point estimate with a confidence interval.
struct Interval {
  double point = 0, low = 0, high = 0;
};

/// The IQM of all values of all strata, with the `confidence` percentile interval of a stratified
/// bootstrap: each of `reps` replicates resamples every stratum's values with replacement (same size,
/// independently per stratum; a stratum is one task's runs), flattens and takes the IQM. Uses
/// std::mt19937_64(seed) raw output, so the interval is reproducible. Throws for empty input.
Interval stratifiedBootstrapIqm(const std::vector<std::vector<double>>& strata, int reps, uint64_t seed,
                                double confidence = 0.95);

/// Largest drop of a success rate that noise explains: z times the standard error of the difference
/// of two binomial proportions (k1 of n1 and k2 of n2) under their pooled rate, plus a continuity
/// correction 0.5 (1/n1 + 1/n2).
double binomialDropBound(int k1, int n1, int k2, int n2, double z);

}  // namespace mb::bench
