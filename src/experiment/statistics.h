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

}  // namespace sfnn::experiment
