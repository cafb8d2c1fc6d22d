#include "experiment/statistics.h"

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

}  // namespace
}  // namespace sfnn::experiment
