#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sfnn {

// The names of an enum's values, both ways: the one table its reader, writer and messages use.
template <typename Enum>
using NameTable = std::vector<std::pair<std::string, Enum>>;

// The value's name, or "?" for a value the table lacks.
template <typename Enum>
const std::string& name_of(const NameTable<Enum>& table, Enum value) {
  for (const auto& [name, v] : table) {
    if (v == value) return name;
  }
  static const std::string kUnknown = "?";
  return kUnknown;
}

// The value of that name, or none.
template <typename Enum>
std::optional<Enum> value_of(const NameTable<Enum>& table, const std::string& name) {
  for (const auto& [n, v] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

template <typename Enum>
std::vector<std::string> names_of(const NameTable<Enum>& table) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.push_back(entry.first);
  return names;
}

// "a, b, c": the names, for messages.
template <typename Enum>
std::string joined_names(const NameTable<Enum>& table) {
  std::string text;
  for (const auto& entry : table) text += (text.empty() ? "" : ", ") + entry.first;
  return text;
}

}  // namespace sfnn
