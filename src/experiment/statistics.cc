#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sfnn::experiment {

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (position - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Summary summarise(std::vector<double> values) {
  Summary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.count = values.size();
  if (values.empty()) {
    s.mean = s.sd = s.min = s.q1 = s.median = s.q3 = s.p95 = s.max = nan;
    return s;
  }
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (const double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : nan;
  s.min = values.front();
  s.q1 = quantile_of_sorted(values, 0.25);
  s.median = quantile_of_sorted(values, 0.5);
  s.q3 = quantile_of_sorted(values, 0.75);
  s.p95 = quantile_of_sorted(values, 0.95);
  s.max = values.back();
  return s;
}

}  // namespace sfnn::experiment
