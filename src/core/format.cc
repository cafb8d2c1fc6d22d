#include "core/format.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sfnn {

std::string format_double(double value) {
  if (value == 0.0) return "0";  // also folds -0 into 0
  if (!std::isfinite(value)) return std::isnan(value) ? ".nan" : (value > 0 ? ".inf" : "-.inf");
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string format_number(double value, int digits) {
  if (value == 0.0) return "0";  // also folds -0 into 0
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

std::string format_significant(double value, int digits) {
  return std::isnan(value) ? "" : format_number(value, digits);
}

std::string format_fixed(double value, int digits) {
  if (std::isnan(value)) return "";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string result;
  for (const auto& item : items) {
    if (!result.empty()) result += ", ";
    result += item;
  }
  return result;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, by)) parts.push_back(part);
  if (!text.empty() && text.back() == by) parts.emplace_back();
  return parts;
}

}  // namespace sfnn
