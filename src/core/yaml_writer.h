#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/format.h"

namespace sfnn {

// Writes YAML for result and ground-truth files. Numbers are written in their shortest
// round-trip form, so equal values always give equal bytes.
class YamlWriter {
 public:
  YamlWriter();
  ~YamlWriter();
  YamlWriter(const YamlWriter&) = delete;
  YamlWriter& operator=(const YamlWriter&) = delete;

  YamlWriter& comment(const std::string& text);
  YamlWriter& begin_map();
  YamlWriter& end_map();
  YamlWriter& begin_list();
  YamlWriter& end_list();
  YamlWriter& key(const std::string& name);
  YamlWriter& value(double number);
  YamlWriter& value(std::int64_t number);
  YamlWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  YamlWriter& value(const std::string& text);
  YamlWriter& value(const char* text) { return value(std::string(text)); }
  YamlWriter& value(bool flag);
  // A multi-line text as a literal block (|), kept byte for byte: a config file as it was read.
  YamlWriter& literal(const std::string& text);
  // A list of numbers on one line: [1, 2, 3].
  YamlWriter& numbers(const std::vector<double>& values);

  std::string str() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sfnn
