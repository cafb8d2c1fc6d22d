#pragma once

#include <string>

#include "core/error.h"

namespace sfnn::test {

// The message `f` throws as an sfnn::Error, or "" if it throws nothing.
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The exit code the CLI would use for what `f` throws, or -1 if it throws nothing.
template <typename F>
int exit_code_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return static_cast<int>(e.code());
  }
  return -1;
}

}  // namespace sfnn::test
