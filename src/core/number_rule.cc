#include <string>

#include "core/config.h"
#include "core/format.h"

namespace sfnn {
namespace {

std::string with_unit(const std::string& base, const std::string& unit) {
  return unit.empty() ? base : base + " in " + unit;
}

}  // namespace

bool NumberRule::accepts(double value) const {
  if (!std::isfinite(value)) return false;
  if (integer && std::floor(value) != value) return false;
  if (min_exclusive ? !(value > min) : !(value >= min)) return false;
  if (max_exclusive ? !(value < max) : !(value <= max)) return false;
  return true;
}

NumberRule NumberRule::any(const std::string& unit) {
  NumberRule rule;
  rule.expected = with_unit("a number", unit);
  return rule;
}

NumberRule NumberRule::positive(const std::string& unit) {
  NumberRule rule;
  rule.expected = with_unit("a positive number", unit);
  rule.min = 0.0;
  rule.min_exclusive = true;
  return rule;
}

NumberRule NumberRule::non_negative(const std::string& unit) {
  NumberRule rule;
  rule.expected = with_unit("a number >= 0", unit);
  rule.min = 0.0;
  return rule;
}

NumberRule NumberRule::between(double lo, double hi, const std::string& unit) {
  NumberRule rule;
  rule.expected =
      with_unit("a number from " + format_number(lo, 12) + " to " + format_number(hi, 12), unit);
  rule.min = lo;
  rule.max = hi;
  return rule;
}

NumberRule NumberRule::positive_integer(const std::string& what) {
  NumberRule rule;
  rule.expected = what.empty() ? "a positive integer" : "a positive integer (" + what + ")";
  rule.min = 1.0;
  rule.integer = true;
  return rule;
}

NumberRule NumberRule::whole_between(double lo, double hi, const std::string& unit) {
  NumberRule rule = between(lo, hi);
  rule.expected = "a whole number of " + unit + " from " + format_number(lo, 12) + " to " +
                  format_number(hi, 12);
  rule.integer = true;
  return rule;
}

NumberRule NumberRule::non_negative_integer(const std::string& what) {
  NumberRule rule;
  rule.expected = what.empty() ? "an integer >= 0" : "an integer >= 0 (" + what + ")";
  rule.min = 0.0;
  rule.integer = true;
  return rule;
}

}  // namespace sfnn
