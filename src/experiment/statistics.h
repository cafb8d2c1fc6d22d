#pragma once

// Summary statistics of result columns.

#include <cstddef>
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

}  // namespace sfnn::experiment
