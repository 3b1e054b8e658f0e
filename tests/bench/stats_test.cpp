// IQM (scipy trim_mean(x, 0.25) semantics), percentiles, the stratified bootstrap and the binomial
// drop bound against hand-computed values; rliable's probability of improvement, optimality gap and
// run-score distribution (bench/analysis/rliable.h) likewise.

#include "bench/analysis/rliable.h"
#include "bench/analysis/stats.h"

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

TEST(Rliable, ProbabilityOfImprovementByHand) {
  // One stratum, X = {0.5, 0.9}, Y = {0.1, 0.5, 0.7}: 0.5 beats 0.1, ties 0.5 (1/2), loses to 0.7;
  // 0.9 beats all three -> (1 + 0.5 + 0 + 3) / 6 = 0.75.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement({{0.5, 0.9}}, {{0.1, 0.5, 0.7}}), 0.75);
  // A second stratum where both always score 1 (all ties: 0.5): the mean over strata is 0.625.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement({{0.5, 0.9}, {1.0}}, {{0.1, 0.5, 0.7}, {1.0, 1.0}}), 0.625);
  // Ties count one half.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement({{0.3, 0.3}}, {{0.3}}), 0.5);
  // Identical distributions give 0.5, and P(X > Y) + P(Y > X) = 1.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement({{0.2, 0.4, 0.6}, {0.0, 1.0}}, {{0.2, 0.4, 0.6}, {0.0, 1.0}}), 0.5);
  const std::vector<std::vector<double>> x{{0.1, 0.8}, {0.5}}, y{{0.3, 0.3, 0.9}, {0.2, 0.5}};
  EXPECT_DOUBLE_EQ(probabilityOfImprovement(x, y) + probabilityOfImprovement(y, x), 1.0);
  // Strata must line up and be non-empty.
  EXPECT_THROW(probabilityOfImprovement({{0.1}}, {{0.1}, {0.2}}), std::invalid_argument);
  EXPECT_THROW(probabilityOfImprovement({{}}, {{0.1}}), std::invalid_argument);
}

TEST(Rliable, ProbabilityOfImprovementBootstrap) {
  // X always better on every stratum: every replicate is 1, so 1 [1, 1].
  const Interval always = stratifiedBootstrapImprovement({{0.8, 0.9}, {0.6}}, {{0.1, 0.2}, {0.5, 0.3}}, 5000, 7);
  EXPECT_DOUBLE_EQ(always.point, 1.0);
  EXPECT_DOUBLE_EQ(always.low, 1.0);
  EXPECT_DOUBLE_EQ(always.high, 1.0);
  // X = {0, 1} against Y = {0.5}: X resamples to {0,0} (P = 0, prob 1/4), {0,1} (1/2, prob 1/2) or
  // {1,1} (1, prob 1/4): the 2.5th percentile is 0 and the 97.5th is 1, the point 0.5.
  const Interval spread = stratifiedBootstrapImprovement({{0.0, 1.0}}, {{0.5}}, 20000, 3);
  EXPECT_DOUBLE_EQ(spread.point, 0.5);
  EXPECT_DOUBLE_EQ(spread.low, 0.0);
  EXPECT_DOUBLE_EQ(spread.high, 1.0);
  // Identical distributions: the point is 0.5 and the interval holds it.
  const Interval same = stratifiedBootstrapImprovement({{0.2, 0.4, 0.6, 0.8}}, {{0.2, 0.4, 0.6, 0.8}}, 5000, 1);
  EXPECT_DOUBLE_EQ(same.point, 0.5);
  EXPECT_LT(same.low, 0.5);
  EXPECT_GT(same.high, 0.5);
  // Reproducible for a seed; reps 0 gives the point alone.
  const Interval again = stratifiedBootstrapImprovement({{0.2, 0.4, 0.6, 0.8}}, {{0.2, 0.4, 0.6, 0.8}}, 5000, 1);
  EXPECT_EQ(again.low, same.low);
  EXPECT_EQ(again.high, same.high);
  const Interval none = stratifiedBootstrapImprovement({{0.0, 1.0}}, {{0.5}}, 0, 3);
  EXPECT_EQ(none.low, 0.5);
  EXPECT_EQ(none.high, 0.5);
}

TEST(Rliable, PairsCompareOnSharedStrataOnly) {
  // Method 0 ran strata 0 and 1, method 1 strata 1 and 2, method 2 stratum 2 only.
  const std::vector<std::vector<std::vector<double>>> m{
      {{0.9, 0.8}, {0.7}, {}},
      {{}, {0.1, 0.2}, {0.5}},
      {{}, {}, {0.5, 0.5}},
  };
  const auto r = stratifiedBootstrapImprovements(m, {{0, 1}, {0, 2}, {1, 2}}, 2000, 4);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].strata, 1u);  // stratum 1: 0.7 beats 0.1 and 0.2
  EXPECT_DOUBLE_EQ(r[0].p.point, 1.0);
  EXPECT_DOUBLE_EQ(r[0].p.low, 1.0);
  EXPECT_EQ(r[1].strata, 0u);  // nothing shared
  EXPECT_EQ(r[2].strata, 1u);  // stratum 2: all ties
  EXPECT_DOUBLE_EQ(r[2].p.point, 0.5);
  EXPECT_DOUBLE_EQ(r[2].p.low, 0.5);
  EXPECT_DOUBLE_EQ(r[2].p.high, 0.5);
}

