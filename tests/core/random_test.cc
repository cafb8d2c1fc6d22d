#include "core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace sfnn {
namespace {

TEST(Random, SplitMix64MatchesReferenceOutput) {
  // First outputs of the reference splitmix64.c for state 0.
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(Random, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Random, DerivedSeedsDependOnEveryPart) {
  const auto s = derive_seed(1, {"girder_b", "start3", "SFNN"});
  EXPECT_EQ(s, derive_seed(1, {"girder_b", "start3", "SFNN"}));
  EXPECT_NE(s, derive_seed(2, {"girder_b", "start3", "SFNN"}));
  EXPECT_NE(s, derive_seed(1, {"girder_b", "start4", "SFNN"}));
  EXPECT_NE(s, derive_seed(1, {"girder_bstart3", "SFNN"}));
  EXPECT_NE(derive_seed(7, 0), derive_seed(7, 1));
}

TEST(Random, UniformMomentsAndRange) {
  Rng rng(1);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard error of the mean is 0.29 / sqrt(n) = 6.5e-4.
  EXPECT_NEAR(mean, 0.5, 4e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 2e-3);
}

TEST(Random, UniformIndexIsUnbiased) {
  Rng rng(5);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[rng.uniform_index(7)];
  for (const int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));
}

TEST(Random, NormalMoments) {
  Rng rng(9);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.08);  // kurtosis of a Gaussian
}

}  // namespace
}  // namespace sfnn
