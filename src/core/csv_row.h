#pragma once

// A row of a CSV this project wrote, read back (run --resume, merge, the reports): a number must
// be the whole field, so that an edited "2x" is refused rather than read as 2, and every error
// names the row (file:line), the column and the value.

#include <cstdint>
#include <string>
#include <vector>

namespace sfnn {

class CsvRow {
 public:
  // `columns`, the header's names (which must outlive the row), name the fields in errors.
  CsvRow(std::vector<std::string> fields, const std::vector<std::string>& columns,
         std::string where);

  std::size_t size() const { return fields_.size(); }
  const std::string& text(std::size_t i) const { return fields_.at(i); }
  int integer(std::size_t i) const;
  std::uint64_t unsigned_integer(std::size_t i) const;
  double number(std::size_t i) const;  // finite
  // The finite numbers of a field joined by `by`; an empty field has none.
  std::vector<double> numbers(std::size_t i, char by) const;
  // Throws DataError: "<where>: column '<name>': expected <expected>, got "<field>"".
  [[noreturn]] void fail(std::size_t i, const std::string& expected) const;

 private:
  std::vector<std::string> fields_;
  const std::vector<std::string>& columns_;
  std::string where_;
};

}  // namespace sfnn