TEST(Rliable, OptimalityGapByHand) {
  // gaps 0, 0.5, 0.8, 0.1 (a score above gamma counts 0) -> 0.35.
  EXPECT_DOUBLE_EQ(optimalityGap({1.0, 0.5, 0.2, 0.9}), 0.35);
  EXPECT_NEAR(optimalityGap({1.2, 0.5}), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(optimalityGap({0.5, 0.5}, 0.6), 0.1 + 0 * 0.5);
  EXPECT_THROW(optimalityGap({}), std::invalid_argument);
  // Strata {0, 1} and {1}: gaps {1, 0} and {0}; replicates 2/3 (1/4), 1/3 (1/2), 0 (1/4).
  const Interval iv = stratifiedBootstrapOptimalityGap({{0.0, 1.0}, {1.0}}, 20000, 2);
  EXPECT_NEAR(iv.point, 1.0 / 3, 1e-15);
  EXPECT_DOUBLE_EQ(iv.low, 0.0);
  EXPECT_NEAR(iv.high, 2.0 / 3, 1e-15);
  // Every run perfect: 0 [0, 0].
  const Interval perfect = stratifiedBootstrapOptimalityGap({{1.0, 1.0}, {1.0}}, 1000, 2);
  EXPECT_EQ(perfect.point, 0.0);
  EXPECT_EQ(perfect.low, 0.0);
  EXPECT_EQ(perfect.high, 0.0);
}

TEST(Rliable, PerformanceProfileByHand) {
  // Strictly above tau: 0 never counts at tau 0, 0.3 not at tau 0.3, and nothing at tau 1.
  const std::vector<double> v{0.0, 0.3, 0.5, 1.0};
  EXPECT_DOUBLE_EQ(fractionAbove(v, 0.0), 0.75);
  EXPECT_DOUBLE_EQ(fractionAbove(v, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(fractionAbove(v, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(fractionAbove(v, 0.99), 0.25);
  EXPECT_DOUBLE_EQ(fractionAbove(v, 1.0), 0.0);
  const auto taus = profileThresholds(101);
  ASSERT_EQ(taus.size(), 101u);
  EXPECT_EQ(taus[30], 3.0 / 10);  // the same double as a 3 of 10 success rate
  EXPECT_EQ(taus.back(), 1.0);
  // One run per stratum: no variation, the band is the curve.
  const auto flat = stratifiedBootstrapProfile({{0.0}, {0.3}, {0.5}, {1.0}}, taus, 500, 1);
  EXPECT_DOUBLE_EQ(flat[0].point, 0.75);
  EXPECT_DOUBLE_EQ(flat[30].point, 0.5);
  EXPECT_DOUBLE_EQ(flat[31].point, 0.5);
  EXPECT_DOUBLE_EQ(flat[50].point, 0.25);  // 0.5 is not above 0.5
  EXPECT_DOUBLE_EQ(flat[100].point, 0.0);
  for (const auto& p : flat) {
    EXPECT_EQ(p.low, p.point);
    EXPECT_EQ(p.high, p.point);
  }
  // {0, 1} in one stratum: at tau 0.5 the replicates are 0, 1/2, 1 -> 0.5 [0, 1].
  const auto spread = stratifiedBootstrapProfile({{0.0, 1.0}}, taus, 20000, 3);
  EXPECT_DOUBLE_EQ(spread[50].point, 0.5);
  EXPECT_DOUBLE_EQ(spread[50].low, 0.0);
  EXPECT_DOUBLE_EQ(spread[50].high, 1.0);
}

TEST(Rliable, BootstrapsAgreeWhereTheyComputeTheSameReplicates) {
  // With equal-size strata, P(X > Y) against one run of 0.5 per stratum is the fraction of X's runs
  // above 0.5, and 1 - (optimality gap of the 0/1 indicators of being above) is that fraction too; the three
  // bootstraps draw the same indices from one seed, so their intervals agree (percentiles of 999
  // replicates interpolate between order statistics, which checks the profile's counted percentiles).
  const std::vector<std::vector<double>> x{{0.1, 0.6, 0.7, 0.2}, {0.9, 0.4, 0.8, 0.3}, {0.55, 0.2, 0.1, 0.6}};
  const std::vector<std::vector<double>> y{{0.5}, {0.5}, {0.5}};
  std::vector<std::vector<double>> above;  // 1 where a run is above 0.5: its gap is 1 - the fraction
  for (const auto& s : x) {
    above.emplace_back();
    for (double v : s) above.back().push_back(v > 0.5 ? 1.0 : 0.0);
  }
  for (int reps : {999, 1000}) {
    const Interval p = stratifiedBootstrapImprovement(x, y, reps, 11);
    const Interval g = stratifiedBootstrapOptimalityGap(above, reps, 11);
    const auto prof = stratifiedBootstrapProfile(x, {0.5}, reps, 11);
    EXPECT_NEAR(p.point, 0.5, 1e-12);
    EXPECT_NEAR(prof[0].point, 0.5, 1e-12);
    EXPECT_NEAR(prof[0].low, p.low, 1e-12);
    EXPECT_NEAR(prof[0].high, p.high, 1e-12);
    EXPECT_NEAR(prof[0].low, 1 - g.high, 1e-12);
    EXPECT_NEAR(prof[0].high, 1 - g.low, 1e-12);
    EXPECT_LT(p.low, p.point);
    EXPECT_GT(p.high, p.point);
  }
}
