#pragma once

#include <stdexcept>
#include <string>

namespace sfnn {

// Process exit codes, after BSD sysexits.h; the CLI maps each Error kind to one of them.
enum class ExitCode : int {
  kOk = 0,
  kUsage = 2,       // bad command line
  kDataError = 65,  // a config, mesh or image that exists but is wrong
  kNoInput = 66,    // a named input file does not exist or cannot be opened
  kIoError = 74,    // an output could not be written
  kConfig = 78,     // the environment is wrong: a package missing, PYTHONHOME astray
};

// Base of every error the project raises for bad input or failed I/O. Programming errors use
// assertions, not this.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(ExitCode::kUsage, message) {}
};

class DataError : public Error {
 public:
  explicit DataError(const std::string& message) : Error(ExitCode::kDataError, message) {}
};

class MissingInputError : public Error {
 public:
  explicit MissingInputError(const std::string& message) : Error(ExitCode::kNoInput, message) {}
};

class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ExitCode::kIoError, message) {}
};

class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& message) : Error(ExitCode::kConfig, message) {}
};

}  // namespace sfnn
