#include "core/name_table.h"

#include <gtest/gtest.h>

namespace sfnn {
namespace {

enum class Colour { kRed, kGreen, kBlue };
const NameTable<Colour> kColours = {{"red", Colour::kRed}, {"green", Colour::kGreen}};

TEST(NameTable, BothWaysAndForMessages) {
  EXPECT_EQ(name_of(kColours, Colour::kGreen), "green");
  EXPECT_EQ(name_of(kColours, Colour::kBlue), "?");  // not in the table
  EXPECT_EQ(value_of(kColours, "red"), Colour::kRed);
  EXPECT_EQ(value_of(kColours, "Red"), std::nullopt);
  EXPECT_EQ(names_of(kColours), (std::vector<std::string>{"red", "green"}));
  EXPECT_EQ(joined_names(kColours), "red, green");
}

}  // namespace
}  // namespace sfnn
