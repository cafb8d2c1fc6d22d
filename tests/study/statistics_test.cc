#include "study/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sfnn::experiment {
namespace {

TEST(Statistics, SummaryOfKnownValues) {
  // 1..10: mean 5.5, sample SD sqrt(82.5 / 9), quartiles by linear interpolation (type 7).
  std::vector<double> values;
  for (int i = 10; i >= 1; --i) values.push_back(i);
  const Summary s = summarise(values);
  EXPECT_EQ(s.count, 10u);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_NEAR(s.sd, std::sqrt(82.5 / 9.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.p95, 9.55);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
}

TEST(Statistics, EmptyAndSingleValues) {
  const Summary none = summarise({});
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.median));
  const Summary one = summarise({4.0});
  EXPECT_DOUBLE_EQ(one.mean, 4.0);
  EXPECT_DOUBLE_EQ(one.median, 4.0);
  EXPECT_TRUE(std::isnan(one.sd));
}

TEST(Statistics, WilcoxonSignedRankExactPValues) {
  // Five positive differences: W+ = 15, the most extreme of 32 assignments on either side.
  const SignedRankTest all = wilcoxon_signed_rank({2, 4, 6, 8, 10}, {1, 2, 3, 4, 5});
  EXPECT_EQ(all.n, 5);
  EXPECT_DOUBLE_EQ(all.w_plus, 15.0);
  EXPECT_DOUBLE_EQ(all.p, 2.0 / 32.0);
  // Differences +1, -2, +3, +4: W+ = 8 of 10, |8 - 5| = 3; sums at least that far from 5:
  // 0, 1, 2, 8, 9, 10 -> (1 + 1 + 1 + 1 + 1 + 1) of 16 assignments.
  const SignedRankTest mixed = wilcoxon_signed_rank({1, 0, 3, 4}, {0, 2, 0, 0});
  EXPECT_DOUBLE_EQ(mixed.w_plus, 8.0);
  EXPECT_DOUBLE_EQ(mixed.p, 6.0 / 16.0);
  // Zeros are dropped; ties share their mid-rank: |d| = 1, 1, 2 -> ranks 1.5, 1.5, 3.
  const SignedRankTest tied = wilcoxon_signed_rank({5, 1, 2, 7}, {5, 0, 3, 5});
  EXPECT_EQ(tied.n, 3);
  EXPECT_DOUBLE_EQ(tied.w_plus, 1.5 + 3.0);
  // Assignments of {1.5, 1.5, 3}: W+ in {0, 1.5, 1.5, 3, 3, 4.5, 4.5, 6}, mean 3; |4.5 - 3| = 1.5
  // is reached by 0, 1.5, 1.5, 4.5, 4.5, 6: 6 of 8.
  EXPECT_DOUBLE_EQ(tied.p, 6.0 / 8.0);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, 2}, {1, 2}).p, 1.0);
  EXPECT_THROW(wilcoxon_signed_rank({1}, {1, 2}), std::invalid_argument);
}

// The bootstrap of a mean: a constant has a zero-width interval; a fair coin's mean over 100
// tosses has its 95 % interval near 0.5 -+ 1.96 * 0.05, inside [0, 1]; the same seed, the same
// interval.
TEST(Statistics, BootstrapIntervalOfAMean) {
  const Interval constant = bootstrap_mean_interval({4, 4, 4}, 0.95, 1000, 1);
  EXPECT_DOUBLE_EQ(constant.lo, 4.0);
  EXPECT_DOUBLE_EQ(constant.hi, 4.0);
  std::vector<double> coin;
  for (int i = 0; i < 100; ++i) coin.push_back(i % 2);
  const Interval half = bootstrap_mean_interval(coin, 0.95, 4000, 7);
  EXPECT_NEAR(half.lo, 0.402, 0.02);
  EXPECT_NEAR(half.hi, 0.598, 0.02);
  const Interval again = bootstrap_mean_interval(coin, 0.95, 4000, 7);
  EXPECT_EQ(half.lo, again.lo);
  EXPECT_EQ(half.hi, again.hi);
  EXPECT_TRUE(std::isnan(bootstrap_mean_interval({}, 0.95, 100, 1).lo));
}

