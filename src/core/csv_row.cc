#include "core/csv_row.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/format.h"

namespace sfnn {
namespace {

template <typename T>
bool whole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && stop == end && !text.empty();
}

}  // namespace

CsvRow::CsvRow(std::vector<std::string> fields, const std::vector<std::string>& columns,
               std::string where)
    : fields_(std::move(fields)), columns_(columns), where_(std::move(where)) {}

int CsvRow::integer(std::size_t i) const {
  int value = 0;
  if (!whole(text(i), value)) fail(i, "an integer");
  return value;
}

std::uint64_t CsvRow::unsigned_integer(std::size_t i) const {
  std::uint64_t value = 0;
  if (!whole(text(i), value)) fail(i, "an integer from 0 to 2^64 - 1");
  return value;
}

double CsvRow::number(std::size_t i) const {
  double value = 0.0;
  if (!whole(text(i), value) || !std::isfinite(value)) fail(i, "a finite number");
  return value;
}

std::vector<double> CsvRow::numbers(std::size_t i, char by) const {
  std::vector<double> values;
  if (text(i).empty()) return values;
  for (const std::string& part : split(text(i), by)) {
    double value = 0.0;
    if (!whole(part, value) || !std::isfinite(value)) {
      fail(i, std::string("finite numbers joined by '") + by + "'");
    }
    values.push_back(value);
  }
  return values;
}

void CsvRow::fail(std::size_t i, const std::string& expected) const {
  const std::string name = i < columns_.size() ? columns_[i] : "#" + std::to_string(i + 1);
  throw DataError(where_ + ": column '" + name + "': expected " + expected + ", got \"" + text(i) +
                  "\"");
}

}  // namespace sfnn
