#include "study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/random.h"

namespace sfnn::experiment {

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (position - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (const double x : values) sum += x;
  return sum / static_cast<double>(values.size());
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

SignedRankTest wilcoxon_signed_rank(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("wilcoxon_signed_rank: unequal lengths");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] != y[i]) d.push_back(x[i] - y[i]);
  }
  SignedRankTest t;
  t.n = static_cast<int>(d.size());
  if (d.empty()) return t;
  std::vector<std::size_t> order(d.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&d](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
  // Doubled mid-ranks are integers: a tie group over positions i..j (1-based) has rank (i + j) / 2.
  std::vector<int> rank2(d.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    for (std::size_t k = i; k <= j; ++k) rank2[order[k]] = static_cast<int>(i + 1 + j + 1);
    i = j + 1;
  }
  int total = 0, w2 = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    total += rank2[i];
    if (d[i] > 0) w2 += rank2[i];
  }
  t.w_plus = 0.5 * w2;
  // ways[s]: sign assignments whose doubled W+ is s.
  std::vector<double> ways(static_cast<std::size_t>(total) + 1, 0.0);
  ways[0] = 1.0;
  int reach = 0;
  for (const int r : rank2) {
    for (int s = reach; s >= 0; --s)
      ways[static_cast<std::size_t>(s + r)] += ways[static_cast<std::size_t>(s)];
    reach += r;
  }
  const double all = std::pow(2.0, static_cast<double>(d.size()));
  const double distance = std::abs(2.0 * w2 - total);  // doubled, so both sides are integers
  double tail = 0.0;
  for (int s = 0; s <= total; ++s) {
    if (std::abs(2.0 * s - total) >= distance - 1e-9) tail += ways[static_cast<std::size_t>(s)];
  }
  t.p = std::min(1.0, tail / all);
  return t;
}

namespace {

// The (1 - level) / 2 and (1 + level) / 2 quantiles of the resampled means.
Interval percentile_interval(std::vector<double> means, double level) {
  std::sort(means.begin(), means.end());
  return {quantile_of_sorted(means, (1.0 - level) / 2.0),
          quantile_of_sorted(means, (1.0 + level) / 2.0)};
}

}  // namespace

Interval bootstrap_mean_interval(const std::vector<double>& values, double level, int resamples,
                                 std::uint64_t seed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty() || resamples < 1) return {nan, nan};
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  const std::size_t n = values.size();
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += values[rng.uniform_index(n)];
    mean = sum / static_cast<double>(n);
  }
  return percentile_interval(std::move(means), level);
}

Interval two_level_bootstrap_mean_interval(const std::vector<std::vector<double>>& clusters,
                                           double level, int resamples, std::uint64_t seed) {
  std::vector<const std::vector<double>*> kept;
  for (const auto& c : clusters) {
    if (!c.empty()) kept.push_back(&c);
  }
  if (kept.size() == 1) return bootstrap_mean_interval(*kept.front(), level, resamples, seed);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (kept.empty() || resamples < 1) return {nan, nan};
  Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& mean : means) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const std::vector<double>& cluster = *kept[rng.uniform_index(kept.size())];
      for (std::size_t j = 0; j < cluster.size(); ++j) {
        sum += cluster[rng.uniform_index(cluster.size())];
      }
      count += cluster.size();
    }
    mean = sum / static_cast<double>(count);
  }
  return percentile_interval(std::move(means), level);
}

double between_cluster_share(const std::vector<std::vector<double>>& clusters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double total = 0.0, sum_sq_sizes = 0.0;
  std::size_t n = 0, k = 0;
  for (const auto& c : clusters) {
    if (c.empty()) continue;
    ++k;
    n += c.size();
    sum_sq_sizes += static_cast<double>(c.size() * c.size());
    for (const double v : c) total += v;
  }
  if (k < 2 || n <= k) return nan;
  const double grand = total / static_cast<double>(n);
  double between = 0.0, within = 0.0;
  for (const auto& c : clusters) {
    if (c.empty()) continue;
    const double m = mean_of(c);
    between += static_cast<double>(c.size()) * (m - grand) * (m - grand);
    for (const double v : c) within += (v - m) * (v - m);
  }
  const double ms_between = between / static_cast<double>(k - 1);
  const double ms_within = within / static_cast<double>(n - k);
  const double n0 =
      (static_cast<double>(n) - sum_sq_sizes / static_cast<double>(n)) / static_cast<double>(k - 1);
  const double var_between = std::max(0.0, (ms_between - ms_within) / n0);
  const double var_total = var_between + ms_within;
  return var_total > 0.0 ? var_between / var_total : nan;
}

std::vector<double> isotonic_fit(const std::vector<double>& values,
                                 const std::vector<double>& weights) {
  if (values.size() != weights.size()) throw std::invalid_argument("isotonic_fit: sizes differ");
  struct Block {
    double mean, weight;
    std::size_t count;
  };
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(weights[i] > 0.0)) throw std::invalid_argument("isotonic_fit: a weight not above 0");
    blocks.push_back({values[i], weights[i], 1});
    while (blocks.size() > 1 && blocks[blocks.size() - 2].mean > blocks.back().mean) {
      const Block last = blocks.back();
      blocks.pop_back();
      Block& before = blocks.back();
      const double weight = before.weight + last.weight;
      before.mean = (before.mean * before.weight + last.mean * last.weight) / weight;
      before.weight = weight;
      before.count += last.count;
    }
  }
  std::vector<double> fit;
  for (const Block& b : blocks) fit.insert(fit.end(), b.count, b.mean);
  return fit;
}

}  // namespace sfnn::experiment
