#pragma once

// The mesh checks' text tools (world/mesh_check.h): a file's lines, their words, numbers read
// strictly, and the messages that name the file with its line or byte. Internal to world/.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sfnn::world::internal {

// The file's text split into lines, numbered from 1, without their end-of-line characters.
class Lines {
 public:
  explicit Lines(std::string_view text, std::size_t start = 0, int first_number = 1)
      : text_(text), position_(start), number_(first_number - 1) {}

  bool next(std::string_view& line) {
    if (position_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', position_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(position_, stop - position_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    position_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }
  std::size_t position() const { return position_; }

 private:
  std::string_view text_;
  std::size_t position_;
  int number_;
};

std::vector<std::string_view> split_words(std::string_view line);
// A finite real / an integer (a leading '+' allowed), the whole word or nothing.
std::optional<double> parse_real(std::string_view word);
std::optional<long long> parse_integer(std::string_view word);
// The word in quotes, cut at 40 characters.
std::string quoted(std::string_view word);

// DataError "<path>:<line>: <what>" and "<path>: byte <byte>: <what>".
[[noreturn]] void fail_at_line(const std::string& path, int line, const std::string& what);
[[noreturn]] void fail_at_byte(const std::string& path, std::size_t byte, const std::string& what);
// Fails at `line` when `count` of `what` is over `limit`.
void check_count(const std::string& path, int line, const char* what, std::uint64_t count,
                 std::uint64_t limit);
// Every word from `first` on is a finite number, else a failure at `at`.
void require_finite_numbers(const std::string& path, int at,
                            const std::vector<std::string_view>& words, std::size_t first);

}  // namespace sfnn::world::internal
