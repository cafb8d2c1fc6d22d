#include "core/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sfnn {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FormatDouble, ShortestTextThatReadsBackTheSameDouble) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(format_double(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_double(-0.0), "0");
  EXPECT_EQ(format_double(kNan), ".nan");
  EXPECT_EQ(format_double(-kInf), "-.inf");
}

TEST(FormatNumber, SignificantDigitsAsPrintfG) {
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(format_number(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_number(2.5e9, 12), "2500000000");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(kNan), "nan");  // a message shows what was given
  EXPECT_EQ(format_number(kInf), "inf");
}

TEST(FormatSignificant, IsFormatNumberWithAnEmptyCellForNan) {
  EXPECT_EQ(format_significant(1.0 / 3.0, 4), format_number(1.0 / 3.0, 4));
  EXPECT_EQ(format_significant(kNan), "");
  EXPECT_EQ(format_significant(-kInf), "-inf");
}

}  // namespace
}  // namespace sfnn
