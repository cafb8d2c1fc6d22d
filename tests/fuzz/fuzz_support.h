#pragma once

// What every fuzz target asserts about one input: the code under test either succeeds (and then
// the target checks what success promises) or throws one of the project's input errors
// (sfnn::Error) with a message that names the input. Anything else (a crash, a sanitizer report,
// another exception, a message naming nothing) is a finding: the target aborts so that libFuzzer
// (or the replay test) keeps the input.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <initializer_list>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>

namespace sfnn::fuzz {

// Aborts with `what` on stderr: the input is a finding.
[[noreturn]] void finding(const std::string& what);

// Checks `condition`, a promise of a successful load; a finding when it does not hold.
inline void require(bool condition, const std::string& what) {
  if (!condition) finding("broken promise: " + what);
}

// Runs `load`. An sfnn::Error is accepted when its message mentions one of `names` (the file
// names the target gave its inputs); any other exception is a finding.
template <typename Load>
void expect_success_or_input_error(Load&& load, std::initializer_list<std::string_view> names);

// The body of every LLVMFuzzerTestOneInput: quiet logs, the bytes as a string, `check` run on
// them under expect_success_or_input_error.
template <typename Check>
int fuzz_one(const std::uint8_t* data, std::size_t size, Check&& check,
             std::initializer_list<std::string_view> names);

// The bytes before and after the first line that is exactly `marker` (the second part empty, and
// `found` false, when there is no such line). Targets with two inputs read them from one file.
struct Split {
  std::string first;
  std::string second;
  bool found = false;
};
Split split_at_marker(std::string_view data, std::string_view marker);

// A folder of its own for this process (made once, under $TMPDIR or /tmp) for targets whose code
// reads files by path.
const std::string& scratch_folder();
// Writes `bytes` to scratch_folder()/name and returns the path.
std::string write_scratch_file(const std::string& name, std::string_view bytes);

// Implementation of expect_success_or_input_error.
void check_error_message(const std::string& message, std::initializer_list<std::string_view> names);
[[noreturn]] void unexpected_exception(const char* type, const char* message);

}  // namespace sfnn::fuzz

#include "core/error.h"
#include "core/log.h"

template <typename Load>
void sfnn::fuzz::expect_success_or_input_error(Load&& load,
                                               std::initializer_list<std::string_view> names) {
  try {
    std::forward<Load>(load)();
  } catch (const sfnn::Error& e) {
    check_error_message(e.what(), names);
  } catch (const std::exception& e) {
    unexpected_exception(typeid(e).name(), e.what());
  } catch (...) {
    unexpected_exception("a non-standard exception", "");
  }
}

template <typename Check>
int sfnn::fuzz::fuzz_one(const std::uint8_t* data, std::size_t size, Check&& check,
                         std::initializer_list<std::string_view> names) {
  set_log_level(LogLevel::kQuiet);
  const std::string input(reinterpret_cast<const char*>(data), size);
  expect_success_or_input_error([&] { check(input); }, names);
  return 0;
}
