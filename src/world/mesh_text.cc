#include "world/internal_mesh_text.h"

#include <charconv>
#include <cmath>

#include "core/error.h"

namespace sfnn::world::internal {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<double> parse_real(std::string_view word) {
  double value = 0;
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view word) {
  long long value = 0;
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  const auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::string quoted(std::string_view word) {
  constexpr std::size_t kShown = 40;
  return "'" + std::string(word.substr(0, kShown)) + (word.size() > kShown ? "...'" : "'");
}

[[noreturn]] void fail_at_line(const std::string& path, int line, const std::string& what) {
  throw DataError(path + ":" + std::to_string(line) + ": " + what);
}

void check_count(const std::string& path, int line, const char* what, std::uint64_t count,
                 std::uint64_t limit) {
  if (count > limit) {
    fail_at_line(path, line,
                 std::string(what) + " count " + std::to_string(count) + " is over the limit of " +
                     std::to_string(limit));
  }
}

[[noreturn]] void fail_at_byte(const std::string& path, std::size_t byte, const std::string& what) {
  throw DataError(path + ": byte " + std::to_string(byte) + ": " + what);
}

void require_finite_numbers(const std::string& path, int at,
                            const std::vector<std::string_view>& words, std::size_t first) {
  for (std::size_t k = first; k < words.size(); ++k) {
    if (!parse_real(words[k])) fail_at_line(path, at, quoted(words[k]) + " is not a finite number");
  }
}

}  // namespace sfnn::world::internal