// Two scenes, each the same value at every start: the scene is all the spread. The two-level
// interval resamples the scenes (means 0, 0.5 or 1 with chances 1/4, 1/2, 1/4), so it spans [0, 1];
// the one-level interval of the six values pooled treats them as six independent starts and is
// narrower. One scene is the one-level bootstrap, draw for draw.
TEST(Statistics, TwoLevelBootstrapResamplesScenesThenStarts) {
  const std::vector<std::vector<double>> apart = {{0, 0, 0}, {1, 1, 1}};
  const Interval two = two_level_bootstrap_mean_interval(apart, 0.95, 4000, 3);
  EXPECT_DOUBLE_EQ(two.lo, 0.0);
  EXPECT_DOUBLE_EQ(two.hi, 1.0);
  const Interval pooled = bootstrap_mean_interval({0, 0, 0, 1, 1, 1}, 0.95, 4000, 3);
  EXPECT_GT(pooled.lo, 0.0);
  EXPECT_LT(pooled.hi, 1.0);
  const std::vector<double> one = {2, 4, 6, 9};
  const Interval alone = two_level_bootstrap_mean_interval({one, {}}, 0.95, 4000, 5);
  const Interval plain = bootstrap_mean_interval(one, 0.95, 4000, 5);
  EXPECT_EQ(alone.lo, plain.lo);
  EXPECT_EQ(alone.hi, plain.hi);
  const Interval constant = two_level_bootstrap_mean_interval({{4, 4}, {4}}, 0.95, 100, 1);
  EXPECT_DOUBLE_EQ(constant.lo, 4.0);
  EXPECT_DOUBLE_EQ(constant.hi, 4.0);
  EXPECT_TRUE(std::isnan(two_level_bootstrap_mean_interval({}, 0.95, 100, 1).lo));
}

// The random-intercept model's between-scene share by one-way ANOVA, worked by hand:
// {1, 3} and {5, 7}: grand mean 4, MSB = 2 (2^2 + 2^2) / 1 = 16, MSW = 4 / 2 = 2, n0 = 2, so the
// scene variance is (16 - 2) / 2 = 7 and its share 7 / (7 + 2).
TEST(Statistics, BetweenSceneShareOfTheVariance) {
  EXPECT_DOUBLE_EQ(between_cluster_share({{1, 3}, {5, 7}}), 7.0 / 9.0);
  EXPECT_DOUBLE_EQ(between_cluster_share({{0, 0, 0}, {1, 1, 1}}), 1.0);
  EXPECT_DOUBLE_EQ(between_cluster_share({{0, 1}, {1, 0}}), 0.0);  // the same scenes
  // Scene means closer than the starts' spread allows: the estimate is clipped at 0.
  EXPECT_DOUBLE_EQ(between_cluster_share({{0, 10}, {1, 9}, {0, 10}}), 0.0);
  EXPECT_TRUE(std::isnan(between_cluster_share({{1, 2, 3}})));       // one scene
  EXPECT_TRUE(std::isnan(between_cluster_share({{1}, {2}})));        // nothing within
  EXPECT_TRUE(std::isnan(between_cluster_share({{5, 5}, {5, 5}})));  // no variance
}

// Pool-adjacent-violators: a fall is pooled with what came before into their weighted mean.
TEST(Statistics, IsotonicFit) {
  EXPECT_EQ(isotonic_fit({1, 3, 2, 4}, {1, 1, 1, 1}), (std::vector<double>{1, 2.5, 2.5, 4}));
  EXPECT_EQ(isotonic_fit({1, 3, 2, 4}, {1, 3, 1, 1}), (std::vector<double>{1, 2.75, 2.75, 4}));
  // A fall that reaches back over two values pools all three.
  EXPECT_EQ(isotonic_fit({2, 3, 1}, {1, 1, 1}), (std::vector<double>{2, 2, 2}));
  EXPECT_EQ(isotonic_fit({5, 6, 7}, {1, 1, 1}), (std::vector<double>{5, 6, 7}));
  EXPECT_THROW(isotonic_fit({1}, {0}), std::invalid_argument);
}

}  // namespace
}  // namespace sfnn::experiment
