#pragma once

// The contract of an enum's name table (core/name_table.h): every value from the first to
// `last` has one name, no two names are the same, and the name reads back as the value and is
// what to_string() says.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/name_table.h"

namespace sfnn::test {

template <typename Enum, typename ToString>
void expect_two_way_names(const NameTable<Enum>& table, Enum last, ToString to_string) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(last); ++i) {
    const Enum value = static_cast<Enum>(i);
    const std::string name = name_of(table, value);
    EXPECT_NE(name, "?") << "value " << i << " has no name";
    EXPECT_TRUE(names.insert(name).second) << "'" << name << "' names two values";
    EXPECT_EQ(value_of(table, name), value) << name;
    EXPECT_EQ(std::string(to_string(value)), name);
  }
  EXPECT_EQ(table.size(), names.size()) << "the table names a value past the last";
}

}  // namespace sfnn::test
