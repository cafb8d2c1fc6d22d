#include "fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <typeinfo>

namespace sfnn::fuzz {

void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

void check_error_message(const std::string& message,
                         std::initializer_list<std::string_view> names) {
  if (message.empty()) finding("an input error with an empty message");
  for (const std::string_view name : names) {
    if (message.find(name) != std::string::npos) return;
  }
  finding("an input error whose message names no input: " + message);
}

void unexpected_exception(const char* type, const char* message) {
  finding(std::string("an exception that is not an input error (") + type + "): " + message);
}

Split split_at_marker(std::string_view data, std::string_view marker) {
  Split split;
  std::size_t line = 0;
  while (line <= data.size()) {
    const std::size_t end = std::min(data.find('\n', line), data.size());
    if (data.substr(line, end - line) == marker) {
      split.first = std::string(data.substr(0, line));
      split.second = end < data.size() ? std::string(data.substr(end + 1)) : std::string();
      split.found = true;
      return split;
    }
    line = end + 1;
  }
  split.first = std::string(data);
  return split;
}

const std::string& scratch_folder() {
  // Never destroyed: the exit handler that removes the folder runs after static destructors
  // registered before it, this one included (a static std::string here was read after its
  // destruction, found by ASan at the end of the first hour-long campaign).
  static const std::string* const folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path dir = std::filesystem::path(tmp != nullptr ? tmp : "/tmp") /
                                      ("sfnn-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return new std::string(dir.string());
  }();
  static const bool removed_at_exit = [] {
    return std::atexit([] {
             std::error_code ignored;
             std::filesystem::remove_all(*folder, ignored);
           }) == 0;
  }();
  (void)removed_at_exit;
  return *folder;
}

std::string write_scratch_file(const std::string& name, std::string_view bytes) {
  const std::string path = scratch_folder() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) finding("cannot write the scratch file " + path);
  return path;
}

}  // namespace sfnn::fuzz
