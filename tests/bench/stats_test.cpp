// IQM (scipy trim_mean(x, 0.25) semantics), percentiles, the stratified bootstrap and the binomial
// drop bound against hand-computed values.

#include "bench/support/stats.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace mb::bench;

TEST(Stats, IqmMatchesTrimMean) {
  // n = 8: floor(2) values cut at each end -> mean(3, 4, 5, 6).
  EXPECT_DOUBLE_EQ(iqm({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);
  // n = 5: floor(1.25) = 1 cut at each end -> mean(0.1, 0.5, 0.9).
  EXPECT_DOUBLE_EQ(iqm({1.0, 0.0, 0.5, 0.9, 0.1}), 0.5);
  // n = 3: nothing cut -> plain mean; n = 1 -> the value.
  EXPECT_DOUBLE_EQ(iqm({0.0, 0.3, 0.9}), 0.4);
  EXPECT_DOUBLE_EQ(iqm({0.25}), 0.25);
  // n = 7: floor(1.75) = 1 -> mean of the middle five.
  EXPECT_DOUBLE_EQ(iqm({0, 10, 20, 30, 40, 50, 1000}), 30.0);
  EXPECT_THROW(iqm({}), std::invalid_argument);
}

TEST(Stats, PercentileInterpolatesLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], 25) = 1.75, 50 -> 2.5, 100 -> 4.
  EXPECT_DOUBLE_EQ(percentile({4, 3, 2, 1}, 25), 1.75);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 50), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 100), 4.0);
}

TEST(Stats, StratifiedBootstrapHandCase) {
  // Task A has runs {0, 1}, task B has {0.5}. B never changes; A resamples to {0,0} (1/4),
  // {0,1} (1/2), {1,1} (1/4). Three values, nothing trimmed: IQM 1/6, 1/2 or 5/6.
  // The 2.5th percentile is therefore 1/6 and the 97.5th 5/6; the point estimate is 1/2.
  const Interval iv = stratifiedBootstrapIqm({{0.0, 1.0}, {0.5}}, 20000, 3);
  EXPECT_DOUBLE_EQ(iv.point, 0.5);
  EXPECT_NEAR(iv.low, 1.0 / 6, 1e-12);
  EXPECT_NEAR(iv.high, 5.0 / 6, 1e-12);
  // Strata of one run each cannot vary: the interval collapses onto the point.
  const Interval one = stratifiedBootstrapIqm({{0.2}, {0.4}, {0.9}}, 1000, 1);
  EXPECT_DOUBLE_EQ(one.low, one.point);
  EXPECT_DOUBLE_EQ(one.high, one.point);
  // Resampling is within strata: pooling the same values differently gives a wider interval.
  const Interval strat = stratifiedBootstrapIqm({{0.0, 0.0}, {1.0, 1.0}}, 2000, 5);
  EXPECT_DOUBLE_EQ(strat.low, 0.5);
  EXPECT_DOUBLE_EQ(strat.high, 0.5);
  const Interval pooled = stratifiedBootstrapIqm({{0.0, 0.0, 1.0, 1.0}}, 2000, 5);
  EXPECT_LT(pooled.low, 0.5);
  EXPECT_GT(pooled.high, 0.5);
  // Reproducible for a seed.
  const Interval again = stratifiedBootstrapIqm({{0.0, 0.0, 1.0, 1.0}}, 2000, 5);
  EXPECT_EQ(again.low, pooled.low);
  EXPECT_EQ(again.high, pooled.high);
}

TEST(Stats, BinomialDropBoundByHand) {
  // 10/10 vs 9/10: pooled p = 0.95, se = sqrt(0.95 * 0.05 * 0.2) = 0.0974679, z = 2,
  // plus continuity 0.5 * 0.2 = 0.1 -> 0.2949359.
  EXPECT_NEAR(binomialDropBound(10, 10, 9, 10, 2.0), 2 * std::sqrt(0.95 * 0.05 * 0.2) + 0.1, 1e-12);
  EXPECT_NEAR(binomialDropBound(10, 10, 9, 10, 2.0), 0.2949359, 1e-6);
  EXPECT_THROW(binomialDropBound(1, 0, 1, 1, 2.0), std::invalid_argument);
}
