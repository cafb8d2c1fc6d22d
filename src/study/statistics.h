#pragma once

// Summary statistics of result columns.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sfnn::experiment {

struct Summary {
  std::size_t count = 0;
  // NaN when there are no values (and sd with fewer than two).
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1), as the paper's Table II
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

// The plain mean; NaN for no values.
double mean_of(const std::vector<double>& values);

// Quantiles interpolate linearly between order statistics (R's type 7, numpy's default).
Summary summarise(std::vector<double> values);

// The q-quantile (0 <= q <= 1) of sorted values, as above; NaN for none.
double quantile_of_sorted(const std::vector<double>& sorted, double q);

// The paired Wilcoxon signed-rank test of x against y (equal lengths): the differences x - y,
// zeros dropped (Wilcoxon's treatment), ranked by size with mid-ranks for ties; W+ is the sum of
// the ranks of the positive ones. The two-sided p-value is exact: the share of the 2^n sign
// assignments of those ranks whose W+ lies at least as far from its mean n(n+1)/4.
struct SignedRankTest {
  int n = 0;            // non-zero differences
  double w_plus = 0.0;  // sum of the ranks of the positive differences
  double p = 1.0;       // two-sided; 1 when every difference is zero
};
SignedRankTest wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y);

// The reports' intervals: 95 % from 4,000 resamples, whose percentile ends move by under 0.1 scan
// between seeds at 20 starts.
constexpr double kIntervalLevel = 0.95;
constexpr int kBootstrapResamples = 4000;

// A percentile bootstrap interval of the mean (Efron): `resamples` draws of n values with
// replacement from `values`, each draw's mean, and the (1 - level) / 2 and (1 + level) / 2
// quantiles of those means. Deterministic for a seed. NaN for no values.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
Interval bootstrap_mean_interval(const std::vector<double>& values, double level, int resamples,
                                 std::uint64_t seed);

// The same for values grouped in clusters (a family's scenes, each with its starts), resampled at
// both levels: each resample draws as many clusters as there are, with replacement, then within
// each drawn cluster as many of its values, with replacement, and takes the mean of every value
// drawn. The interval so covers both the spread between scenes and that between starts. One
// cluster: bootstrap_mean_interval, draw for draw. NaN for no values; empty clusters are dropped.
Interval two_level_bootstrap_mean_interval(const std::vector<std::vector<double>>& clusters,
                                           double level, int resamples, std::uint64_t seed);

// The share of the variance of values that lies between clusters: the random-intercept model
// y = mu + scene + start, its two variance components estimated by one-way ANOVA (the method of
// moments, with n0 for clusters of unequal size); the between-cluster component is clipped at 0.
// NaN for fewer than two clusters, no value left within them, or no variance at all.
double between_cluster_share(const std::vector<std::vector<double>>& clusters);

// The non-decreasing sequence nearest to `values` in weighted least squares (isotonic regression
// by pool-adjacent-violators): where a value falls below the one before, the two are pooled
// into their weighted mean, until none does. Weights must be positive.
std::vector<double> isotonic_fit(const std::vector<double>& values,
                                 const std::vector<double>& weights);

}  // namespace sfnn::experiment
